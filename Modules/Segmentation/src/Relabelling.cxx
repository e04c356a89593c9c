#include "dsc/segmentation/Relabelling.h"

#include <algorithm>
#include <cmath>

#include "dsc/Parallel.h"

namespace dsc {

void tetSamplePoints(const Complex& c, Tet t, double voxelVolume, std::vector<Vec3>& out) {
  out.clear();
  const auto& tv = c.tetVertices(t);
  const Vec3 p[4] = {c.position(Vertex(tv[0])), c.position(Vertex(tv[1])),
                     c.position(Vertex(tv[2])), c.position(Vertex(tv[3]))};
  // A barycentric lattice of m subdivisions has m(m+1)(m+2)/6 points: pick m so that
  // there is about one point per voxel.
  const double voxels = std::max(c.volume(t) / voxelVolume, 1e-9);
  const int m = std::clamp(static_cast<int>(std::lround(std::cbrt(6.0 * voxels))), 1, 40);
  for (int a = 0; a < m; ++a)
    for (int b = 0; a + b < m; ++b)
      for (int d = 0; a + b + d < m; ++d) {
        const int e = m - 1 - a - b - d;
        out.push_back(((a + 0.25) * p[0] + (b + 0.25) * p[1] + (d + 0.25) * p[2] +
                       (e + 0.25) * p[3]) /
                      static_cast<double>(m));
      }
}

namespace {

// The sum of every phase's cost over t's sample points, into cost[0..n); returns how
// many points there were.
std::size_t sumSampleCosts(const Complex& c, const DataTerm& data, Tet t, std::vector<Vec3>& pts,
                           std::vector<double>& k, double* cost) {
  const int n = data.phases();
  tetSamplePoints(c, t, data.grid().voxelVolume(), pts);
  k.resize(n);
  std::fill(cost, cost + n, 0.0);
  for (const Vec3& x : pts) {
    data.costs(x, k.data());
    for (int l = 0; l < n; ++l) cost[l] += k[l];
  }
  return pts.size();
}

// The data energy of each label over t, in voxel units, into cost[0..n).
void tetDataCosts(const Complex& c, const DataTerm& data, Tet t, std::vector<Vec3>& pts,
                  std::vector<double>& k, double* cost) {
  const std::size_t samples = sumSampleCosts(c, data, t, pts, k, cost);
  const double perSample = c.volume(t) / data.grid().voxelVolume() / static_cast<double>(samples);
  for (int l = 0; l < data.phases(); ++l) cost[l] *= perSample;
}

}  // namespace

void tetMeanCosts(const Complex& c, const DataTerm& data, std::vector<double>& cost) {
  const int n = data.phases();
  cost.assign(static_cast<std::size_t>(c.tetCapacity()) * n, 0.0);
  parallelFor(static_cast<std::size_t>(c.tetCapacity()), 1024, [&](std::size_t begin, std::size_t end) {
    static thread_local std::vector<Vec3> pts;
    static thread_local std::vector<double> k;
    for (std::size_t ti = begin; ti < end; ++ti) {
      const Tet t(static_cast<Index>(ti));
      if (!c.isAlive(t)) continue;
      double* out = &cost[ti * n];
      const std::size_t samples = sumSampleCosts(c, data, t, pts, k, out);
      for (int l = 0; l < n; ++l) out[l] /= static_cast<double>(samples);
    }
  });
}

long relabelTets(Complex& c, const DataTerm& data, const RelabelParameters& p) {
  const int n = data.phases();
  const std::size_t phases = static_cast<std::size_t>(n);
  const double voxelArea = p.voxelLength * p.voxelLength;
  // The vertex flags are recomputed once, on all threads, after the sweep; meanwhile the
  // interface at a vertex of a relabelled tetrahedron is read from its star, and kept
  // until a tetrahedron of that star is relabelled again (only those change it).
  enum : unsigned char { kFlags = 0, kUnknown, kMixed, kUniform };
  std::vector<unsigned char> state(static_cast<std::size_t>(c.vertexCapacity()), kFlags);
  std::vector<Vertex> relabelledVertices;
  auto onInterface = [&](Index v) {
    unsigned char& s = state[static_cast<std::size_t>(v)];
    if (s == kFlags) return c.isInterface(Vertex(v));
    if (s == kUnknown) s = c.hasMixedStar(Vertex(v)) ? kMixed : kUniform;
    return s == kMixed;
  };
  auto candidate = [&](Tet t) {
    if (!c.isAlive(t)) return false;
    if (!p.interfaceOnly) return true;
    for (Index v : c.tetVertices(t))
      if (onInterface(v)) return true;
    return false;
  };
  // What can become a candidate while the sweep runs through a range: read only, so it
  // runs on all threads (a vertex whose star was relabelled counts).
  auto mayBeCandidate = [&](Tet t) {
    if (!c.isAlive(t)) return false;
    if (!p.interfaceOnly) return true;
    for (Index v : c.tetVertices(t))
      if (state[static_cast<std::size_t>(v)] != kFlags || c.isInterface(Vertex(v))) return true;
    return false;
  };
  // The interface area a face of t adds where its neighbour has another label (0 for a
  // box face), in voxel areas.
  auto faceArea = [&](Tet t, int i) {
    if (!c.neighbour(t, i).isValid()) return 0.0;  // the box costs nothing
    const auto& tv = c.tetVertices(t);
    const auto& f = kFaceVertex[i];
    return triangleArea(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                        c.position(Vertex(tv[f[2]]))) / voxelArea;
  };
  // The data costs and the face areas do not depend on the labels: those of the
  // possible candidates of the next range of tetrahedra are computed on all threads when
  // the sweep reaches it (a range at a time bounds the memory). A tetrahedron that
  // becomes a candidate otherwise gets its own then. Either way they are the same
  // functions of the geometry, so the ranges do not change the result.
  constexpr std::size_t kRange = std::size_t{1} << 16;
  std::vector<Index> rangeTets;  // the range's possible candidates; per call, not kept per host thread
  std::vector<double> dataCost, area;
  std::size_t inRange = 0;   // the sweep's position in rangeTets
  Index scanned = 0;         // the ranges so far end here
  auto nextRange = [&] {
    const std::size_t first = static_cast<std::size_t>(scanned);
    const std::size_t count = std::min(kRange, static_cast<std::size_t>(c.tetCapacity()) - first);
    rangeTets = collectInChunks<Index>(count, 4096, [&](std::size_t b, std::size_t e, std::vector<Index>& out) {
      for (std::size_t k = b; k < e; ++k)
        if (mayBeCandidate(Tet(static_cast<Index>(first + k)))) out.push_back(static_cast<Index>(first + k));
    });
    scanned += static_cast<Index>(count);
    dataCost.resize(rangeTets.size() * phases);
    area.resize(rangeTets.size() * 4);
    parallelFor(rangeTets.size(), 1024, [&](std::size_t begin, std::size_t end) {
      static thread_local std::vector<Vec3> pts;
      static thread_local std::vector<double> k;
      for (std::size_t s = begin; s < end; ++s) {
        const Tet t(rangeTets[s]);
        tetDataCosts(c, data, t, pts, k, &dataCost[s * phases]);
        for (int i = 0; i < 4; ++i) area[s * 4 + static_cast<std::size_t>(i)] = faceArea(t, i);
      }
    });
    inRange = 0;
  };

  static thread_local std::vector<Vec3> pts;
  static thread_local std::vector<double> k;
  std::vector<double> cost(phases);
  double faces[4];
  long changed = 0;
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    if (ti >= scanned) nextRange();
    const bool precomputed = inRange < rangeTets.size() && rangeTets[inRange] == ti;
    if (precomputed) ++inRange;
    const Tet t(ti);
    if (!candidate(t)) continue;
    const Label current = c.label(t);
    // Energy of each label, relative: data (voxel units) + alpha * non-matching face area.
    if (precomputed) {
      const double* d = &dataCost[(inRange - 1) * phases];
      std::copy(d, d + n, cost.begin());
      std::copy(&area[(inRange - 1) * 4], &area[(inRange - 1) * 4] + 4, faces);
    } else {
      tetDataCosts(c, data, t, pts, k, cost.data());
      for (int i = 0; i < 4; ++i) faces[i] = faceArea(t, i);
    }
    for (int i = 0; i < 4; ++i) {
      const Tet nb = c.neighbour(t, i);
      if (!nb.isValid()) continue;
      for (int l = 0; l < n; ++l)
        if (c.label(nb) != l) cost[static_cast<std::size_t>(l)] += p.alpha * faces[i];
    }
    int best = current;
    for (int l = 0; l < n; ++l)
      if (cost[static_cast<std::size_t>(l)] < cost[static_cast<std::size_t>(best)] - 1e-12) best = l;
    if (best != current) {
      c.setLabelKeepingFlags(t, best);
      for (Index v : c.tetVertices(t)) {
        unsigned char& s = state[static_cast<std::size_t>(v)];
        if (s == kFlags) relabelledVertices.push_back(Vertex(v));
        s = kUnknown;
      }
      ++changed;
    }
  }
  c.updateVertexFlags(relabelledVertices);
  return changed;
}

}  // namespace dsc
