#include "dsc/mesh/Measures.h"

#include <algorithm>
#include <numeric>

#include "dsc/Parallel.h"
#include "dsc/mesh/InterfaceFaces.h"

namespace dsc {

namespace {

constexpr std::size_t kGrain = 1 << 15;

// f(i, out) for every i of [0, n) on all threads, each writing out[i]: the per-item
// values whose sums the callers then take in index order, as a serial loop would.
template <class T, class F>
std::vector<T> perItem(std::size_t n, F&& f) {
  std::vector<T> out(n);
  parallelFor(n, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) f(i, out[i]);
  });
  return out;
}

}  // namespace

std::vector<double> labelVolumes(const Complex& c) {
  const std::vector<double> volume = perItem<double>(static_cast<std::size_t>(c.tetCapacity()), [&](std::size_t t, double& v) {
    v = c.isAlive(Tet(static_cast<Index>(t))) ? c.volume(Tet(static_cast<Index>(t))) : 0.0;
  });
  std::vector<double> vol;
  for (Index t = 0; t < c.tetCapacity(); ++t) {
    if (!c.isAlive(Tet(t))) continue;
    const Label l = c.label(Tet(t));
    if (static_cast<std::size_t>(l) >= vol.size()) vol.resize(l + 1, 0.0);
    vol[l] += volume[t];
  }
  return vol;
}

namespace {

double faceArea(const Complex& c, Tet t, int i) {
  const auto& v = c.tetVertices(t);
  const auto& f = kFaceVertex[i];
  return triangleArea(c.position(Vertex(v[f[0]])), c.position(Vertex(v[f[1]])),
                      c.position(Vertex(v[f[2]])));
}

}  // namespace

std::vector<InterfacePatch> interfaceAreas(const Complex& c) {
  const std::vector<InterfaceFace> faces = interfaceFaces(c);
  const std::vector<double> area = perItem<double>(faces.size(), [&](std::size_t k, double& a) {
    a = faceArea(c, Tet(faces[k].tet), faces[k].face);
  });
  std::vector<InterfacePatch> out;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Tet t(faces[k].tet);
    const Label a = c.label(t), b = c.label(c.neighbour(t, faces[k].face));
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const InterfacePatch& p) { return p.a == a && p.b == b; });
    if (it == out.end()) out.push_back({a, b, area[k]});
    else it->area += area[k];
  }
  std::sort(out.begin(), out.end(), [](const InterfacePatch& x, const InterfacePatch& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  });
  return out;
}

double totalInterfaceArea(const Complex& c) {
  double sum = 0.0;
  for (const auto& p : interfaceAreas(c)) sum += p.area;
  return sum;
}

std::vector<JunctionEdge> junctionEdges(const Complex& c) {
  // Every interface triangle's three edges; an edge that three or more of them share is
  // on a junction. Equal pairs are indistinguishable, so the sort has one result.
  const std::vector<InterfaceFace> faces = interfaceFaces(c);
  std::vector<std::pair<Index, Index>> edges(3 * faces.size());
  parallelFor(faces.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      const auto& v = c.tetVertices(Tet(faces[n].tet));
      const auto& f = kFaceVertex[faces[n].face];
      for (int k = 0; k < 3; ++k) {
        Index a = v[f[k]], b = v[f[(k + 1) % 3]];
        if (a > b) std::swap(a, b);
        edges[3 * n + static_cast<std::size_t>(k)] = {a, b};
      }
    }
  });
  sortOnThreads(edges);
  std::vector<JunctionEdge> out;
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t e = k + 1;
    while (e < edges.size() && edges[e] == edges[k]) ++e;
    if (e - k >= 3)
      out.push_back({Vertex(edges[k].first), Vertex(edges[k].second), static_cast<int>(e - k)});
    k = e;
  }
  return out;
}

double junctionLength(const Complex& c) { return junctionLength(c, junctionEdges(c)); }

double junctionLength(const Complex& c, const std::vector<JunctionEdge>& edges) {
  double sum = 0.0;
  for (const auto& e : edges) sum += (c.position(e.a) - c.position(e.b)).norm();
  return sum;
}

std::vector<JunctionLine> junctionLengthsByLabels(const Complex& c) {
  return junctionLengthsByLabels(c, junctionEdges(c));
}

