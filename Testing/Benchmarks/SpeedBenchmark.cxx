// DSCSegmentationBenchmark speed: DSCSeg at its defaults against the voxel pipeline a
// user runs instead (curvature-anisotropic diffusion + multi-level Otsu in ITK, then
// CGAL Mesh_3 on that label map where DSCCgalMeshBenchmark is built), on the real cement
// micro-CT, its mirrored 256^3 and 512^3 tilings, and DSCPhantom volumes: wall time, CPU
// time, peak memory, tetrahedra, dihedral range, volume fractions. Also the thread
// scaling (1 and all threads) and the progress cadence.
#include "SpeedBenchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "BenchmarkSupport.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/io/ImageReader.h"
#include "dsc/mesh/Measures.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::bench {

namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Resets the kernel's peak-RSS mark (Linux >= 4.0), so that peakRssKb() afterwards is
// the peak of what follows plus what is resident now.
void resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}

struct Measured {
  double wall = 0, cpu = 0;
  long peakMb = 0;
};

template <class F>
Measured measure(F&& f) {
  resetPeakRss();
  const double c0 = cpuSeconds();
  const auto t0 = Clock::now();
  f();
  Measured m;
  m.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  m.cpu = cpuSeconds() - c0;
  m.peakMb = peakRssKb() / 1024;
  return m;
}

// Each tile of a 2x2x2 (4x4x4, ...) tiling is the volume reflected on the axes where its
// index is odd, so that the texture stays continuous across tile faces.
FloatVolume mirrorTile(const FloatVolume& v, int factor) {
  FloatVolume out;
  out.geometry = v.geometry;
  const auto& n = v.geometry.size;
  for (int a = 0; a < 3; ++a) out.geometry.size[a] = n[a] * factor;
  out.voxels.resize(out.geometry.voxelCount());
  for (int k = 0; k < out.geometry.size[2]; ++k)
    for (int j = 0; j < out.geometry.size[1]; ++j)
      for (int i = 0; i < out.geometry.size[0]; ++i) {
        auto src = [](int x, int m) { return (x / m) % 2 == 0 ? x % m : m - 1 - x % m; };
        out.at(i, j, k) = v.at(src(i, n[0]), src(j, n[1]), src(k, n[2]));
      }
  return out;
}

std::vector<double> fractions(const std::vector<std::uint8_t>& labels, int phases) {
  std::vector<double> f(phases, 0.0);
  for (std::uint8_t l : labels) f[l] += 1.0;
  for (double& x : f) x *= 100.0 / static_cast<double>(labels.size());
  return f;
}

std::string join(const std::vector<double>& v) {
  std::string s;
  char buf[32];
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.2f", k ? "/" : "", v[k]);
    s += buf;
  }
  return s;
}

struct Case {
  std::string name;
  FloatVolume image;  // rescaled to [0, 1]
  const LabelVolume* truth = nullptr;
};

void runCase(const Case& k, int threads, bool trace) {
  SegmentationParameters sp;
  sp.phases = 3;
  sp.threads = threads;
  SegmentationResult r;
  double lastReport = 0.0, longestGap = 0.0, lastFraction = -1.0;
  bool monotonic = true;
  const auto t0 = Clock::now();
  auto progress = [&](double fraction, const IterationReport& rep) {
    const double now = std::chrono::duration<double>(Clock::now() - t0).count();
    longestGap = std::max(longestGap, now - lastReport);
    lastReport = now;
    monotonic &= fraction >= lastFraction;
    lastFraction = fraction;
    if (trace)
      std::fprintf(stderr, "  it %3d  %6.2f s  fraction %.3f  E %.1f + %.1f  move %.4f  active %ld  tets %ld\n",
                   rep.iteration, now, fraction, rep.energyExternal, rep.energyInternal, rep.meanDisplacement,
                   rep.activeVertices, rep.tetrahedra);
    return true;
  };
  const Measured m = measure([&] { r = segmentIntensity(k.image, sp, progress); });
  const QualityStats q = qualityStats(r.complex);
  std::string correct = "";
  if (k.truth) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 100.0 * baselines::correctVoxelFraction(
                                                       LabelVolume{k.image.geometry, r.voxels.labels}, *k.truth));
    correct = buf;
  }
  std::printf("| %s | DSCSeg, %d thread%s | %.2f | %.2f | %ld | %ld | %.1f-%.1f | %s | %s | %d | %.2f / %.2f / %.2f / %.2f | %s %.2f s |\n",
              k.name.c_str(), threads, threads == 1 ? "" : "s", m.wall, m.cpu, m.peakMb,
              static_cast<long>(r.complex.tetCount()), q.minDihedral, q.maxDihedral,
              join(fractions(r.voxels.labels, sp.phases)).c_str(), correct.c_str(), r.stats.iterations,
              r.stats.secondsForces, r.stats.secondsMesh, r.stats.secondsRelabel, r.stats.secondsLabelling,
              monotonic ? "rising, longest gap" : "NOT MONOTONIC, longest gap", longestGap);
  std::fflush(stdout);
}

