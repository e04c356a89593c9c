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
#include "dsc/fem/BoundaryGrading.h"
#include "dsc/fem/SliverRemoval.h"

namespace dsc {

// TetGen could not mesh the PLC (self-intersecting or non-manifold input, out of
// memory, ...). The message names TetGen's exit code and what it means.
struct FemRemeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The dihedral targets the FEM pass accepts: above the highest, TetGen's refinement and
// the sliver pass grow without end or run for minutes even on small meshes. The
// radius-edge bounds: below the lowest TetGen's refinement need not terminate.
constexpr double kMinFemMinDihedral = 1.0, kMaxFemMinDihedral = 20.0;
constexpr double kMinFemRadiusEdge = 1.1, kMaxFemRadiusEdge = 100.0;

struct FemRemeshParameters {
  // Quality bounds of TetGen's "-q<ratio>/<angle>". TetGen refines until every
  // tetrahedron has circumradius / shortest edge <= maxRadiusEdgeRatio (> 1.0; TetGen's
  // refinement terminates for ratios >= about 1.1) and then improves the mesh towards a
  // minimum dihedral angle of minDihedralDegrees. For TetGen the dihedral bound is only
  // a target; the sliver pass after it (removeSlivers) then works to the same bound. What
  // no mesh of the preserved triangles can reach (a wedge between two of them narrower
  // than the bound) stays and is counted as forced (see Documentation/Benchmarks.md).
  double maxRadiusEdgeRatio = 1.5;
  double minDihedralDegrees = 10.0;  // degrees, in [kMinFemMinDihedral, kMaxFemMinDihedral]
  // TetGen's optimisation (flips, smoothing) works on the tetrahedra with a dihedral
  // angle above this ("-o/<angle>", degrees in (90, 180); TetGen's own default is 165).
  // Most tetrahedra below minDihedralDegrees have their largest angle between 150 and
  // 165 degrees, so 150 lets the optimisation reach them.
  double maxDihedralDegrees = 150.0;
  // Split the long boundary triangles before TetGen (see BoundaryGrading.h).
  bool gradeBoundary = true;
  BoundaryGradingParameters boundaryGrading;
  // Remove the slivers TetGen leaves (SliverRemoval.h) with minDihedralDegrees as the
  // bound (sliverRemoval.minDihedralDegrees is overridden by it).
  bool removeSlivers = true;
  SliverRemovalParameters sliverRemoval;
  // Upper bound on the volume of a tetrahedron (TetGen "-a"), in mm^3; 0 = none.
  double maxVolume = 0.0;
  // At most this many points added by TetGen ("-S"): a dihedral target it cannot reach
  // would otherwise make it refine without end, gigabytes within a minute. 0: 20 times
  // the input's points, at least 100000.
  long maxSteinerPoints = 0;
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
