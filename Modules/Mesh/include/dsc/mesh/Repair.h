// Repair of the complex after vertices moved: smoothing, topological improvement of
// low-quality tetrahedra, and removal of degenerate ones by collapse or split. Removing
// degenerate elements is what merges, splits and removes regions: no special cases.
#pragma once

#include <functional>
#include <vector>

#include "dsc/mesh/BlockPartition.h"
#include "dsc/mesh/Complex.h"

namespace dsc {

struct RepairParameters {
  // No operation creates a tetrahedron below this quality (the validator's bound).
  double minQuality = 0.02;
  // Tetrahedra below this are improved by edge removal and multi-face removal.
  double lowQuality = 0.3;
  // Tetrahedra below this are removed by edge collapse (interface-preserving first, then
  // any) or, failing that, by splitting their longest edge.
  double degenerateQuality = 0.1;
  // Interface edges longer than this times L are split, so the interface keeps its
  // resolution as it stretches (0 = never).
  double longInterfaceEdge = 2.0;
  // Where the interface is flat (|mean curvature| below flatCurvature, 1 / length, at
  // both ends of the edge) the limit is flatInterfaceEdge times L instead: flat parts
  // need no resolution, and coarsening makes their edges long on purpose (0 = no
  // distinction).
  double flatCurvature = 0.0;
  double flatInterfaceEdge = 0.0;
  bool smooth = true;
  // Only vertices of tetrahedra below this quality are smoothed (the lattice's are 0.66).
  double smoothBelowQuality = 0.45;
  int passes = 2;  // sweeps over the neighbourhood per call
  // A tetrahedron whose improvement failed is tried again only once its neighbourhood
  // changed and, when this is > 0, its quality dropped by more than this since: while
  // the interface moves, every star changes at every sub-step, and retrying the same
  // hopeless low-quality tetrahedra was most of the mesh time. 0: retry on any change.
  double retryQualityDrop = 0.0;
  // Never change the interface: only interface-preserving collapses, no long-edge splits
  // (the final quality pass).
  bool keepInterface = false;
};

struct RepairStats {
  long smoothed = 0, edgeRemovals = 0, faceRemovals = 0, collapses = 0, splits = 0;
  RepairStats& operator+=(const RepairStats& o);
};

// Repairs the stars of the given vertices (dead ones are skipped), and what `deferred`
// holds: the stars of its seeds, smoothing of its vertices to smooth, its tetrahedra.
// Work is proportional to their neighbourhoods, not to the mesh. Vertices created or
// surviving are appended to `vertices` so that callers can follow them. With a guard,
// only what the guard's block may change is changed (see BlockPartition.h), and what it
// may not is left in guard->deferred.
RepairStats repairAround(Complex& c, std::vector<Vertex>& vertices, const RepairParameters& p,
                         BlockGuard* guard = nullptr, const DeferredRepair* deferred = nullptr);

// Repairs the whole complex. O(n) per pass.
RepairStats repairAll(Complex& c, const RepairParameters& p);

// The final quality pass: smoothing, flips, edge removal and interface-preserving
// collapses over the whole complex, labels and interfaces untouched. O(n) per pass. Its
// repairs of many stars (the whole complex, then the stars around the interface vertices
// it slides) run in spatial blocks of blockSide (times L) on all threads when there are
// at least kMinBlockWork of them (0: on one thread); the result depends on blockSide,
// not on the thread count. alive (optional) is called after each of those repairs and
// within them, for signs of life; false ends the pass after the repair (the complex stays
// valid).
RepairStats improveQuality(Complex& c, int passes = 3, double blockSide = kDefaultBlockSide,
                           const std::function<bool()>& alive = {});

}  // namespace dsc
