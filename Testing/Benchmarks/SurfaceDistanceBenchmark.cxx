// Sub-voxel interface accuracy. On 100^3 three-phase DSCPhantom volumes
// (seed 1, noise variance 0.01 and 0.1) the distance of interface points to the analytic
// phantom's surfaces, for DSCSeg's tetrahedral interfaces and for voxel surfaces
// (vtkDiscreteMarchingCubes) of the Potts ICM labels (best beta) and of the ground-truth
// labels; DSCSeg also without its final interface fairing.
// Usage: DSCSurfaceDistanceBenchmark [size=100] [supersampling=1] [seed=1] [every-vertex]
// every-vertex: DSCSeg visits every interface vertex and retries every failed repair
// (SegmentationParameters::freezeDisplacement = 0, deform.repair.retryQualityDrop = 0),
// the reference for what the active set and the retry rule cost in accuracy.
// With supersampling 1 (the DSCPhantom default) the image is a step function sampled at
// voxel centres: it carries no information on where a surface lies between two centres.
// supersampling > 1 adds partial-volume mixing (PhantomParameters::supersampling).
//
// Distance rules (the analytic surface of phase k is the zero set of
// Phantom::signedDistance(p, k)):
//   - min rule (headline): a DSCSeg interface vertex gets the smallest |signedDistance|
//     over the labels of the interface faces it belongs to (for a plain a|b vertex,
//     min(|d_a|, |d_b|)); a point of the voxel contour of label k gets |d_k|.
//   - max rule (stricter, the rule of Testing/Unit/CLISurfaceAccuracyTest.cxx): the
//     largest |signedDistance| over the same labels; for a voxel contour point, the labels
//     of the two voxels whose edge it lies on. It is a lower bound of the distance to the
//     true a|b interface (which lies on both surfaces), the min rule only to the nearer one.
#include <vtkDiscreteMarchingCubes.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "InterfaceDistances.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/PottsIcm.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Distances = bench::InterfaceDistances;
using bench::mean;
using bench::quantile;

// Interface faces: triangles shared by two tetrahedra of different labels. Every point of
// such a face counts once, with the labels of all interface faces it lies on.
Distances meshDistances(const TetMesh& m, const Phantom& phantom) {
  return bench::interfaceDistances(m.points, bench::interfaceLabelBits(m), phantom);
}

// Voxel surfaces: vtkDiscreteMarchingCubes once per label value k on the label map with the
// phantom's geometry (identity direction: index -> origin + index * spacing). Its points sit
// at the midpoints of voxel edges between a voxel of label k and one of another label.
Distances voxelSurfaceDistances(const LabelVolume& labels, const Phantom& phantom) {
  const ImageGeometry& g = labels.geometry;
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.size[0], g.size[1], g.size[2]);
  image->SetOrigin(g.origin[0], g.origin[1], g.origin[2]);
  image->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(labels.voxels.size()));
  for (std::size_t v = 0; v < labels.voxels.size(); ++v)
    scalars->SetValue(static_cast<vtkIdType>(v), static_cast<unsigned char>(labels.voxels[v]));
  image->GetPointData()->SetScalars(scalars);

  auto labelAt = [&](const std::array<int, 3>& i) {
    for (int a = 0; a < 3; ++a)
      if (i[a] < 0 || i[a] >= g.size[a]) return -1;
    return static_cast<int>(labels.at(i[0], i[1], i[2]));
  };
  Distances d;
  for (int k = 0; k < phantom.phaseCount(); ++k) {
    vtkNew<vtkDiscreteMarchingCubes> mc;
    mc->SetInputData(image);
    mc->SetValue(0, k);
    mc->Update();
    vtkPoints* pts = mc->GetOutput()->GetPoints();
    if (!pts) continue;
    for (vtkIdType n = 0; n < pts->GetNumberOfPoints(); ++n) {
      Point3 p;
      pts->GetPoint(n, p.data());
      const double dk = std::abs(phantom.signedDistance(p, k));
      // The edge: the axis whose index coordinate is (closest to) half-integer.
      std::array<double, 3> x;
      int axis = 0;
      double best = 1.0;
      for (int a = 0; a < 3; ++a) {
        x[a] = (p[a] - g.origin[a]) / g.spacing[a];
        const double off = std::abs(std::abs(x[a] - std::floor(x[a])) - 0.5);
        if (off < best) {
          best = off;
          axis = a;
        }
      }
      std::array<int, 3> lo, hi;
      for (int a = 0; a < 3; ++a) lo[a] = hi[a] = static_cast<int>(std::lround(x[a]));
      lo[axis] = static_cast<int>(std::floor(x[axis]));
      hi[axis] = lo[axis] + 1;
      const int la = labelAt(lo), lb = labelAt(hi);
      const int other = la == k ? lb : lb == k ? la : -1;
      const double dj = other >= 0 && other != k ? std::abs(phantom.signedDistance(p, other)) : dk;
      d.minRule.push_back(dk);
      d.maxRule.push_back(std::max(dk, dj));
    }
  }
  return d;
}

