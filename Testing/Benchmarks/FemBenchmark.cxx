// The FEM-grade pass: the 100^3 three-phase phantom (noise
// variance 0.01, default segmentation parameters) segmented, then re-meshed by
// dsc::remeshForFem (TetGen, Modules/FEM); tetrahedra and dihedral range before and after,
// the pass's time, a check that the interface triangles survived, and the tetrahedra
// still below the dihedral target by where they sit.
// Usage: DSCFemBenchmark [size=100] [min-dihedral=10] [radius-edge=1.5] [max-dihedral=150]
//        [grade=1] [slivers=1] [edge voxels=0: from the image]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include "LabelledFaces.h"
#include "dsc/fem/FemRemesh.h"
#include "dsc/fem/TetMeshQuality.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;
using Key = support::TriangleKey;
using support::labelledFaces;
using support::triangleKey;

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 100;
  FemRemeshParameters fp;
  if (argc > 2) fp.minDihedralDegrees = std::atof(argv[2]);
  if (argc > 3) fp.maxRadiusEdgeRatio = std::atof(argv[3]);
  if (argc > 4) fp.maxDihedralDegrees = std::atof(argv[4]);
  if (argc > 5) fp.gradeBoundary = std::atoi(argv[5]) != 0;
  if (argc > 6) fp.removeSlivers = std::atoi(argv[6]) != 0;
  const double edgeVoxels = argc > 7 ? std::atof(argv[7]) : 0.0;  // 0: from the image

  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.phases = 3;
  pp.noiseVariance = 0.01;
  pp.seed = 1;
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  sp.phases = 3;
  sp.edgeLength = edgeVoxels;  // 1 mm voxels
  auto t0 = Clock::now();
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  const double segSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const TetMesh seg = physicalTetMesh(r.complex, ph.image.geometry);

  t0 = Clock::now();
  FemRemeshReport report;
  const TetMesh fem = remeshForFem(seg, fp, &report);
  const double femSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

  const TetMeshQuality a = tetMeshQuality(seg), b = tetMeshQuality(fem);
  const auto facesIn = labelledFaces(seg), facesOut = labelledFaces(fem);
  // Interface triangles (between two labels) must all survive; box triangles may have
  // been split by the grading, so the box is checked by its area.
  long interfaces = 0, kept = 0;
  double boxAreaIn = 0.0, boxAreaOut = 0.0;
  const auto area = [](const Key& k) {
    const std::array<double, 3> u{k[1][0] - k[0][0], k[1][1] - k[0][1], k[1][2] - k[0][2]};
    const std::array<double, 3> v{k[2][0] - k[0][0], k[2][1] - k[0][1], k[2][2] - k[0][2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    return 0.5 * std::sqrt(x * x + y * y + z * z);
  };
  for (const auto& [k, l] : facesIn) {
    if (l.first < 0) {
      boxAreaIn += area(k);
      continue;
    }
    ++interfaces;
    const auto it = facesOut.find(k);
    kept += it != facesOut.end() && it->second == l;
  }
  long interfacesOut = 0;
  for (const auto& [k, l] : facesOut) {
    if (l.first < 0) boxAreaOut += area(k);
    else ++interfacesOut;
  }
  double maxVolumeChange = 0.0;
  for (std::size_t k = 0; k < a.labelVolumes.size(); ++k) {
    const double after = k < b.labelVolumes.size() ? b.labelVolumes[k] : 0.0;
    maxVolumeChange = std::max(maxVolumeChange, std::abs(after - a.labelVolumes[k]) / a.labelVolumes[k]);
  }
  std::printf("phantom %d^3, 3 phases, noise variance 0.01; segmentation %.2f s; TetGen switches %s; "
              "boundary edges split %ld\n",
              size, segSeconds, femRemeshSwitches(fp).c_str(), report.boundarySplits);
  const SliverRemovalStats& sl = report.slivers;
  std::printf("sliver removal: %ld bad (below %.1f or above %.1f degrees) -> %ld, %d passes; %ld edge removals, "
              "%ld face flips, %ld vertices moved, %ld Steiner points; dihedral min %.2f -> %.2f, %ld forced, "
              "min over the others %.2f\n",
              sl.badBefore, fp.minDihedralDegrees, fp.sliverRemoval.maxDihedralDegrees, sl.badAfter, sl.passes,
              sl.edgeRemovals, sl.faceFlips, sl.smoothed, sl.steinerPoints, sl.minDihedralBefore, sl.minDihedralAfter,
              sl.forcedAfter, sl.minDihedralUnforced);
  std::printf("| mesh | tetrahedra | points | dihedral min | dihedral max | time s |\n|---|---:|---:|---:|---:|---:|\n");
  std::printf("| DSC segmentation | %ld | %zu | %.2f | %.2f | %.2f |\n", a.tetrahedra, seg.points.size(),
              a.minDihedralDegrees, a.maxDihedralDegrees, segSeconds);
  std::printf("| after --fem-quality | %ld | %zu | %.2f | %.2f | %.2f |\n", b.tetrahedra, fem.points.size(),
              b.minDihedralDegrees, b.maxDihedralDegrees, femSeconds);
  std::printf("interface triangles kept with their labels: %ld of %ld (output has %ld); box area %.6f -> %.6f mm^2; "
              "largest phase volume change %.2e; min signed volume %.3e\n",
              kept, interfaces, interfacesOut, boxAreaIn, boxAreaOut, maxVolumeChange, b.minSignedVolume);
  // The output tetrahedra below the dihedral target, by where they sit: all four
  // vertices on the preserved triangles (TetGen may not split those with -Y; "two
  // faces": two of its faces are preserved triangles, a flat tetrahedron laid on a
  // nearly flat pair of interface triangles), a vertex on the box, or elsewhere.
  std::set<std::array<double, 3>> surface, box;
  std::set<Key> preserved;
  for (const auto& [k, l] : facesOut) {
    preserved.insert(k);
    for (const auto& p : k) (l.first < 0 ? box : surface).insert(p);
  }
  long below = 0, allOnSurface = 0, twoFaces = 0, touchesBox = 0;
  for (std::size_t t = 0; t < fem.tets.size(); ++t) {
    const auto angles = tetDihedralDegrees(fem, t);
    if (*std::min_element(angles.begin(), angles.end()) >= fp.minDihedralDegrees) continue;
    ++below;
    int onSurface = 0, onBox = 0, faces = 0;
    for (const int v : fem.tets[t]) {
      const auto& p = fem.points[static_cast<std::size_t>(v)];
      onSurface += surface.count(p) > 0 || box.count(p) > 0;
      onBox += box.count(p) > 0;
    }
    for (int skip = 0; skip < 4; ++skip) faces += preserved.count(triangleKey(fem, t, skip)) > 0;
    if (onSurface == 4) {
      ++allOnSurface;
      twoFaces += faces >= 2;
    }
    touchesBox += onBox > 0;
  }
  std::printf("tetrahedra below %.1f degrees after the pass: %ld (%ld with all four vertices on the preserved "
              "triangles, %ld of them with two faces on them; %ld with a vertex on the box)\n",
              fp.minDihedralDegrees, below, allOnSurface, twoFaces, touchesBox);
  return 0;
}
