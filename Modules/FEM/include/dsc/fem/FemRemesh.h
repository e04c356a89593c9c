// FEM-grade re-meshing of a segmented TetMesh with TetGen 1.5 (AGPL-3.0; this header
// exists only in builds with DSCSEG_USE_TETGEN=ON, in the library dscfem).
//
// The interfaces between phases and the outer boundary of the segmentation are kept
// exactly: they form a piecewise linear complex (PLC) whose triangles TetGen may not
// split (switch "Y"), and TetGen re-tetrahedralises the interior of every phase region
// to a quality bound. Each face-connected component of a label becomes one TetGen
// region whose attribute is the label, so the labels survive the re-meshing. Before
// that, the long boundary (box) triangles are split to the size of the interfaces near
// them (BoundaryGrading.h), which moves no point and changes no interface triangle.
// After it, the slivers TetGen leaves are removed by operations that keep every
// interface and boundary triangle (SliverRemoval.h).
#pragma once

#include <stdexcept>
#include <string>

#include "dsc/TetMesh.h"
#include "dsc/fem/FemRemeshParameters.h"

namespace dsc {

// TetGen could not mesh the PLC (self-intersecting or non-manifold input, out of
// memory, ...). The message names TetGen's exit code and what it means.
struct FemRemeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What remeshForFem did besides calling TetGen.
struct FemRemeshReport {
  std::string switches;      // the TetGen switches used (with the Steiner bound)
  long boundarySplits = 0;  // boundary edges split by the grading
  long facets = 0;          // interface and boundary triangles given to TetGen
  SliverRemovalStats slivers;  // the post-pass on TetGen's output (zeros if not run)
};

// Re-meshes `mesh` (positively oriented tetrahedra, labels >= 0, see TetMesh.h).
// First, if parameters.gradeBoundary, a copy of the mesh is graded
// (gradeBoundaryToInterfaces). The PLC: facets = every face between two different
// labels and every face used by one tetrahedron only (the mesh boundary, as graded);
// points = their vertices (interior vertices of the input are not kept). Output: the
// same phases (copied), points in LPS mm, tetrahedra positively oriented, labels from
// the region attributes; every interface triangle of the input and every boundary
// triangle of the graded mesh is present, with the same labels on both sides, and
// there are no others; the box and the phase volumes are those of the input. Then, if
// parameters.removeSlivers, removeSlivers with minDihedralDegrees as its bound (points
// may be added strictly inside phases; no point on a preserved triangle moves).
// Cost: that of TetGen, about O(n log n) in the output size, plus the sliver pass. Throws ParameterError for
// bad parameters or a malformed mesh (index out of range, a degenerate or negatively
// oriented tetrahedron, a face shared by more than two tetrahedra), FemRemeshError if
// TetGen fails.
TetMesh remeshForFem(const TetMesh& mesh, const FemRemeshParameters& parameters = {},
                     FemRemeshReport* report = nullptr);

// TetGen's command-line switches that remeshForFem passes for these parameters,
// e.g. "pq1.5/10o/150AYzQ" (for the report and the documentation).
std::string femRemeshSwitches(const FemRemeshParameters& parameters);

}  // namespace dsc
