#include "dsc/mesh/Repair.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/EdgeRemoval.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/InterfaceFan.h"
#include "dsc/mesh/MultiFaceRemoval.h"
#include "dsc/mesh/Smoothing.h"
#include "dsc/Parallel.h"
#include "HandleSort.h"
#include "VisitedSet.h"

namespace dsc {

RepairStats& RepairStats::operator+=(const RepairStats& o) {
  smoothed += o.smoothed;
  edgeRemovals += o.edgeRemovals;
  faceRemovals += o.faceRemovals;
  collapses += o.collapses;
  splits += o.splits;
  return *this;
}

namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Flips and edge removal around a low-quality tetrahedron. True if it changed.
bool tryImproveTet(Complex& c, Tet t, RepairStats& s) {
  const std::array<Index, 4> v = c.tetVertices(t);
  for (const auto& e : kEdges)
    if (removeEdge(c, Vertex(v[e[0]]), Vertex(v[e[1]]), EdgeRemovalParameters(), t)) {
      ++s.edgeRemovals;
      return true;
    }
  for (int i = 0; i < 4; ++i)
    if (removeMultiFace(c, t, i)) {
      ++s.faceRemovals;
      return true;
    }
  return false;
}

// tryImproveTet, unless it failed on t before and nothing changed around since (or,
// with retryQualityDrop, t has not got worse by that much since): most low-quality
// tetrahedra near a moving interface cannot be improved, and retrying them at every
// sub-step was most of the repair time (edge and multi-face removal look only into the
// stars of t's vertices).
// With a guard, the checks that only read come first, so that a block defers only what
// it would have tried.
bool improveTet(Complex& c, Tet t, const RepairParameters& p, RepairStats& s, BlockGuard* guard) {
  if (p.retryQualityDrop > 0.0) {
    const double before = c.failedImprovementQuality(t);
    if (before >= 0.0 && c.quality(t) >= before - p.retryQualityDrop) return false;
  }
  if (guard && !guard->mayRead(c, t)) {
    guard->deferred.tets.push_back(t);
    return false;
  }
  if (c.failedImprovementStands(t)) return false;
  if (guard && !guard->mayChange(c, t)) {
    guard->deferred.tets.push_back(t);
    return false;
  }
  const bool changed = tryImproveTet(c, t, s);
  if (!changed) c.markFailedImprovement(t);
  return changed;
}

// Removes a degenerate tetrahedron: collapse its shortest possible edge (keeping the
// interface if possible), else split its longest edge. Returns a vertex to follow.
Vertex removeDegenerateTet(Complex& c, Tet t, const RepairParameters& p, RepairStats& s, BlockGuard* guard) {
  const std::array<Index, 4> v = c.tetVertices(t);
  int order[6] = {0, 1, 2, 3, 4, 5};
  double len[6];
  for (int e = 0; e < 6; ++e)
    len[e] = (c.position(Vertex(v[kEdges[e][0]])) - c.position(Vertex(v[kEdges[e][1]]))).norm();
  std::sort(order, order + 6, [&](int a, int b) { return len[a] < len[b]; });

  double worstAround = 1.0;  // the first try may not make the neighbourhood worse
  static thread_local std::vector<Tet> star;
  for (Index x : v) {
    c.star(Vertex(x), star);
    for (Tet u : star) worstAround = std::min(worstAround, c.quality(u));
  }
  CollapseParameters safe;
  safe.minQuality = std::max(p.minQuality, std::min(worstAround, p.lowQuality));
  CollapseParameters unsafe = safe;
  unsafe.minQuality = p.minQuality;
  unsafe.preserveInterface = false;
  for (const CollapseParameters* cp : {&safe, &unsafe}) {
    if (cp == &unsafe && p.keepInterface) break;
    for (int e : order) {
      const Vertex kept = collapseEdgeBest(c, Vertex(v[kEdges[e][0]]), Vertex(v[kEdges[e][1]]), *cp);
      if (kept.isValid()) {
        ++s.collapses;
        return kept;
      }
    }
  }
  const int longest = order[5];
  const Vertex nv = splitEdge(c, Vertex(v[kEdges[longest][0]]), Vertex(v[kEdges[longest][1]]),
                              0.5, p.minQuality);
  if (nv.isValid()) {
    ++s.splits;
    if (guard) guard->adopt(nv);
  }
  return nv;
}

// interfaceMeanCurvature per vertex, computed on first use within a sweep (each
// repairing thread has one).
class CurvatureMemo {
 public:
  void beginSweep(Index capacity) {
    capacity_ = capacity;
    values_.clear();
  }
  double get(const Complex& c, Vertex v) {
    if (v.idx() >= capacity_) return interfaceMeanCurvature(c, v);  // created in this sweep
    double& value = values_.find(v.idx(), kUnknown);
    if (std::isnan(value)) value = interfaceMeanCurvature(c, v);
    return value;
  }
  // v's neighbourhood changed (or its index was recycled): compute again on next use.
  void forget(Vertex v) {
    if (v.idx() < capacity_) values_.find(v.idx(), kUnknown) = kUnknown;
  }