void runPipeline(const Case& k) {
  LabelVolume labels;
  const Measured m = measure([&] { labels = baselines::curvatureDiffusionOtsuLabels(k.image, 3); });
  std::string correct = "";
  if (k.truth) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 100.0 * baselines::correctVoxelFraction(labels, *k.truth));
    correct = buf;
  }
  std::printf("| %s | CurvDiff + Otsu (ITK) | %.2f | %.2f | %ld | | | %s | %s | | | |\n", k.name.c_str(), m.wall,
              m.cpu, m.peakMb, join(fractions(labels.voxels, 3)).c_str(), correct.c_str());
  std::fflush(stdout);
}

}  // namespace

int speedBenchmark(int argc, char** argv) {
  // speed [cases=cement,cement256,phantom100] [threads=0] [trace]
  const std::string cases = argc > 2 ? argv[2] : "cement,phantom100,cement256";
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const bool trace = argc > 4 && std::string(argv[4]) == "trace";
  const std::string cementPath = "../shared/data/qim3d/cement_128x128x128.tif";
  auto has = [&](const char* name) { return ("," + cases + ",").find("," + std::string(name) + ",") != std::string::npos; };
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("| volume | method | wall s | CPU s | peak MB | tetrahedra | dihedral deg | volume %% per phase | correct %% | iterations | s forces / mesh / relabel / labelling | progress |\n");
  std::printf("|---|---|---:|---:|---:|---:|---|---|---:|---:|---|---|\n");
  std::fflush(stdout);

  FloatVolume cement;
  if (has("cement") || has("cement256") || has("cement512")) {
    if (!std::ifstream(cementPath)) {
      std::fprintf(stderr, "speed: %s absent, cement cases skipped\n", cementPath.c_str());
    } else {
      cement = rescaleIntensity(readImage(cementPath).volume, RescaleSettings{});
    }
  }
  std::vector<Case> list;
  PhantomVolumes p100, p512;
  auto phantom = [](int n, double variance) {
    PhantomParameters pp;
    pp.size = {n, n, n};
    pp.noiseVariance = variance;
    pp.seed = 1;
    return generatePhantom(pp);
  };
  if (has("cement") && !cement.voxels.empty()) list.push_back({"cement 128^3", cement});
  if (has("phantom100")) {
    p100 = phantom(100, 0.1);
    list.push_back({"phantom 100^3, variance 0.1", p100.image, &p100.labels});
  }
  if (has("cement256") && !cement.voxels.empty()) list.push_back({"cement mirrored 256^3", mirrorTile(cement, 2)});
  if (has("phantom512")) {
    p512 = phantom(512, 0.05);
    list.push_back({"phantom 512^3, variance 0.05", p512.image, &p512.labels});
  }
  if (has("cement512") && !cement.voxels.empty()) list.push_back({"cement mirrored 512^3", mirrorTile(cement, 4)});
  for (const Case& k : list) {
    runPipeline(k);
    runCase(k, threads > 0 ? threads : hw, trace);
    if (threads == 0 && hw > 1) runCase(k, 1, false);
  }
  return 0;
}

}  // namespace dsc::bench
