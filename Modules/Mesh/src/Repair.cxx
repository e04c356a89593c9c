#include "dsc/mesh/Repair.h"

#include <algorithm>

#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/EdgeRemoval.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/InterfaceFan.h"
#include "dsc/mesh/MultiFaceRemoval.h"
#include "dsc/mesh/Smoothing.h"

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
bool improveTet(Complex& c, Tet t, const RepairParameters& p, RepairStats& s) {
  if (p.retryQualityDrop > 0.0) {
    const double before = c.failedImprovementQuality(t);
    if (before >= 0.0 && c.quality(t) >= before - p.retryQualityDrop) return false;
  }
  if (c.failedImprovementStands(t)) return false;
  const bool changed = tryImproveTet(c, t, s);
  if (!changed) c.markFailedImprovement(t);
  return changed;
}

// Removes a degenerate tetrahedron: collapse its shortest possible edge (keeping the
// interface if possible), else split its longest edge. Returns a vertex to follow.
Vertex removeDegenerateTet(Complex& c, Tet t, const RepairParameters& p, RepairStats& s) {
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
  if (nv.isValid()) ++s.splits;
  return nv;
}

// interfaceMeanCurvature per vertex, computed on first use within a sweep.
class CurvatureMemo {
 public:
  void beginSweep(Index capacity) {
    if (stamp_.size() < static_cast<std::size_t>(capacity)) {
      stamp_.resize(capacity, 0);
      value_.resize(capacity, 0.0);
    }
    if (++now_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      now_ = 1;
    }
  }
  double get(const Complex& c, Vertex v) {
    const auto i = static_cast<std::size_t>(v.idx());
    if (i >= stamp_.size()) return interfaceMeanCurvature(c, v);  // created in this sweep
    if (stamp_[i] != now_) {
      value_[i] = interfaceMeanCurvature(c, v);
      stamp_[i] = now_;
    }
    return value_[i];
  }
  void forget(Vertex v) {
    if (static_cast<std::size_t>(v.idx()) < stamp_.size()) stamp_[v.idx()] = 0;
  }

 private:
  std::vector<std::uint32_t> stamp_;
  std::vector<double> value_;
  std::uint32_t now_ = 0;
};

}  // namespace

RepairStats repairAround(Complex& c, std::vector<Vertex>& vertices, const RepairParameters& p) {
  RepairStats s;
  static thread_local CurvatureMemo curvature;
  static thread_local std::vector<Tet> star, work;
  static thread_local std::vector<Vertex> smoothList;
  static thread_local std::vector<std::uint32_t> seen;
  static thread_local std::uint32_t stamp = 0;
  for (int pass = 0; pass < p.passes; ++pass) {
    // The tetrahedra around the vertices, each once, in index order (deterministic).
    if (seen.size() < static_cast<std::size_t>(c.tetCapacity())) seen.resize(c.tetCapacity(), 0);
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0u);
      stamp = 1;
    }
    work.clear();
    for (Vertex v : vertices) {
      if (!c.isAlive(v)) continue;
      c.star(v, star);
      for (Tet t : star)
        if (seen[t.idx()] != stamp) {
          seen[t.idx()] = stamp;
          work.push_back(t);
        }
    }
    std::sort(work.begin(), work.end());

    if (p.smooth && pass == 0) {  // later passes only clean up after the operations
      // Each non-interface vertex of the neighbourhood once, in index order.
      smoothList.clear();
      for (Tet t : work) {
        if (c.quality(t) >= p.smoothBelowQuality) continue;
        for (Index x : c.tetVertices(t))
          if (!c.isInterface(Vertex(x))) smoothList.push_back(Vertex(x));
      }
      std::sort(smoothList.begin(), smoothList.end());
      smoothList.erase(std::unique(smoothList.begin(), smoothList.end()), smoothList.end());
      for (Vertex x : smoothList)
        if (smoothVertex(c, x)) ++s.smoothed;
    }
    bool changed = false;
    for (Tet t : work) {
      if (!c.isAlive(t) || c.quality(t) >= p.lowQuality) continue;
      changed |= improveTet(c, t, p, s);
    }
    for (Tet t : work) {
      if (!c.isAlive(t) || c.quality(t) >= p.degenerateQuality) continue;
      const Vertex kept = removeDegenerateTet(c, t, p, s);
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
      for (Tet t : work) {
        if (!c.isAlive(t)) continue;
        const std::array<Index, 4> v = c.tetVertices(t);
        for (const auto& e : kEdges) {
          const Vertex a(v[e[0]]), b(v[e[1]]);
          if (!c.isInterface(a) || !c.isInterface(b)) continue;
          const double len2 = (c.position(a) - c.position(b)).squaredNorm();
          if (len2 <= limit2) continue;
          if (flatRule && len2 <= flat2 && flatAt(a) && flatAt(b)) continue;
          if (c.interfaceFaceCountAroundEdge(a, b, t) < 2) continue;
          // The halves must not be degenerate already, or the split is undone at once.
          const Vertex m = splitEdge(c, a, b, 0.5, p.degenerateQuality);
          if (m.isValid()) {
            ++s.splits;
            curvature.forget(a);
            curvature.forget(b);
            curvature.forget(m);  // a recycled index
            vertices.push_back(m);
            changed = true;
            break;  // t is gone
          }
        }
      }
    }
    if (!changed) break;
  }
  return s;
}

RepairStats improveQuality(Complex& c, int passes) {
  RepairParameters p;
  p.keepInterface = true;
  p.passes = passes;
  p.smoothBelowQuality = 1.0;  // every vertex off the interface
  p.lowQuality = 0.4;
  RepairStats s = repairAll(c, p);
  // The worst elements left sit on the interface: slide their interface vertices
  // within the tangent plane, then repair once more.
  std::vector<Vertex> touched;
  std::vector<Tet> star;
  for (int round = 0; round < passes; ++round) {
    touched.clear();
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      c.star(v, star);
      double worst = 1.0;
      for (Tet t : star) worst = std::min(worst, c.quality(t));
      if (worst < p.lowQuality && smoothInterfaceVertexTangentially(c, v)) {
        ++s.smoothed;
        touched.push_back(v);
      }
    }
    if (touched.empty()) break;
    s += repairAround(c, touched, p);
  }
  return s;
}

RepairStats repairAll(Complex& c, const RepairParameters& p) {
  std::vector<Vertex> all;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v))) all.push_back(Vertex(v));
  return repairAround(c, all, p);
}

}  // namespace dsc
