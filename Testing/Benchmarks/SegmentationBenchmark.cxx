// Correct voxels of DSCSeg on DSCPhantom volumes against three voxel
// pipelines (multi-level Otsu, Gaussian smoothing + Otsu, curvature anisotropic diffusion
// + Otsu) and a Potts model, the time breakdown, and scaling with the volume size.
// Usage: DSCSegmentationBenchmark [accuracy|scaling|adaptivity|creases|tradeoff|seeds|all] [size=100]
//        DSCSegmentationBenchmark speed [cases] [threads] [trace] (SpeedBenchmark.h)
//        DSCSegmentationBenchmark hard [cases] [size] (HardCasesBenchmark.h)
//        DSCSegmentationBenchmark fibres [cases] [threads] (FibresBenchmark.h)
//        [edge voxels for accuracy and scaling, 0 = from the image]
// (tradeoff: fixed sizes; tradeoff and seeds are not part of "all")
#include <algorithm>
#include <chrono>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "BenchmarkSupport.h"
#include "FibresBenchmark.h"
#include "HardCasesBenchmark.h"
#include "PhaseCountBenchmark.h"
#include "PercentCorrect.h"
#include "SpeedBenchmark.h"
#include "dsc/HeapRetention.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/baselines/PottsIcm.h"
#include "InterfaceDistances.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Validator.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;


using bench::percentCorrect;

template <class F>
double timed(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// edgeVoxels 0: the defaults (edge length from the image); otherwise that edge.
void accuracy(int size, double edgeVoxels) {
  struct Case {
    int phases;
    double variance;
  };
  const Case cases[] = {{3, 0.003}, {3, 0.01}, {3, 0.05}, {3, 0.1}, {5, 0.02}, {5, 0.05}, {5, 0.1}};
  std::printf("| case | DSCSeg %% | Otsu %% | Gauss+Otsu %% | CurvDiff+Otsu %% | Potts ICM best %% (beta) | Potts s (best beta; all five) | DSCSeg s (forces/mesh/relabel/labelling) | iterations | tets initial/final | dihedral min-max | sampling, edge (mixedness; sigma/c) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---|---:|---|---|---|\n");
  for (const Case& k : cases) {
    PhantomParameters pp;
    pp.size = {size, size, size};
    pp.phases = k.phases;
    pp.noiseVariance = k.variance;
    pp.seed = 1;
    const PhantomVolumes ph = generatePhantom(pp);
    SegmentationParameters sp;
    sp.phases = k.phases;
    sp.edgeLength = edgeVoxels;  // 1 mm voxels
    SegmentationResult r;
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const double dsc = percentCorrect(r.voxels.labels, ph.labels);
    const double otsu = 100.0 * baselines::correctVoxelFraction(baselines::otsuLabels(ph.image, k.phases), ph.labels);
    const double gauss =
        100.0 * baselines::correctVoxelFraction(baselines::gaussianOtsuLabels(ph.image, k.phases), ph.labels);
    const double curv = 100.0 * baselines::correctVoxelFraction(
                                    baselines::curvatureDiffusionOtsuLabels(ph.image, k.phases), ph.labels);
    const baselines::BestPotts potts = baselines::bestPottsIcm(ph.image, k.phases, ph.labels);
    const QualityStats q = qualityStats(r.complex);
    std::printf("| %d phases, variance %.3f | %.2f | %.2f | %.2f | %.2f | %.2f (%.2f) | %.2f; %.2f | %.2f (%.2f/%.2f/%.2f/%.2f) | %d | %ld/%d | %.1f-%.1f%s | %s, %.0f (%.3f; %.3f) |\n",
                k.phases, k.variance, dsc, otsu, gauss, curv, 100.0 * potts.correct, potts.beta, potts.seconds,
                potts.allSeconds, s, r.stats.secondsForces,
                r.stats.secondsMesh, r.stats.secondsRelabel, r.stats.secondsLabelling, r.stats.iterations,
                r.stats.initialTetrahedra, r.complex.tetCount(), q.minDihedral, q.maxDihedral,
                validateComplex(r.complex).ok() ? "" : " INVALID", r.stats.nearestSampling ? "nearest" : "linear",
                r.stats.edgeLength, r.stats.imageModel.mixedness,
                r.stats.imageModel.noiseSigma / r.stats.imageModel.minContrast);
    std::fflush(stdout);
  }
}

// Over noise seeds: correct voxels of DSCSeg's defaults and of the best Potts
// model on the three-phase accuracy phantom at variance 0.05 and 0.1.
void seeds(int size) {
  std::printf("| seed | variance | DSCSeg %% (wrong voxels) | Potts ICM best %% (wrong voxels, beta) | sampling, edge |\n"
              "|---:|---:|---:|---:|---|\n");
  for (int seed = 1; seed <= 3; ++seed)
    for (double variance : {0.05, 0.1}) {
      PhantomParameters pp;
      pp.size = {size, size, size};
      pp.noiseVariance = variance;
      pp.seed = static_cast<std::uint64_t>(seed);
      const PhantomVolumes ph = generatePhantom(pp);
      const SegmentationResult r = segmentIntensity(ph.image, SegmentationParameters{});
      const baselines::BestPotts potts = baselines::bestPottsIcm(ph.image, 3, ph.labels);
      const double n = static_cast<double>(ph.labels.voxels.size());
      const double dsc = percentCorrect(r.voxels.labels, ph.labels);
      std::printf("| %d | %.2f | %.3f (%.0f) | %.3f (%.0f, %.2f) | %s, %.0f |\n", seed, variance, dsc,
                  n * (1.0 - dsc / 100.0), 100.0 * potts.correct, n * (1.0 - potts.correct), potts.beta,
                  r.stats.nearestSampling ? "nearest" : "linear", r.stats.edgeLength);
      std::fflush(stdout);
    }
}

void scaling(double edgeVoxels) {
  // CPU seconds beside wall seconds: on a shared machine the wall clock also counts the
  // other processes. "setup" is everything outside the iterations (smoothing, thresholds,
  // initial mesh and labels, fairing, final pass), "per iteration" the rest divided by the count.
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
    sp.edgeLength = edgeVoxels;  // 1 mm voxels; 0: from the image
    SegmentationResult r;
    const std::clock_t c0 = std::clock();
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const SegmentationStats& st = r.stats;
    const double inLoop = st.secondsForces + st.secondsMesh - st.secondsQualityPass - st.secondsFairing +
                          st.secondsRelabel + st.secondsLabelling;
    const double perIteration = (inLoop - st.secondsCoarsening) / std::max(1, st.iterations);
    std::printf("| %d^3 | %.2f | %.2f | %d | %.2f | %.2f | %.0f | %ld/%d | %.0f | %.0f | %.2f |\n", n, s, cpu, st.iterations,
                s - inLoop, st.secondsCoarsening, 1000.0 * perIteration, st.initialTetrahedra, r.complex.tetCount(),
                totalInterfaceArea(r.complex), bench::peakRssKb() / 1024.0, percentCorrect(r.voxels.labels, ph.labels));
    std::fflush(stdout);
  }
}