 private:
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  IndexTable<double> values_;
  Index capacity_ = 0;
};

}  // namespace

namespace {

// repairAround on the given vertices' stars, or on every tetrahedron (repairAll).
RepairStats repair(Complex& c, std::vector<Vertex>& vertices, const DeferredRepair* extra,
                   const RepairParameters& p, BlockGuard* guard, bool everyTet) {
  RepairStats s;
  static thread_local CurvatureMemo curvature;
  static thread_local IndexTable<std::uint8_t, std::uint64_t> interfaceEdges;
  static thread_local std::vector<Tet> star, work;
  static thread_local std::vector<double> quality;  // of work's tetrahedra
  constexpr double kDead = std::numeric_limits<double>::infinity();
  static thread_local std::vector<Vertex> smoothList;
  static thread_local VisitedSet seen;
  for (int pass = 0; pass < p.passes; ++pass) {
    // The tetrahedra around the vertices, each once, in index order (deterministic).
    work.clear();
    if (everyTet) {
      for (Index t = 0; t < c.tetCapacity(); ++t)
        if (c.isAlive(Tet(t))) work.push_back(Tet(t));
    } else {
      seen.clear();
      for (Vertex v : vertices) {
        if (!c.isAlive(v)) continue;
        if (guard && !guard->mayMove(c, v)) {  // its star is not the block's
          guard->deferred.seeds.push_back(v);
          continue;
        }
        c.star(v, star);
        for (Tet t : star)
          if (seen.insert(t.idx())) work.push_back(t);
      }
    }

    if (p.smooth && pass == 0) {  // later passes only clean up after the operations
      // Each non-interface vertex of the neighbourhood once, in index order.
      smoothList.clear();
      for (Tet t : work) {
        if (c.quality(t) >= p.smoothBelowQuality) continue;
        for (Index x : c.tetVertices(t))
          if (!c.isInterface(Vertex(x))) smoothList.push_back(Vertex(x));
      }
      if (extra)
        for (Vertex x : extra->smooth)
          if (c.isAlive(x) && !c.isInterface(x)) smoothList.push_back(x);
      std::sort(smoothList.begin(), smoothList.end());
      smoothList.erase(std::unique(smoothList.begin(), smoothList.end()), smoothList.end());
      for (Vertex x : smoothList) {
        if (guard && !guard->mayMove(c, x)) {
          guard->deferred.smooth.push_back(x);
          continue;
        }
        if (smoothVertex(c, x)) ++s.smoothed;
      }
    }
    // Tetrahedra left by another block are improved, removed or split at, not smoothed
    // around (what needed smoothing there is in extra->smooth).
    // With a guard, only those whose four vertices the block owns (the others' stars
    // are another block's to change).
    if (extra)
      for (Tet t : extra->tets) {
        if (!c.isAlive(t)) continue;
        if (guard && !guard->owns(c, t)) {
          if (pass == 0) guard->deferred.tets.push_back(t);
          continue;
        }
        if (seen.insert(t.idx())) work.push_back(t);
      }
    if (!everyTet) sortByIndex(work);
    // The qualities the first loop measured after its last change still hold in the
    // second, up to its first change.
    bool changed = false;
    std::size_t measuredFrom = 0;
    quality.resize(work.size());
    for (std::size_t i = 0; i < work.size(); ++i) {
      const Tet t = work[i];
      quality[i] = c.isAlive(t) ? c.quality(t) : kDead;
      if (quality[i] >= p.lowQuality) continue;  // kDead included
      if (improveTet(c, t, p, s, guard)) {
        changed = true;
        measuredFrom = i + 1;
      }
    }
    for (std::size_t i = 0; i < work.size(); ++i) {
      const Tet t = work[i];
      const double q = i >= measuredFrom ? quality[i] : c.isAlive(t) ? c.quality(t) : kDead;
      if (q >= p.degenerateQuality) continue;
      if (guard && !guard->mayChange(c, t)) {
        guard->deferred.tets.push_back(t);
        continue;
      }
      const Vertex kept = removeDegenerateTet(c, t, p, s, guard);
      measuredFrom = work.size();  // the rest may have changed: measured again
      if (kept.isValid()) {
        vertices.push_back(kept);
        changed = true;
      }
    }
    if (p.longInterfaceEdge > 0.0 && !p.keepInterface) {
      const double limit2 = p.longInterfaceEdge * p.longInterfaceEdge * c.edgeLength() * c.edgeLength();
      const bool flatRule = p.flatCurvature > 0.0 && p.flatInterfaceEdge > p.longInterfaceEdge;
      const double flat2 = p.flatInterfaceEdge * p.flatInterfaceEdge * c.edgeLength() * c.edgeLength();
      // An interface edge lies in several tetrahedra of the work list: each end's
      // curvature is computed once per sweep, and again only after a split at it (a split
      // leaves the fans of the edge's ring vertices the same surface).
      curvature.beginSweep(c.vertexCapacity());
      auto flatAt = [&](Vertex x) { return curvature.get(c, x) < p.flatCurvature; };
      // An edge lies in several tetrahedra of the work list: its ring is walked once per
      // sweep. A split keeps the interface faces around every other edge (its halves keep
      // their labels), and the edges it makes have a new vertex, so the answers hold.
      interfaceEdges.clear();
      auto interfaceEdge = [&](Vertex a, Vertex b, Tet t) {
        bool added = false;
        std::uint8_t& known = interfaceEdges.find(edgeKey(a, b), 0, &added);
        if (added) known = c.interfaceFaceCountAroundEdge(a, b, t) >= 2 ? 1 : 0;
        return known != 0;
      };
      for (Tet t : work) {
        if (!c.isAlive(t)) continue;
        const std::array<Index, 4> v = c.tetVertices(t);
        bool refused = false;
        for (const auto& e : kEdges) {
          const Vertex a(v[e[0]]), b(v[e[1]]);
          if (!c.isInterface(a) || !c.isInterface(b)) continue;
          const double len2 = (c.position(a) - c.position(b)).squaredNorm();
          if (len2 <= limit2) continue;
          // The edge's ring and the curvature are read from the stars of a and b, which
          // the block owns (whatever their neighbours' owners, who cannot move them).
          // Most such edges cross a phase between two of its interfaces: the ring, a
          // few tetrahedra, tells them apart before the curvature, two fans, is needed.
          if (!interfaceEdge(a, b, t)) continue;
          if (flatRule && len2 <= flat2 && flatAt(a) && flatAt(b)) continue;
          if (guard && !guard->mayChange(c, t)) {
            refused = true;
            break;
          }
          // The halves must not be degenerate already, or the split is undone at once.
          const Vertex m = splitEdge(c, a, b, 0.5, p.degenerateQuality);
          if (m.isValid()) {
            ++s.splits;
            if (guard) guard->adopt(m);
            curvature.forget(a);
            curvature.forget(b);
            curvature.forget(m);  // a recycled index
            vertices.push_back(m);
            changed = true;
            break;  // t is gone
          }
        }
        if (refused) guard->deferred.tets.push_back(t);
      }
    }
    if (!changed) break;
  }
  return s;
}

}  // namespace

