#include "dsc/mesh/Coarsening.h"

#include <algorithm>
#include <utility>

#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/InterfaceFan.h"

namespace dsc {

CoarseningStats coarsen(Complex& c, const CoarseningParameters& p, CoarseningMemory* memory) {
  if (memory) memory->refusedAt.resize(c.vertexCapacity(), 0);
  CoarseningStats s;
  CollapseParameters cp;
  cp.minQuality = p.minQuality;
  cp.preserveInterface = true;  // internal: u off the interface; interface: the rules below
  cp.flatCosine = 0.0;          // flatness is judged by the mean curvature instead
  cp.minInterfaceAngleRadians = p.minInterfaceAngleDegrees * kPi / 180.0;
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