// Adaptivity: the same phantom with and without coarsening.
void adaptivity(int size) {
  std::printf("| run | correct %% | tets initial/final | final/initial | dihedral min-max | mean | seconds |\n");
  std::printf("|---|---:|---|---:|---|---:|---:|\n");
  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.noiseVariance = 0.01;
  pp.seed = 1;
  const PhantomVolumes ph = generatePhantom(pp);
  // Measured at edge length 3; the defaults take 2 on this sharp, low-noise image.
  for (double edge : {3.0, 0.0})
  for (int interval : {0, 5}) {
    SegmentationParameters sp;
    sp.coarseningInterval = interval;
    sp.edgeLength = edge;  // 1 mm voxels
    SegmentationResult r;
    const double s = timed([&] { r = segmentIntensity(ph.image, sp); });
    const QualityStats q = qualityStats(r.complex);
    std::printf("| edge %.0f%s, %s | %.2f | %ld/%d | %.1f %% | %.1f-%.1f | %.1f | %.2f |\n", r.stats.edgeLength,
                edge == 0.0 ? " (default)" : "", interval ? "coarsening every 5 iterations (default)" : "no coarsening",
                percentCorrect(r.voxels.labels, ph.labels), r.stats.initialTetrahedra, r.complex.tetCount(),
                100.0 * r.complex.tetCount() / r.stats.initialTetrahedra, q.minDihedral, q.maxDihedral,
                q.meanDihedral, s);
    std::fflush(stdout);
  }
}

}  // namespace

