#include "FemStage.h"

#include <chrono>

#include "SegmentationOptions.h"
#include "dsc/Error.h"
#include "dsc/segmentation/ParameterRanges.h"

#ifdef DSCSEG_HAVE_TETGEN
#include "dsc/fem/FemRemesh.h"
#include "dsc/fem/TetMeshQuality.h"
#endif

namespace dsc::cli {

bool femQualityAvailable() {
#ifdef DSCSEG_HAVE_TETGEN
  return true;
#else
  return false;
#endif
}

#ifdef DSCSEG_HAVE_TETGEN
FemPassReport runFemPass(const SegmentationOptions& options, TetMesh& mesh) {
  FemRemeshParameters p;
  p.minDihedralDegrees = options.femMinDihedral;
  p.maxRadiusEdgeRatio = options.femRadiusEdge;
  FemPassReport r;
  const TetMeshQuality before = tetMeshQuality(mesh);
  const auto t0 = std::chrono::steady_clock::now();
  FemRemeshReport report;
  TetMesh fem = remeshForFem(mesh, p, &report);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const TetMeshQuality after = tetMeshQuality(fem);
  r.applied = true;
  r.tetrahedraBefore = before.tetrahedra;
  r.tetrahedraAfter = after.tetrahedra;
  r.minDihedralBefore = before.minDihedralDegrees;
  r.maxDihedralBefore = before.maxDihedralDegrees;
  r.minDihedralAfter = after.minDihedralDegrees;
  r.maxDihedralAfter = after.maxDihedralDegrees;
  r.tetgenSwitches = report.switches;
  r.boundarySplits = report.boundarySplits;
  r.slivers = report.slivers.badBefore;
  r.sliversLeft = report.slivers.badAfter;
  r.sliversForced = report.slivers.forcedAfter;
  r.steinerPoints = report.slivers.steinerPoints;
  r.edgeRemovals = report.slivers.edgeRemovals;
  r.faceFlips = report.slivers.faceFlips;
  r.verticesMoved = report.slivers.smoothed;
  mesh = std::move(fem);
  return r;
}
#else
FemPassReport runFemPass(const SegmentationOptions&, TetMesh&) { throw ParameterError(kFemUnavailableMessage); }
#endif

}  // namespace dsc::cli
