#include "dsc/mesh/Coarsening.h"

#include <algorithm>
#include <utility>

#include "dsc/mesh/EdgeCollapse.h"

namespace dsc {

double interfaceMeanCurvature(const Complex& c, Vertex v) {
  if (!c.isInterface(v)) return 0.0;
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  Vec3 grad = Vec3::Zero();
  double area = 0.0;
  for (Tet t : star) {
    for (int i = 0; i < 4; ++i) {
      if (c.tetVertex(t, i) == v || !c.isInterfaceFace(t, i)) continue;
      if (c.label(t) > c.label(c.neighbour(t, i))) continue;  // each face once
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      // Rotate the face so that v comes first, keeping its orientation.
      int k = 0;
      while (tv[f[k]] != v.idx()) ++k;
      const Vec3& p0 = c.position(v);
      const Vec3& p1 = c.position(Vertex(tv[f[(k + 1) % 3]]));
      const Vec3& p2 = c.position(Vertex(tv[f[(k + 2) % 3]]));
      const Vec3 an = triangleAreaNormal(p0, p1, p2);
      const double len = an.norm();
      if (len <= 0.0) continue;
      grad += 0.5 * (an / len).cross(p2 - p1);
      area += len / 6.0;
    }
  }
  return area > 0.0 ? grad.norm() / (2.0 * area) : 0.0;
}

CoarseningStats coarsen(Complex& c, const CoarseningParameters& p, CoarseningMemory* memory) {
  if (memory) memory->refusedAt.resize(c.vertexCapacity(), 0);
  CoarseningStats s;
  CollapseParameters cp;
  cp.minQuality = p.minQuality;
  cp.preserveInterface = true;  // internal: u off the interface; interface: the rules below
  cp.flatCosine = 0.0;          // flatness is judged by the mean curvature instead
  cp.minInterfaceAngle = p.minInterfaceAngle * kPi / 180.0;
  static thread_local std::vector<Vertex> nbrs;
  static thread_local std::vector<std::pair<double, Vertex>> candidates;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (!c.isAlive(v) || fixedAxes(c.boxMask(v)) == 7) continue;  // corners stay
    if (memory && memory->refusedAt[vi] != 0 && c.neighbourhoodVersion(v) < memory->refusedAt[vi])
      continue;  // refused before, and nothing around it changed since
    const bool onInterface = c.isInterface(v);
    if (onInterface) {
      if (!p.interface || c.isJunction(v)) continue;
      if (interfaceMeanCurvature(c, v) >= p.maxMeanCurvature) continue;
    }
    // The shortest admissible edges: into interface vertices along the interface, or any
    // for an internal vertex (the interface is not touched then). The shortest is tried
    // first, then the next ones (the paper tries only the shortest).
    c.adjacentVertices(v, nbrs);
    candidates.clear();
    for (Vertex w : nbrs)
      if (!onInterface || c.isInterface(w))
        candidates.emplace_back((c.position(w) - c.position(v)).squaredNorm(), w);
    std::sort(candidates.begin(), candidates.end());
    if (static_cast<int>(candidates.size()) > p.candidates) candidates.resize(p.candidates);
    bool collapsed = false;
    for (const auto& cand : candidates) {
      const Vertex w = cand.second;
      bool done;
      if (onInterface) {
        done = collapseEdge(c, v, w, c.position(w), cp);
      } else {
        // Off the interface any of v, w and the midpoint will do: collapseEdgeBest
        // keeps the interface (an interface w stays where it is).
        done = collapseEdgeBest(c, v, w, cp).isValid();
      }
      if (done) {
        ++(onInterface ? s.interfaceCollapses : s.internalCollapses);
        collapsed = true;
        break;
      }
    }
    if (memory && !collapsed && vi < static_cast<Index>(memory->refusedAt.size()))
      memory->refusedAt[vi] = c.currentVersion() + 1;
  }
  return s;
}

}  // namespace dsc