// Where DSCSeg's wrong voxels lie against the Potts model's, on the 3-phase
// phantom at variance 0.05: within 2 voxels of two faces of an axis-aligned cuboid
// (its edges, where the 6-neighbour Potts term, an L1 perimeter, costs nothing extra),
// or elsewhere.
void creases(int size) {
  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.noiseVariance = 0.05;
  pp.seed = 1;
  const PhantomVolumes ph = generatePhantom(pp);
  const Phantom phantom = makeDefaultPhantom(pp);
  const SegmentationResult r = segmentIntensity(ph.image, SegmentationParameters{});
  const baselines::BestPotts best = baselines::bestPottsIcm(ph.image, 3, ph.labels);
  const LabelVolume& potts = best.labels;
  auto nearCuboidEdge = [&](const Point3& local) {
    for (const PaintedShape& s : phantom.shapes()) {
      const Cuboid* c = std::get_if<Cuboid>(&s.shape);
      if (!c) continue;
      int near = 0;
      bool within = true;
      for (int a = 0; a < 3; ++a) {
        const double d = std::abs(local[a] - c->centre[a]) - c->halfSize[a];
        if (std::abs(d) < 2.0 * ph.image.geometry.spacing[a]) ++near;
        else if (d > 0.0) within = false;
      }
      if (within && near >= 2) return true;
    }
    return false;
  };
  // Wrong voxels near the cuboid edges or elsewhere; then by the primitive whose surface
  // is nearest (cuboid edges apart), and those given the middle phase within 2 voxels of
  // both outer phases (a layer of the middle phase along a 0|2 interface, where the
  // interpolated image passes through its mean).
  const auto& g = ph.image.geometry;
  const auto& shapes = phantom.shapes();
  // The default phantom's shapes in painting order (DefaultPhantom.cxx).
  const char* names[] = {"block", "inner ball", "side ball", "torus", "cap", "slab", "notch"};
  long region = 0, dscNear = 0, dscElse = 0, pottsNear = 0, pottsElse = 0;
  std::vector<std::array<long, 2>> dscBy(shapes.size(), {0, 0}), pottsBy(shapes.size(), {0, 0});
  long dscLayer = 0, pottsLayer = 0;
  auto truthAt = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) return -1;
    return static_cast<int>(ph.labels.at(i, j, k));
  };
  std::size_t v = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i, ++v) {
        const Point3 local{i * g.spacing[0], j * g.spacing[1], k * g.spacing[2]};
        const bool near = nearCuboidEdge(local);
        region += near;
        const int truth = ph.labels.voxels[v];
        const bool dscWrong = r.voxels.labels[v] != truth, pottsWrong = potts.voxels[v] != truth;
        (near ? dscNear : dscElse) += dscWrong;
        (near ? pottsNear : pottsElse) += pottsWrong;
        if (!dscWrong && !pottsWrong) continue;
        std::size_t nearest = 0;
        double nearestDistance = INFINITY;
        for (std::size_t s = 0; s < shapes.size(); ++s) {
          const double d = std::abs(signedDistance(shapes[s].shape, local));
          if (d < nearestDistance) {
            nearestDistance = d;
            nearest = s;
          }
        }
        bool has0 = false, has2 = false;
        for (int dk = -2; dk <= 2; ++dk)
          for (int dj = -2; dj <= 2; ++dj)
            for (int di = -2; di <= 2; ++di) {
              const int q = truthAt(i + di, j + dj, k + dk);
              has0 |= q == 0;
              has2 |= q == 2;
            }
        const bool layerZone = has0 && has2;
        const std::size_t edge = near ? 1 : 0;
        if (dscWrong) {
          ++dscBy[nearest][edge];
          dscLayer += layerZone && r.voxels.labels[v] == 1;
        }
        if (pottsWrong) {
          ++pottsBy[nearest][edge];
          pottsLayer += layerZone && potts.voxels[v] == 1;
        }
      }
  std::printf("| method | wrong voxels | near cuboid edges (%ld voxels) | elsewhere |\n|---|---:|---:|---:|\n", region);
  std::printf("| DSCSeg | %ld | %ld | %ld |\n", dscNear + dscElse, dscNear, dscElse);
  std::printf("| Potts ICM (beta %.2f) | %ld | %ld | %ld |\n", best.beta, pottsNear + pottsElse, pottsNear, pottsElse);

  std::printf("\nWrong voxels by the nearest primitive (cuboids: faces / edges):\n\n| method |");
  for (std::size_t s = 0; s < shapes.size() && s < 7; ++s) std::printf(" %s |", names[s]);
  std::printf(" middle phase between 0 and 2 |\n|---|");
  for (std::size_t s = 0; s < shapes.size() && s < 7; ++s) std::printf("---:|");
  std::printf("---:|\n");
  auto row = [&](const char* method, const std::vector<std::array<long, 2>>& by, long layer) {
    std::printf("| %s |", method);
    for (std::size_t s = 0; s < shapes.size() && s < 7; ++s) {
      if (std::holds_alternative<Cuboid>(shapes[s].shape)) std::printf(" %ld / %ld |", by[s][0], by[s][1]);
      else std::printf(" %ld |", by[s][0] + by[s][1]);  // near a cuboid's edge, nearer this surface
    }
    std::printf(" %ld |\n", layer);
  };
  row("DSCSeg", dscBy, dscLayer);
  row("Potts ICM", pottsBy, pottsLayer);
}

