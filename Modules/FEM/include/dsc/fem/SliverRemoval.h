// Removal of the slivers TetGen leaves in the FEM-grade mesh, without touching any
// constrained triangle.
//
// The constrained triangles of a labelled TetMesh are its faces between two labels (the
// interfaces) and its faces used by one tetrahedron (the boundary). The pass improves
// the tetrahedra whose dihedral angles miss the bounds by operations that keep every
// constrained triangle as it is, with the same labels on both sides:
//   - edge removal (3-2 flip and its generalisation, Shewchuk's optimal triangulation
//     of the edge's ring, by the engine's RingTriangulation.h) of edges inside one phase
//     (no constrained face around them);
//   - the 2-3 flip of a face inside one phase;
//   - re-coning a cavity from one point: a face-connected set of tetrahedra of one
//     label whose inner faces are not constrained is replaced by the tetrahedra joining
//     its boundary faces to a point placed where the worst of them is best. With the
//     star of a free vertex (one on no constrained triangle) as cavity that is moving the
//     vertex (smoothing); with other cavities it inserts a Steiner point inside a phase.
// No vertex on a constrained triangle moves, so the interfaces, the boundary and the
// phase volumes are exactly those of the input.
#pragma once

#include "dsc/TetMesh.h"

namespace dsc {

struct SliverRemovalParameters {
  // A tetrahedron is bad if its smallest dihedral angle is below minDihedralDegrees or
  // its largest above maxDihedralDegrees (degrees). Its quality is
  // min(theta_min / minDihedral, (180 - theta_max) / (180 - maxDihedral)), >= 1 when good.
  double minDihedralDegrees = 10.0;   // in (0, 70)
  double maxDihedralDegrees = 165.0;  // in (90, 180)
  // The pass works on the tetrahedra of quality below this (>= 1): a margin above the
  // bounds, so that the bound is met with some room (1.1: 11 degrees where possible).
  double targetMargin = 1.1;
  int maxPasses = 8;                  // sweeps over the bad tetrahedra
  int maxRing = 10;                   // largest edge ring edge removal tries, 3..12
  bool insertSteinerPoints = true;    // false: flips and smoothing only
};

struct SliverRemovalStats {
  long badBefore = 0, badAfter = 0;   // tetrahedra below the quality bound (>= 1)
  // Of badAfter: forced ones. A tetrahedron is forced when one of its dihedral angles
  // below minDihedralDegrees sits at an edge both of whose faces in it are constrained:
  // every mesh of the constrained triangles has a tetrahedron in that wedge at that edge,
  // with a dihedral angle there at most the wedge's.
  long forcedAfter = 0;
  long edgeRemovals = 0, faceFlips = 0, smoothed = 0, steinerPoints = 0;
  int passes = 0;
  double minDihedralBefore = 0.0, minDihedralAfter = 0.0;  // degrees, whole mesh
  // The smallest dihedral angle over the tetrahedra that are not forced (degrees; 180 if
  // there are none).
  double minDihedralUnforced = 0.0;
};

// Improves `mesh` in place (positively oriented tetrahedra, labels >= 0, no face shared
// by more than two tetrahedra). Tetrahedra stay positively oriented; points may be added
// (Steiner points inside phases) and unused ones removed, so indices change; no point on
// a constrained triangle moves. Cost: O(n) to set up, then about O(#bad * cavity^2) per
// pass. Throws ParameterError for bad parameters.
SliverRemovalStats removeSlivers(TetMesh& mesh, const SliverRemovalParameters& parameters = {});

// The number of tetrahedra of `mesh` with a dihedral angle below minDihedralDegrees that
// are forced in the sense of SliverRemovalStats (for tests and reports). O(n log n).
long countForcedTetrahedra(const TetMesh& mesh, double minDihedralDegrees);

}  // namespace dsc