RepairStats repairAround(Complex& c, std::vector<Vertex>& vertices, const RepairParameters& p, BlockGuard* guard,
                         const DeferredRepair* deferred) {
  if (deferred) vertices.insert(vertices.end(), deferred->seeds.begin(), deferred->seeds.end());
  return repair(c, vertices, deferred, p, guard, false);
}

namespace {

// repairAround(seeds) by blocks: the stars of the seeds, repaired in the blocks of the
// grid and of its shifted grids on all threads (BlockPartition.h), what no block could
// repair on this thread after them.
// afterShift (optional): called after each grid shift, for signs of life.
RepairStats repairInBlocks(Complex& c, const std::vector<Vertex>& seeds, const RepairParameters& p, double side,
                           const std::function<void()>& afterShift = {}) {
  DeferredRepair deferred;
  deferred.seeds = seeds;
  RepairStats s;
  BlockPartition partition;
  std::vector<Complex::Arena> arenas;
  std::vector<DeferredRepair> given, left;
  std::vector<RepairStats> stats;
  for (const double shift : kBlockGridShifts) {
    partition.assign(c, side, shift);
    const std::size_t n = static_cast<std::size_t>(partition.blockCount());
    given.assign(n, DeferredRepair());
    left.assign(n, DeferredRepair());
    stats.assign(n, RepairStats());
    arenas.resize(n);
    deferred.handOut(c, partition, [&](int b) -> DeferredRepair& { return given[static_cast<std::size_t>(b)]; });
    deferred.clear();
    std::vector<int> busy;
    std::vector<std::size_t> weight;
    for (std::size_t b = 0; b < n; ++b) {
      if (given[b].empty()) continue;
      busy.push_back(static_cast<int>(b));
      weight.push_back(given[b].seeds.size() + given[b].smooth.size() + given[b].tets.size());
      fillBlockArena(c, arenas[b], given[b].seeds.size() + given[b].tets.size());
    }
    const auto repairBlock = [&](int b, BlockGuard& guard) {
      static thread_local std::vector<Vertex> none;
      none.clear();
      stats[static_cast<std::size_t>(b)] = repairAround(c, none, p, &guard, &given[static_cast<std::size_t>(b)]);
      std::swap(left[static_cast<std::size_t>(b)], guard.deferred);
    };
    runBlocks(c, partition, busy, arenas, repairBlock, &weight);
    for (int b : busy) {
      s += stats[static_cast<std::size_t>(b)];
      deferred.append(left[static_cast<std::size_t>(b)]);
    }
    deferred.sortUnique();
    if (afterShift) afterShift();
  }
  std::vector<Vertex> none;
  if (!deferred.empty()) s += repairAround(c, none, p, nullptr, &deferred);
  return s;
}

}  // namespace