std::vector<JunctionLine> junctionLengthsByLabels(const Complex& c, const std::vector<JunctionEdge>& edges) {
  // Each edge's distinct phases, on all threads, one after the other in one flat array
  // (joined in edge order), with their count per edge; the lengths added in edge order.
  std::vector<std::size_t> count(edges.size(), 0);
  const std::vector<Label> flat =
      collectInChunks<Label>(edges.size(), kGrain, [&](std::size_t begin, std::size_t end, std::vector<Label>& labels) {
        static thread_local std::vector<Tet> tets;
        static thread_local std::vector<Vertex> ring;
        for (std::size_t k = begin; k < end; ++k) {
          const JunctionEdge& e = edges[k];
          if (!c.edgeRing(e.a, e.b, tets, ring)) continue;  // no ring: cannot happen for a live edge
          const std::size_t before = labels.size();
          for (Tet t : tets) labels.push_back(c.label(t));
          const auto own = labels.begin() + static_cast<std::ptrdiff_t>(before);
          std::sort(own, labels.end());
          labels.erase(std::unique(own, labels.end()), labels.end());
          count[k] = labels.size() - before;
        }
      });
  std::vector<JunctionLine> out;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < edges.size(); offset += count[k], ++k) {
    if (count[k] == 0) continue;
    const auto first = flat.begin() + static_cast<std::ptrdiff_t>(offset);
    const auto last = first + static_cast<std::ptrdiff_t>(count[k]);
    const double length = (c.position(edges[k].a) - c.position(edges[k].b)).norm();
    auto it = std::find_if(out.begin(), out.end(), [&](const JunctionLine& j) {
      return j.labels.size() == count[k] && std::equal(first, last, j.labels.begin());
    });
    if (it == out.end()) out.push_back({std::vector<Label>(first, last), length});
    else it->length += length;
  }
  std::sort(out.begin(), out.end(),
            [](const JunctionLine& x, const JunctionLine& y) { return x.labels < y.labels; });
  return out;
}

std::vector<int> componentsPerLabel(const Complex& c) {
  std::vector<Index> parent(c.tetCapacity());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    for (int i = 0; i < 4; ++i) {
      const Tet n = c.neighbour(t, i);
      if (n.isValid() && c.label(n) == c.label(t)) {
        const Index a = find(ti), b = find(n.idx());
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<int> count;
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    if (!c.isAlive(Tet(ti)) || find(ti) != ti) continue;
    const Label l = c.label(Tet(ti));
    if (static_cast<std::size_t>(l) >= count.size()) count.resize(l + 1, 0);
    ++count[l];
  }
  return count;
}

QualityStats qualityStats(const Complex& c) {
  // Chunks of tetrahedra on all threads, their sums added in chunk order.
  struct Partial {
    double minQuality = 1.0, minDihedral = 180.0, maxDihedral = 0.0, sumQ = 0.0, sumD = 0.0;
    std::array<long, 18> histogram{};
    long tetrahedra = 0;
  };
  constexpr std::size_t kChunk = 8192;
  const std::size_t n = static_cast<std::size_t>(c.tetCapacity());
  const std::vector<Partial> part = resultsInChunks<Partial>(n, kChunk, [&](std::size_t begin, std::size_t end) {
    Partial s;
    for (std::size_t ti = begin; ti < end; ++ti) {
      const Tet t(static_cast<Index>(ti));
      if (!c.isAlive(t)) continue;
      const auto& v = c.tetVertices(t);
      const double q = c.quality(t);
      s.minQuality = std::min(s.minQuality, q);
      s.sumQ += q;
      for (double a : tetDihedralAngles(c.position(Vertex(v[0])), c.position(Vertex(v[1])),
                                        c.position(Vertex(v[2])), c.position(Vertex(v[3])))) {
        const double deg = a * 180.0 / kPi;
        s.minDihedral = std::min(s.minDihedral, deg);
        s.maxDihedral = std::max(s.maxDihedral, deg);
        s.sumD += deg;
        ++s.histogram[std::min(17, static_cast<int>(deg / 10.0))];
      }
      ++s.tetrahedra;
    }
    return s;
  });
  QualityStats s;
  s.minQuality = 1.0;
  s.minDihedral = 180.0;
  double sumQ = 0.0, sumD = 0.0;
  for (const Partial& p : part) {
    s.minQuality = std::min(s.minQuality, p.minQuality);
    s.minDihedral = std::min(s.minDihedral, p.minDihedral);
    s.maxDihedral = std::max(s.maxDihedral, p.maxDihedral);
    sumQ += p.sumQ;
    sumD += p.sumD;
    for (std::size_t b = 0; b < s.dihedralHistogram.size(); ++b) s.dihedralHistogram[b] += p.histogram[b];
    s.tetrahedra += p.tetrahedra;
  }
  if (s.tetrahedra > 0) {
    s.meanQuality = sumQ / s.tetrahedra;
    s.meanDihedral = sumD / (6.0 * s.tetrahedra);
  }
  return s;
}

}  // namespace dsc