struct Row {
  std::string method;
  double correct;
  Distances d;
  double secs;
};

// Points closer than 0.01 mm: the default phantom's box faces lie exactly on voxel-edge
// midpoints, where a voxel surface is exact.
double percentBelow(const std::vector<double>& v, double limit) {
  const auto n = std::count_if(v.begin(), v.end(), [&](double x) { return x < limit; });
  return v.empty() ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(v.size());
}

void print(const std::string& kase, const Row& r) {
  std::printf("| %s | %s | %.2f | %.3f | %.3f | %.3f | %.3f | %.1f | %zu | %.2f |\n", kase.c_str(),
              r.method.c_str(), r.correct, mean(r.d.minRule), quantile(r.d.minRule, 0.95),
              quantile(r.d.minRule, 0.5), mean(r.d.maxRule), percentBelow(r.d.minRule, 0.01), r.d.minRule.size(),
              r.secs);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 100;
  const int supersampling = argc > 2 ? std::atoi(argv[2]) : 1;
  const int seed = argc > 3 ? std::atoi(argv[3]) : 1;
  const bool everyVertex = argc > 4 && std::string(argv[4]) == "every-vertex";
  if (size < 16 || size > 512 || supersampling < 1 || supersampling > 8 || seed < 1 || (argc > 4 && !everyVertex)) {
    std::fprintf(stderr,
                 "usage: DSCSurfaceDistanceBenchmark [size 16..512] [supersampling 1..8] [seed >= 1] [every-vertex]\n");
    return 2;
  }
  std::printf("| case | method | correct voxels %% | mean distance (mm) | 95th percentile (mm) | median (mm) | "
              "mean, max rule (mm) | points < 0.01 mm %% | points | time s |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::string> ratios;
  for (const double variance : {0.01, 0.1}) {
    PhantomParameters pp;
    pp.size = {size, size, size};
    pp.phases = 3;
    pp.noiseVariance = variance;
    pp.seed = static_cast<std::uint64_t>(seed);
    pp.supersampling = supersampling;
    const PhantomVolumes ph = generatePhantom(pp);
    const Phantom phantom = makeDefaultPhantom(pp);
    char kase[64];
    std::snprintf(kase, sizeof kase, "variance %.2f", variance);

    auto runDsc = [&](bool fairing, const char* name) {
      const auto t0 = Clock::now();
      SegmentationParameters sp;
      sp.interfaceFairing = fairing;
      if (everyVertex) {
        sp.freezeDisplacement = 0.0;
        sp.deform.repair.retryQualityDrop = 0.0;
      }
      const SegmentationResult r = segmentIntensity(ph.image, sp);
      const TetMesh mesh = physicalTetMesh(r.complex, ph.image.geometry);
      const LabelVolume dscLabels = labelVolumeOf(r.voxels, ph.image.geometry);
      Row row{name, 100.0 * baselines::correctVoxelFraction(dscLabels, ph.labels), meshDistances(mesh, phantom), 0.0};
      row.secs = seconds(t0);
      return row;
    };
    const Row dsc = runDsc(true, "DSCSeg");
    const Row unfaired = runDsc(false, "DSCSeg without interface fairing");

    // The Potts model at the beta of {0.01, 0.02, 0.05, 0.1, 0.2} with the most correct
    // voxels, as in DSCSegmentationBenchmark; the time is that one run's and its surface's.
    const baselines::BestPotts potts = baselines::bestPottsIcm(ph.image, 3, ph.labels);
    char name[64];
    std::snprintf(name, sizeof name, "Potts ICM (best beta %.2f) + discrete MC", potts.beta);
    auto t1 = Clock::now();
    Row pottsRow{name, 100.0 * potts.correct, voxelSurfaceDistances(potts.labels, phantom), 0.0};
    pottsRow.secs = potts.seconds + seconds(t1);

    const auto t0 = Clock::now();
    Row truth{"ground-truth labels + discrete MC", 100.0, voxelSurfaceDistances(ph.labels, phantom), 0.0};
    truth.secs = seconds(t0);

    for (const Row* row : std::initializer_list<const Row*>{&dsc, &unfaired, &pottsRow, &truth}) print(kase, *row);
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: DSCSeg mean / voxel-surface mean = %.2f (Potts), %.2f (ground truth); max rule %.2f, %.2f",
                  kase, mean(dsc.d.minRule) / mean(pottsRow.d.minRule), mean(dsc.d.minRule) / mean(truth.d.minRule),
                  mean(dsc.d.maxRule) / mean(pottsRow.d.maxRule), mean(dsc.d.maxRule) / mean(truth.d.maxRule));
    ratios.push_back(line);
  }
  std::printf("\n");
  for (const std::string& s : ratios) std::printf("%s\n", s.c_str());
  return 0;
}
