#include "dsc/segmentation/InitialComplex.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dsc/Parallel.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/segmentation/Relabelling.h"

namespace dsc {

namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// The longest edge of t and its squared length.
std::pair<std::pair<Index, Index>, double> longestEdge(const Complex& c, Tet t) {
  const auto& v = c.tetVertices(t);
  std::pair<Index, Index> best{v[0], v[1]};
  double len = -1.0;
  for (const auto& e : kEdges) {
    const double l = (c.position(Vertex(v[e[0]])) - c.position(Vertex(v[e[1]]))).squaredNorm();
    if (l > len) {
      len = l;
      best = {std::min(v[e[0]], v[e[1]]), std::max(v[e[0]], v[e[1]])};
    }
  }
  return {best, len};
}

bool isMixed(const Complex& c, Tet t, const InitialMeshParameters& p,
             const std::function<int(const Vec3&)>& classAt,
             const std::function<int(const Vec3&, const Vec3&)>& uniformIn, std::vector<Vec3>& pts,
             std::vector<int>& counts) {
  if (uniformIn) {
    const Box b = c.bounds(t);
    if (uniformIn(b.lo, b.hi) >= 0) return false;
  }
  tetSamplePoints(c, t, p.voxelVolume, pts);
  if (pts.size() < 2) return false;
  // Mixed when the second most frequent class has `need` samples, i.e. when two
  // classes have: the sampling stops there.
  const double need = std::max(1.0, p.minorityFraction * static_cast<double>(pts.size()));
  counts.clear();
  int reached = 0;
  for (const Vec3& x : pts) {
    const int k = classAt(x);
    if (k >= static_cast<int>(counts.size())) counts.resize(k + 1, 0);
    if (++counts[k] >= need && counts[k] - 1 < need && ++reached == 2) return true;
  }
  return false;
}

// Not coarser than a quarter of the box's shortest side.
double coarseEdge(const Box& box, const InitialMeshParameters& p) {
  const double coarse = p.edgeLength * std::pow(2.0, std::max(0, p.coarseLevels));
  return std::max(p.edgeLength, std::min(coarse, 0.25 * box.extent().minCoeff()));
}

}  // namespace

double initialLatticeTetrahedra(const Box& box, const InitialMeshParameters& p) {
  const double coarse = coarseEdge(box, p);
  double cubes = 1.0;
  for (int a = 0; a < 3; ++a) cubes *= std::max(1.0, std::round(box.extent()[a] / coarse));  // as the lattice
  return 6.0 * cubes;
}

