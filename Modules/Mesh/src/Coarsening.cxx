#include "dsc/mesh/Coarsening.h"

#include <algorithm>
#include <atomic>
#include <utility>

#include "dsc/mesh/BlockPartition.h"
#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/InterfaceFan.h"

namespace dsc {

namespace {

struct CoarseningSweep {
  const CoarseningParameters& p;
  CollapseParameters cp;
  CoarseningMemory* memory;

  // Collapses v's shortest admissible edge if it can; with a guard, returns false
  // without changing anything when an edge to try leads out of the guard's block.
  bool at(Complex& c, Vertex v, CoarseningStats& s, BlockGuard* guard) const {
    const Index vi = v.idx();
    if (fixedAxes(c.boxMask(v)) == 7) return true;  // corners stay
    if (p.keep && p.keep(c.position(v))) return true;
    if (memory && memory->refusedAt[vi] != 0 && c.neighbourhoodVersion(v) < memory->refusedAt[vi])
      return true;  // refused before, and nothing around it changed since
    const bool onInterface = c.isInterface(v);
    if (onInterface) {
      if (!p.interface || c.isJunction(v)) return true;
      if (interfaceMeanCurvature(c, v) >= p.maxMeanCurvature) return true;
    }
    // The shortest admissible edges: into interface vertices along the interface, or any
    // for an internal vertex (the interface is not touched then). The shortest is tried
    // first, then the next ones (the paper tries only the shortest).
    static thread_local std::vector<Vertex> nbrs;
    static thread_local std::vector<std::pair<double, Vertex>> candidates;
    c.adjacentVertices(v, nbrs);
    candidates.clear();
    for (Vertex w : nbrs)
      if ((!onInterface || c.isInterface(w)) && !(p.keep && p.keep(c.position(w))))  // a kept w may move too
        candidates.emplace_back((c.position(w) - c.position(v)).squaredNorm(), w);
    std::sort(candidates.begin(), candidates.end());
    if (static_cast<int>(candidates.size()) > p.candidates) candidates.resize(p.candidates);
    if (guard)
      for (const auto& cand : candidates)
        if (!guard->mayMove(c, cand.second)) return false;  // its star is read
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
    return true;
  }
};

}  // namespace

CoarseningStats coarsen(Complex& c, const CoarseningParameters& p, CoarseningMemory* memory) {
  if (memory) memory->refusedAt.resize(c.vertexCapacity(), 0);
  CoarseningSweep sweep{p, CollapseParameters(), memory};
  sweep.cp.minQuality = p.minQuality;
  sweep.cp.preserveInterface = true;  // internal: u off the interface; interface: the rules below
  sweep.cp.flatCosine = 0.0;          // flatness is judged by the mean curvature instead
  sweep.cp.minInterfaceAngleRadians = p.minInterfaceAngleDegrees * kPi / 180.0;
  CoarseningStats s;
  std::vector<Vertex> order;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi)
    if (c.isAlive(Vertex(vi))) order.push_back(Vertex(vi));
  if (p.blockSide > 0.0 && order.size() >= p.minBlockVertices) {
    // Blocks on all threads; what none could take, on this one after them.
    std::atomic<long> internal{0}, interface{0};
    order = visitInBlocks(c, p.blockSide * c.edgeLength(), order, [&](Vertex v, BlockGuard& guard) {
      CoarseningStats one;
      const bool handled = sweep.at(c, v, one, &guard);
      internal += one.internalCollapses;
      interface += one.interfaceCollapses;
      return handled;
    }, p.alive);
    s.internalCollapses = internal;
    s.interfaceCollapses = interface;
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (c.isAlive(order[k])) sweep.at(c, order[k], s, nullptr);
    if (p.alive && (k + 1) % 65536 == 0) p.alive();
  }
  return s;
}

}  // namespace dsc
