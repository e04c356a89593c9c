// The parameters of the FEM-grade pass (remeshForFem, FemRemesh.h) with their defaults
// and ranges. Free of TetGen, so that the command line's --help, the 3D Slicer
// description and the range checks read them also in builds without the pass.
#pragma once

#include "dsc/ParameterRange.h"
#include "dsc/fem/BoundaryGrading.h"
#include "dsc/fem/SliverRemoval.h"

namespace dsc {

namespace ranges {
// Dihedral targets above 20 degrees make TetGen's refinement and the sliver pass grow
// without end or run for minutes even on small meshes; below a radius-edge ratio of 1.1
// TetGen's refinement need not terminate.
inline constexpr ParameterRange femMinDihedralDegrees{"FEM minimum dihedral angle", 1, 20, false, "degrees"};
inline constexpr ParameterRange femRadiusEdge{"FEM radius-edge ratio", 1.1, 100, false, ""};
inline constexpr ParameterRange femMaxDihedralDegrees{"FEM optimisation's dihedral angle bound", 90, 180, false,
                                                      "degrees", true, true};
}  // namespace ranges

struct FemRemeshParameters {
  // Quality bounds of TetGen's "-q<ratio>/<angle>". TetGen refines until every
  // tetrahedron has circumradius / shortest edge <= maxRadiusEdgeRatio (in
  // ranges::femRadiusEdge) and then improves the mesh towards a minimum dihedral angle
  // of minDihedralDegrees (in ranges::femMinDihedralDegrees). For TetGen the dihedral bound is only
  // a target; the sliver pass after it (removeSlivers) then works to the same bound. What
  // no mesh of the preserved triangles can reach (a wedge between two of them narrower
  // than the bound) stays and is counted as forced (see Documentation/Benchmarks.md).
  double maxRadiusEdgeRatio = 1.5;
  double minDihedralDegrees = 10.0;  // degrees
  // TetGen's optimisation (flips, smoothing) works on the tetrahedra with a dihedral
  // angle above this ("-o/<angle>", degrees in ranges::femMaxDihedralDegrees; TetGen's
  // own default is 165).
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

}  // namespace dsc