Complex buildInitialComplex(const Box& box, const InitialMeshParameters& p,
                            const std::function<int(const Vec3&)>& classAt,
                            const std::function<int(const Vec3&, const Vec3&)>& uniformIn,
                            InitialMeshStats* stats,
                            const std::function<bool(const Vec3&, const Vec3&)>& thinIn) {
  Complex c = buildLatticeComplex(box, coarseEdge(box, p), [](const Vec3&) { return Label(0); });
  c.setEdgeLength(p.edgeLength);  // repair thresholds refer to the fine edge
  InitialMeshStats s;
  s.latticeTetrahedra = c.tetCount();
  if (p.alive && !p.alive()) s.cancelled = true;  // a large lattice takes seconds

  // Edges up to 1.8 L are fine: the Kuhn lattice of edge L has diagonals of sqrt(3) L.
  const double limit2 = 3.24 * p.edgeLength * p.edgeLength;
  const bool thin = thinIn && p.thinEdgeLength > 0.0 && p.thinEdgeLength < p.edgeLength;
  const double thin2 = thin ? 3.24 * p.thinEdgeLength * p.thinEdgeLength : limit2;
  // A halving of the edge takes three rounds of longest-edge bisection; one to spare.
  const int finerRounds = thin ? 4 * static_cast<int>(std::ceil(std::log2(p.edgeLength / p.thinEdgeLength))) : 0;
  std::vector<Tet> candidates, star;
  // The next round's candidates: the stars of this round's new vertices, marked here and
  // listed in index order (each once) after the round.
  std::vector<unsigned char> marked;
  for (Index t = 0; t < c.tetCapacity(); ++t) candidates.push_back(Tet(t));
  std::vector<std::pair<Index, Index>> edges, split;
  while (!candidates.empty() && !s.cancelled && s.rounds < 4 * (p.coarseLevels + 2) + finerRounds) {
    if (p.maxTetrahedra && static_cast<std::uint64_t>(c.tetCount()) > p.maxTetrahedra) {
      s.overBudget = true;
      break;
    }
    ++s.rounds;
    // Which candidates to bisect, on all threads (the tests only read), in chunks with
    // signs of life between them (a large lattice's first round tests millions), then
    // their edges in candidate order.
    split.assign(candidates.size(), {kNoIndex, kNoIndex});
    constexpr std::size_t kTestChunk = std::size_t{1} << 20;
    for (std::size_t first = 0; first < candidates.size() && !s.cancelled; first += kTestChunk) {
      const std::size_t last = std::min(candidates.size(), first + kTestChunk);
      parallelFor(last - first, 256, [&](std::size_t begin, std::size_t end) {
        static thread_local std::vector<Vec3> pts;
        static thread_local std::vector<int> counts;
        for (std::size_t k = first + begin; k < first + end; ++k) {
          const Tet t = candidates[k];
          if (!c.isAlive(t)) continue;
          const auto e = longestEdge(c, t);
          if (e.second <= thin2) continue;  // only thin2 < e.second <= limit2 needs `thin`
          // Above L the samples tell classes apart; below they are too few, and the thin
          // voxels decide (above L too, where the samples missed a layer).
          const bool mixed = e.second > limit2 && isMixed(c, t, p, classAt, uniformIn, pts, counts);
          const auto thinAround = [&] {
            const Box b = c.bounds(t);
            return thinIn(b.lo, b.hi);
          };
          if (mixed || (thin && thinAround())) split[k] = e.first;
        }
      });
      if (last < candidates.size() && p.alive && !p.alive()) s.cancelled = true;
    }
    if (s.cancelled) break;
    edges.clear();
    for (const auto& e : split)
      if (e.first != kNoIndex) edges.push_back(e);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    marked.assign(static_cast<std::size_t>(c.tetCapacity()), 0);
    for (const auto& e : edges) {
      if (p.maxTetrahedra && static_cast<std::uint64_t>(c.tetCount()) > p.maxTetrahedra) {
        s.overBudget = true;  // tetCount() is O(1): checked at every split, a round can be large
        break;
      }
      const Vertex a(e.first), b(e.second);
      if (!c.isAlive(a) || !c.isAlive(b)) continue;
      const Vertex m = splitEdge(c, a, b, 0.5, 0.0);  // bisection keeps the lattice's shapes
      if (!m.isValid()) continue;  // no longer an edge: split through a neighbour already
      if (++s.splits % std::max(1L, p.aliveSplits) == 0 && p.alive && !p.alive()) {
        s.cancelled = true;
        break;
      }
      c.star(m, star);
      marked.resize(static_cast<std::size_t>(c.tetCapacity()), 0);
      for (Tet t : star) marked[t.idx()] = 1;
    }
    const auto markedIn = [&](std::size_t begin, std::size_t end, std::vector<Tet>& out) {
      for (std::size_t t = begin; t < end; ++t)
        if (marked[t]) out.push_back(Tet(static_cast<Index>(t)));
    };
    candidates = collectInChunks<Tet>(marked.size(), 1 << 16, markedIn);
    if (s.overBudget || s.cancelled) break;
    if (p.alive && !p.alive()) {
      s.cancelled = true;
      break;
    }
  }
  if (stats) *stats = s;
  return c;
}

}  // namespace dsc