RepairStats improveQuality(Complex& c, int passes, double blockSide, const std::function<bool()>& alive) {
  RepairParameters p;
  p.keepInterface = true;
  p.passes = passes;
  p.smoothBelowQuality = 1.0;  // every vertex off the interface
  p.lowQuality = 0.4;
  // Large sets of stars are repaired in blocks.
  const auto repairStars = [&](std::vector<Vertex>& seeds) {
    if (blockSide <= 0.0 || seeds.size() < kMinBlockWork) return repairAround(c, seeds, p);
    return repairInBlocks(c, seeds, p, blockSide * c.edgeLength(), [&] {
      if (alive) alive();  // a stop takes effect after this repair
    });
  };
  RepairStats s;
  if (blockSide > 0.0 && static_cast<std::size_t>(c.vertexCount()) >= kMinBlockWork) {
    std::vector<Vertex> every;
    for (Index v = 0; v < c.vertexCapacity(); ++v)
      if (c.isAlive(Vertex(v))) every.push_back(Vertex(v));
    s = repairStars(every);
  } else {
    s = repairAll(c, p);
  }
  if (alive && !alive()) return s;
  // The worst elements left sit on the interface: slide their interface vertices
  // within the tangent plane, then repair once more.
  std::vector<Vertex> touched;
  std::vector<Tet> star;
  std::vector<double> worst;
  std::vector<unsigned char> stale;
  const auto worstAround = [&c](Vertex v, std::vector<Tet>& around) {
    c.star(v, around);
    double w = 1.0;
    for (Tet t : around) w = std::min(w, c.quality(t));
    return w;
  };
  for (int round = 0; round < passes; ++round) {
    touched.clear();
    // Each interface vertex's worst tetrahedron, on all threads; one whose star a slide
    // changed earlier in the round is measured again at its turn, so the round does what
    // one pass in index order does.
    const std::size_t nv = static_cast<std::size_t>(c.vertexCapacity());
    worst.assign(nv, 1.0);
    stale.assign(nv, 0);
    parallelFor(nv, 2048, [&](std::size_t begin, std::size_t end) {
      static thread_local std::vector<Tet> around;
      for (std::size_t vi = begin; vi < end; ++vi) {
        const Vertex v(static_cast<Index>(vi));
        if (c.isAlive(v) && c.isInterface(v)) worst[vi] = worstAround(v, around);
      }
    });
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      const double w = stale[vi] ? worstAround(v, star) : worst[vi];
      if (w < p.lowQuality && smoothInterfaceVertexTangentially(c, v)) {
        ++s.smoothed;
        touched.push_back(v);
        c.star(v, star);
        for (Tet t : star)
          for (Index x : c.tetVertices(t)) stale[x] = 1;
      }
    }
    if (touched.empty()) break;
    s += repairStars(touched);
    if (alive && !alive()) break;
  }
  return s;
}

RepairStats repairAll(Complex& c, const RepairParameters& p) {
  std::vector<Vertex> none;
  return repair(c, none, nullptr, p, nullptr, true);
}

}  // namespace dsc
