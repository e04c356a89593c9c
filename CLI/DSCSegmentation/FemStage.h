// The optional FEM-grade pass of the CLI (--fem-quality): TetGen re-meshes every phase
// inside the segmented interfaces (dsc::remeshForFem, Modules/FEM). Available only in
// builds with the TetGen component (DSCSEG_USE_TETGEN=ON, AGPL-3.0).
#pragma once

#include <string>

#include "dsc/TetMesh.h"
#include "dsc/fem/FemRemeshParameters.h"

namespace dsc::cli {

struct SegmentationOptions;

// What the pass did, for the statistics and the summary line.
struct FemPassReport {
  bool applied = false;
  std::string tetgenSwitches;            // e.g. "pq1.5/10o/150AYzQ"
  long tetrahedraBefore = 0, tetrahedraAfter = 0;
  double minDihedralBefore = 0.0, maxDihedralBefore = 0.0;  // degrees
  double minDihedralAfter = 0.0, maxDihedralAfter = 0.0;    // degrees
  double seconds = 0.0;                  // wall time of the pass
  long boundarySplits = 0;               // box edges split towards the interfaces' size
  // The sliver pass on TetGen's output (dsc::SliverRemovalStats): tetrahedra outside the
  // dihedral bounds before and after it, forced ones among the latter, and its operations.
  long slivers = 0, sliversLeft = 0, sliversForced = 0;
  long steinerPoints = 0, edgeRemovals = 0, faceFlips = 0, verticesMoved = 0;
};

// Whether this build has the TetGen component.
bool femQualityAvailable();

// The one-line refusal of --fem-quality in a build without TetGen.
inline const char* kFemUnavailableMessage =
    "--fem-quality: this build has no TetGen component (configured with -DDSCSEG_USE_TETGEN=OFF)";

// Replaces `mesh` by its FEM-grade re-meshing with the options' bounds (phases kept).
// Throws ParameterError if the build has no TetGen, FemRemeshError if TetGen fails.
FemPassReport runFemPass(const SegmentationOptions& options, TetMesh& mesh);

}  // namespace dsc::cli
