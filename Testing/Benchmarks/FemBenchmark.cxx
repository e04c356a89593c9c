// Figures of issue 5, item "FEM-grade pass": the 100^3 three-phase phantom (noise
// variance 0.01, default segmentation parameters) segmented, then re-meshed by
// dsc::remeshForFem (TetGen, Modules/FEM); tetrahedra and dihedral range before and after,
// the pass's time, and a check that the interface triangles survived.
// Usage: DSCFemBenchmark [size=100] [min-dihedral=10] [radius-edge=1.5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include "dsc/fem/FemRemesh.h"
#include "dsc/fem/TetMeshQuality.h"
#include "dsc/itk/PhysicalOutput.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;
using Key = std::array<std::array<double, 3>, 3>;

// Interface and boundary triangles (sorted coordinates) with the labels on both sides.
std::map<Key, std::pair<int, int>> labelledFaces(const TetMesh& m) {
  std::map<Key, std::vector<int>> uses;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      Key k{};
      std::size_t n = 0;
      for (int j = 0; j < 4; ++j)
        if (j != skip) k[n++] = m.points[static_cast<std::size_t>(m.tets[t][static_cast<std::size_t>(j)])];
      std::sort(k.begin(), k.end());
      uses[k].push_back(m.labels[t]);
    }
  std::map<Key, std::pair<int, int>> out;
  for (const auto& [k, l] : uses) {
    if (l.size() == 1) out[k] = {-1, l[0]};
    else if (l[0] != l[1]) out[k] = {std::min(l[0], l[1]), std::max(l[0], l[1])};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 100;
  FemRemeshParameters fp;
  if (argc > 2) fp.minDihedralDegrees = std::atof(argv[2]);
  if (argc > 3) fp.maxRadiusEdgeRatio = std::atof(argv[3]);

  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.phases = 3;
  pp.noiseVariance = 0.01;
  pp.seed = 1;
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  sp.phases = 3;
  auto t0 = Clock::now();
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  const double segSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const TetMesh seg = physicalTetMesh(r.complex, ph.image.geometry);

  t0 = Clock::now();
  const TetMesh fem = remeshForFem(seg, fp);
  const double femSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

  const TetMeshQuality a = tetMeshQuality(seg), b = tetMeshQuality(fem);
  const auto facesIn = labelledFaces(seg), facesOut = labelledFaces(fem);
  long kept = 0;
  for (const auto& [k, l] : facesIn) {
    const auto it = facesOut.find(k);
    kept += it != facesOut.end() && it->second == l;
  }
  double maxVolumeChange = 0.0;
  for (std::size_t k = 0; k < a.labelVolumes.size(); ++k) {
    const double after = k < b.labelVolumes.size() ? b.labelVolumes[k] : 0.0;
    maxVolumeChange = std::max(maxVolumeChange, std::abs(after - a.labelVolumes[k]) / a.labelVolumes[k]);
  }
  std::printf("phantom %d^3, 3 phases, noise variance 0.01; segmentation %.2f s; TetGen switches %s\n", size,
              segSeconds, femRemeshSwitches(fp).c_str());
  std::printf("| mesh | tetrahedra | points | dihedral min | dihedral max | time s |\n|---|---:|---:|---:|---:|---:|\n");
  std::printf("| DSC segmentation | %ld | %zu | %.2f | %.2f | %.2f |\n", a.tetrahedra, seg.points.size(),
              a.minDihedralDegrees, a.maxDihedralDegrees, segSeconds);
  std::printf("| after --fem-quality | %ld | %zu | %.2f | %.2f | %.2f |\n", b.tetrahedra, fem.points.size(),
              b.minDihedralDegrees, b.maxDihedralDegrees, femSeconds);
  std::printf("interface+boundary triangles kept with their labels: %ld of %zu (output has %zu); "
              "largest phase volume change %.2e; min signed volume %.3e\n",
              kept, facesIn.size(), facesOut.size(), maxVolumeChange, b.minSignedVolume);
  // How many output tets are below the dihedral target, and how many of those have all
  // four vertices on the preserved triangles (which TetGen may not split with -Y).
  std::set<std::array<double, 3>> surface;
  for (const auto& [k, l] : facesIn)
    for (const auto& p : k) surface.insert(p);
  long below = 0, belowAllOnSurface = 0;
  for (std::size_t t = 0; t < fem.tets.size(); ++t) {
    TetMesh one;
    int onSurface = 0;
    for (const int v : fem.tets[t]) {
      one.points.push_back(fem.points[static_cast<std::size_t>(v)]);
      onSurface += surface.count(fem.points[static_cast<std::size_t>(v)]) > 0;
    }
    one.tets.push_back({0, 1, 2, 3});
    one.labels.push_back(0);
    if (tetMeshQuality(one).minDihedralDegrees < fp.minDihedralDegrees) {
      ++below;
      belowAllOnSurface += onSurface == 4;
    }
  }
  std::printf("tetrahedra below %.1f degrees after the pass: %ld (%ld with all four vertices on the preserved "
              "triangles)\n",
              fp.minDihedralDegrees, below, belowAllOnSurface);
  return 0;
}