// Can one setting serve both the accuracy and the sub-voxel figures? Correct voxels on the accuracy
// phantom (100^3, three phases, variance 0.05 and 0.1) against the interface vertices'
// mean distance to the true surfaces on the partial-volume phantom (97^3, supersampling
// 4, variance 0.1; the min rule of DSCSurfaceDistanceBenchmark), for the default and for
// the samplings and finer and softer settings tried against the Potts model at variance 0.05.
void tradeoff() {
  auto phantomOf = [](int size, double variance, int supersampling) {
    PhantomParameters pp;
    pp.size = {size, size, size};
    pp.noiseVariance = variance;
    pp.seed = 1;
    pp.supersampling = supersampling;
    return pp;
  };
  const PhantomParameters p05 = phantomOf(100, 0.05, 1), p10 = phantomOf(100, 0.1, 1), pv = phantomOf(97, 0.1, 4);
  const PhantomVolumes a05 = generatePhantom(p05), a10 = generatePhantom(p10), partial = generatePhantom(pv);
  const Phantom partialShapes = makeDefaultPhantom(pv);
  struct Setting {
    const char* name;
    Sampling sampling;
    double alpha, edgeVoxels;  // edge 0: from the image
  };
  const Setting settings[] = {{"defaults (sampling and edge from the image)", Sampling::Auto, 0.1, 0.0},
                              {"linear, edge 3", Sampling::Linear, 0.1, 3.0},
                              {"linear, alpha 0.07", Sampling::Linear, 0.07, 3.0},
                              {"linear, alpha 0.07, edge 2", Sampling::Linear, 0.07, 2.0},
                              {"linear, edge 2", Sampling::Linear, 0.1, 2.0},
                              {"nearest, edge 3", Sampling::Nearest, 0.1, 3.0},
                              {"nearest, edge 2", Sampling::Nearest, 0.1, 2.0}};
  std::printf("| setting | correct %% variance 0.05 | correct %% variance 0.1 | partial volume, variance 0.1: correct %% | "
              "mean distance mm | tets final (variance 0.05) | s (variance 0.05) |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (const Setting& s : settings) {
    SegmentationParameters sp;
    sp.alpha = s.alpha;
    sp.sampling = s.sampling;
    sp.edgeLength = s.edgeVoxels;  // 1 mm voxels
    SegmentationResult r05;
    const double secs = timed([&] { r05 = segmentIntensity(a05.image, sp); });
    const SegmentationResult r10 = segmentIntensity(a10.image, sp);
    const SegmentationResult rp = segmentIntensity(partial.image, sp);
    const TetMesh mesh = physicalTetMesh(rp.complex, partial.image.geometry);
    const double distance = bench::mean(bench::interfaceDistances(mesh.points, bench::interfaceLabelBits(mesh), partialShapes).minRule);
    std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %d | %.2f |\n", s.name, percentCorrect(r05.voxels.labels, a05.labels),
                percentCorrect(r10.voxels.labels, a10.labels), percentCorrect(rp.voxels.labels, partial.labels), distance,
                static_cast<int>(r05.complex.tetCount()), secs);
    std::fflush(stdout);
  }
}

int main(int argc, char** argv) {
  dsc::retainFreedHeapMemory();  // as DSCSegmentation runs
  const std::string what = argc > 1 ? argv[1] : "all";
  if (what == "speed") return bench::speedBenchmark(argc, argv);
  if (what == "hard") return bench::hardCasesBenchmark(argc, argv);
  if (what == "fibres") return bench::fibresBenchmark(argc, argv);
  if (what == "phasecount") return bench::phaseCountBenchmark(argc, argv);
  const int size = argc > 2 ? std::atoi(argv[2]) : 100;
  if (size < 16 || size > 512) {
    std::fprintf(stderr, "DSCSegmentationBenchmark: error: size must be 16..512\n");
    return 2;
  }
  const double edgeVoxels = argc > 3 ? std::atof(argv[3]) : 0.0;
  if (!(edgeVoxels == 0.0 || (edgeVoxels >= 1.0 && edgeVoxels <= 10.0))) {
    std::fprintf(stderr, "DSCSegmentationBenchmark: error: edge must be 0 (from the image) or 1..10 voxels\n");
    return 2;
  }
  if (what == "accuracy" || what == "all") accuracy(size, edgeVoxels);
  if (what == "scaling" || what == "all") scaling(edgeVoxels);
  if (what == "adaptivity" || what == "all") adaptivity(size);
  if (what == "creases" || what == "all") creases(size);
  if (what == "tradeoff") tradeoff();
  if (what == "seeds") seeds(size);
  if (what != "accuracy" && what != "scaling" && what != "adaptivity" && what != "creases" && what != "tradeoff" &&
      what != "seeds" && what != "all") {
    std::fprintf(stderr,
                 "usage: DSCSegmentationBenchmark [accuracy|scaling|adaptivity|creases|tradeoff|seeds|all] [size] "
                 "[edge voxels], or speed|hard|fibres|phasecount (see their headers)\n");
    return 2;
  }
  return 0;
}
