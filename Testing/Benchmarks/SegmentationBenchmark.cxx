// Figures of issue 4: correct voxels of DSCSeg on DSCPhantom volumes against three voxel
// pipelines (multi-level Otsu, Gaussian smoothing + Otsu, curvature anisotropic diffusion
// + Otsu) and a Potts model, the time breakdown, and scaling with the volume size.
// Usage: DSCSegmentationBenchmark [accuracy|scaling|adaptivity|all] [size=100]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <string>

#include "BenchmarkSupport.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/baselines/PottsIcm.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Validator.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;


double percent(const std::vector<std::uint8_t>& labels, const LabelVolume& truth) {
  long ok = 0;
  for (std::size_t v = 0; v < labels.size(); ++v) ok += labels[v] == truth.voxels[v];
  return 100.0 * ok / static_cast<double>(labels.size());
}

template <class F>
double timed(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void accuracy(int size) {
  struct Case {
    int phases;
    double variance;
  };
  const Case cases[] = {{3, 0.003}, {3, 0.01}, {3, 0.05}, {3, 0.1}, {5, 0.02}, {5, 0.05}, {5, 0.1}};
  std::printf("| case | DSCSeg %% | Otsu %% | Gauss+Otsu %% | CurvDiff+Otsu %% | Potts ICM best %% (beta) | DSCSeg s (forces/mesh/relabel/labelling) | iterations | tets initial/final | dihedral min-max |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---:|---|---|\n");
  for (const Case& k : cases) {
    PhantomParameters pp;
    pp.size = {size, size, size};
    pp.phases = k.phases;
    pp.noiseVariance = k.variance;
    pp.seed = 1;
    const PhantomVolumes ph = generatePhantom(pp);
    SegmentationParameters sp;
    sp.phases = k.phases;
    SegmentationResult r;
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const double dsc = percent(r.voxels.labels, ph.labels);
    const double otsu = 100.0 * baselines::correctVoxelFraction(baselines::otsuLabels(ph.image, k.phases), ph.labels);
    const double gauss =
        100.0 * baselines::correctVoxelFraction(baselines::gaussianOtsuLabels(ph.image, k.phases), ph.labels);
    const double curv = 100.0 * baselines::correctVoxelFraction(
                                    baselines::curvatureDiffusionOtsuLabels(ph.image, k.phases), ph.labels);
    double potts = 0.0, bestBeta = 0.0;
    for (double beta : {0.01, 0.02, 0.05, 0.1, 0.2}) {
      const double q =
          100.0 * baselines::correctVoxelFraction(baselines::pottsIcmLabels(ph.image, k.phases, beta).labels, ph.labels);
      if (q > potts) {
        potts = q;
        bestBeta = beta;
      }
    }
    const QualityStats q = qualityStats(r.complex);
    std::printf("| %d phases, variance %.3f | %.2f | %.2f | %.2f | %.2f | %.2f (%.2f) | %.2f (%.2f/%.2f/%.2f/%.2f) | %d | %ld/%d | %.1f-%.1f%s |\n",
                k.phases, k.variance, dsc, otsu, gauss, curv, potts, bestBeta, s, r.stats.secondsForces,
                r.stats.secondsMesh, r.stats.secondsRelabel, r.stats.secondsLabelling, r.stats.iterations,
                r.stats.initialTetrahedra, r.complex.tetCount(), q.minDihedral, q.maxDihedral,
                validateComplex(r.complex).ok() ? "" : " INVALID");
    std::fflush(stdout);
  }
}

void scaling() {
  // CPU seconds beside wall seconds: on a shared machine the wall clock also counts the
  // other processes. "setup" is everything outside the iterations (smoothing, thresholds,
  // initial mesh and labels, final pass), "per iteration" the rest divided by the count.
  std::printf("| size | seconds | CPU s | iterations | setup s | coarsening s | per iteration ms | tets initial/final | interface area mm^2 | peak RSS MB | correct %% |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|\n");
  for (int n : {64, 128, 256}) {
    PhantomParameters pp;
    pp.size = {n, n, n};
    pp.phases = 3;
    pp.noiseVariance = 0.01;
    pp.seed = 1;
    const PhantomVolumes ph = generatePhantom(pp);
    SegmentationParameters sp;
    SegmentationResult r;
    const std::clock_t c0 = std::clock();
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const SegmentationStats& st = r.stats;
    const double inLoop = st.secondsForces + st.secondsMesh - st.secondsQualityPass + st.secondsRelabel + st.secondsLabelling;
    const double perIteration = (inLoop - st.secondsCoarsening) / std::max(1, st.iterations);
    std::printf("| %d^3 | %.2f | %.2f | %d | %.2f | %.2f | %.0f | %ld/%d | %.0f | %.0f | %.2f |\n", n, s, cpu, st.iterations,
                s - inLoop, st.secondsCoarsening, 1000.0 * perIteration, st.initialTetrahedra, r.complex.tetCount(),
                totalInterfaceArea(r.complex), bench::peakRssKb() / 1024.0, percent(r.voxels.labels, ph.labels));
    std::fflush(stdout);
  }
}

// Issue 5: the same phantom with and without coarsening.
void adaptivity(int size) {
  std::printf("| run | correct %% | tets initial/final | final/initial | dihedral min-max | mean | seconds |\n");
  std::printf("|---|---:|---|---:|---|---:|---:|\n");
  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.noiseVariance = 0.01;
  pp.seed = 1;
  const PhantomVolumes ph = generatePhantom(pp);
  for (int interval : {0, 5}) {
    SegmentationParameters sp;
    sp.coarseningInterval = interval;
    SegmentationResult r;
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const QualityStats q = qualityStats(r.complex);
    std::printf("| %s | %.2f | %ld/%d | %.1f %% | %.1f-%.1f | %.1f | %.2f |\n",
                interval ? "coarsening every 5 iterations (default)" : "no coarsening",
                percent(r.voxels.labels, ph.labels), r.stats.initialTetrahedra, r.complex.tetCount(),
                100.0 * r.complex.tetCount() / r.stats.initialTetrahedra, q.minDihedral, q.maxDihedral,
                q.meanDihedral, s);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  const int size = argc > 2 ? std::atoi(argv[2]) : 100;
  if (size < 16 || size > 512) {
    std::fprintf(stderr, "DSCSegmentationBenchmark: error: size must be 16..512\n");
    return 2;
  }
  if (what == "accuracy" || what == "all") accuracy(size);
  if (what == "scaling" || what == "all") scaling();
  if (what == "adaptivity" || what == "all") adaptivity(size);
  if (what != "accuracy" && what != "scaling" && what != "adaptivity" && what != "all") {
    std::fprintf(stderr, "usage: DSCSegmentationBenchmark [accuracy|scaling|adaptivity|all] [size]\n");
    return 2;
  }
  return 0;
}
