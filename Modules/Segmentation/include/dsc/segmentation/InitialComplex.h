// The initial complex of the segmentation. A Kuhn lattice of edge 2^k L is refined by
// bisecting the longest edge of every tetrahedron that holds more than one class of a
// first classification of the image (splitting an edge splits every tetrahedron around
// it, so the complex stays conforming), until those tetrahedra have edges of about L.
// Uniform regions stay coarse: the mesh grows with the interface, not with the volume.
#pragma once

#include <cstdint>
#include <functional>

#include "dsc/mesh/Complex.h"

namespace dsc {

struct InitialMeshParameters {
  double edgeLength = 1.0;       // L: the edge near interfaces (engine units)
  int coarseLevels = 1;          // lattice edge 2^coarseLevels L away from interfaces; 0 = uniform
  double minorityFraction = 0.05;  // a tetrahedron is mixed when its second class holds
                                   // at least this fraction of its samples (and one sample)
  double voxelVolume = 1.0;      // samples are taken about one per voxel
  // The refinement stops once the complex holds this many tetrahedra (0 = no bound);
  // InitialMeshStats::overBudget then says so.
  std::uint64_t maxTetrahedra = 0;
  // Where thinIn (buildInitialComplex) holds for a tetrahedron's bounding box, the
  // refinement goes on below edgeLength down to this edge (engine units; 0 or >=
  // edgeLength: no finer edge anywhere).
  double thinEdgeLength = 0.0;
  // Called once the lattice is built, between chunks of a round's tests, after each
  // round of bisections and after every aliveSplits bisections, so that a caller can show
  // signs of life; false stops the refinement (InitialMeshStats::cancelled). Empty: not
  // called.
  std::function<bool()> alive;
  long aliveSplits = 1 << 14;
};

struct InitialMeshStats {
  long latticeTetrahedra = 0, splits = 0, rounds = 0;
  bool overBudget = false;
  bool cancelled = false;
};

// The tetrahedra of the coarse lattice buildInitialComplex starts from (6 per cube),
// before any refinement: a lower bound of the complex's size. O(1).
double initialLatticeTetrahedra(const Box& box, const InitialMeshParameters& p);

// classAt: the class (e.g. the Otsu class of the smoothed image) at an engine point.
// uniformIn (optional): the class of every point of a box when it is known to hold one
// class only, else -1; a tetrahedron whose bounding box is uniform is not sampled.
// thinIn (optional): whether a box holds a layer too thin for edgeLength (ThinLayers.h).
// All three are called on several threads at once.
// Every tetrahedron gets label 0; the caller labels them. O(voxels near interfaces +
// final tets) with uniformIn, O(voxels + final tets) without.
Complex buildInitialComplex(const Box& box, const InitialMeshParameters& p,
                            const std::function<int(const Vec3&)>& classAt,
                            const std::function<int(const Vec3&, const Vec3&)>& uniformIn = {},
                            InitialMeshStats* stats = nullptr,
                            const std::function<bool(const Vec3&, const Vec3&)>& thinIn = {});

}  // namespace dsc
