// Adaptive coarsening (paper section 4): edge collapses where they cost nothing the
// user cares about. Inside a phase, the shortest edge at each vertex is collapsed when
// every new tetrahedron keeps volume-length quality above a data-independent bound; on
// the interface, only where it is flat (small mean curvature) and every new interface
// triangle keeps its angles. Junction lines and box edges stay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dsc/mesh/BlockPartition.h"
#include "dsc/mesh/Complex.h"
#include "dsc/mesh/InterfaceFan.h"  // interfaceMeanCurvature, the flatness measure

namespace dsc {

struct CoarseningParameters {
  double minQuality = 0.3;          // every new tetrahedron above this (the paper's 0.3)
  bool interface = true;            // also collapse on flat parts of the interface
  // Interface vertices with |mean curvature| below this (1 / length, engine units) may
  // go; the paper's 0.03 per voxel is 0.03 / voxelLength here.
  double maxMeanCurvature = 0.03;
  double minInterfaceAngleDegrees = 10.0;  // every new interface triangle
  int candidates = 3;               // shortest edges tried per vertex
  // Vertices where this holds (at their position) stay, and no edge to them collapses,
  // e.g. around layers the initial mesh was refined for on purpose; empty: none. Called
  // on several threads at once.
  std::function<bool(const Vec3&)> keep;
  // The sweep runs in spatial blocks of this side (times L) on all threads when the
  // complex has at least minBlockVertices vertices (0: on one thread); the result
  // depends on these, not on the thread count.
  double blockSide = kDefaultBlockSide;
  std::size_t minBlockVertices = kMinBlockWork;
  // Called after each grid of blocks and every 65,536 vertices of the rest, for signs of
  // life on a large mesh; empty: not called.
  std::function<void()> alive;
};

struct CoarseningStats {
  long internalCollapses = 0, interfaceCollapses = 0;
};

// Remembers, per vertex index, the complex's version when a collapse at the vertex was
// last refused, so that a later sweep skips vertices whose neighbourhood has not
// changed since. Indices follow the complex: remap or clear it after compact().
struct CoarseningMemory {
  std::vector<std::uint64_t> refusedAt;
};

// One sweep over the vertices, in index order within each block. O(n) star visits; with
// a memory, vertices refused before and untouched since cost one star visit.
CoarseningStats coarsen(Complex& c, const CoarseningParameters& p = {},
                        CoarseningMemory* memory = nullptr);

}  // namespace dsc
