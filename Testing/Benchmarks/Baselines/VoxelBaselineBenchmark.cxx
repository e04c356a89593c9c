// Accuracy and time of the voxel baselines (Otsu, Gaussian + Otsu, curvature diffusion +
// Otsu, Potts ICM over a sweep of beta) on the default phantom at several noise levels:
// the reference figures the DSC segmentation is compared against. Prints Markdown.
// Usage: DSCVoxelBaselineBenchmark [size=100] [case ...]   (cases: see --help)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/baselines/PottsIcm.h"
#include "dsc/phantom/GeneratePhantom.h"

using namespace dsc;
using namespace dsc::baselines;

namespace {

constexpr std::uint64_t kSeed = 1;  // fixed: every run sees the same noise
const std::vector<double> kBetas{0.01, 0.02, 0.05, 0.1, 0.2};

struct Case {
  std::string name;
  int phases;
  double noiseVariance;
};

const std::vector<Case>& allCases() {
  static const std::vector<Case> cases{
      {"3p-v0.003", 3, 0.003}, {"3p-v0.01", 3, 0.01}, {"3p-v0.05", 3, 0.05}, {"3p-v0.1", 3, 0.1},
      {"5p-v0.02", 5, 0.02},   {"5p-v0.05", 5, 0.05}, {"5p-v0.1", 5, 0.1}};
  return cases;
}

void usage(std::FILE* out) {
  std::fprintf(out, "Usage: DSCVoxelBaselineBenchmark [size=100] [case ...]\n  cases:");
  for (const Case& c : allCases()) std::fprintf(out, " %s", c.name.c_str());
  std::fprintf(out, "\n  (default: all; NpvV = N phases, noise variance V)\n");
}

template <typename F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Row {
  double otsu = 0, gauss = 0, curv = 0, potts = 0, bestBeta = 0;
};

Row runCase(const Case& c, int size) {
  PhantomParameters p;
  p.size = {size, size, size};
  p.phases = c.phases;
  p.noiseVariance = c.noiseVariance;
  p.seed = kSeed;
  const PhantomVolumes ph = generatePhantom(p);
  auto print = [&](const char* method, double fraction, double time, const std::string& notes) {
    std::printf("| %s | %s | %.2f | %.3f | %s |\n", c.name.c_str(), method, 100.0 * fraction, time, notes.c_str());
    std::fflush(stdout);
  };
  Row row;
  LabelVolume labels;
  double t = seconds([&] { labels = otsuLabels(ph.image, c.phases); });
  row.otsu = correctVoxelFraction(labels, ph.labels);
  print("Otsu", row.otsu, t, "");

  const double tGauss = seconds([&] { labels = gaussianOtsuLabels(ph.image, c.phases, 1.0); });
  row.gauss = correctVoxelFraction(labels, ph.labels);
  print("Gauss+Otsu", row.gauss, tGauss, "sigma 1 voxel");

  t = seconds([&] { labels = curvatureDiffusionOtsuLabels(ph.image, c.phases); });
  row.curv = correctVoxelFraction(labels, ph.labels);
  print("CurvDiff+Otsu", row.curv, t, "10 iterations, conductance 1, time step 0.0625");

  row.potts = -1.0;
  for (const double beta : kBetas) {
    PottsResult r;
    t = seconds([&] { r = pottsIcmLabels(ph.image, c.phases, beta); });
    const double fraction = correctVoxelFraction(r.labels, ph.labels);
    char notes[160];
    std::snprintf(notes, sizeof notes, "beta %g: %d sweeps%s, ~%.0f ms/sweep, E %.6g -> %.6g", beta, r.sweeps,
                  r.converged ? "" : " (cap)", 1000.0 * (t - tGauss) / r.sweeps, r.energyHistory.front(), r.energy);
    print("Potts ICM", fraction, t, notes);
    if (fraction > row.potts) {
      row.potts = fraction;
      row.bestBeta = beta;
    }
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 100;
  std::vector<Case> cases;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "-h" || arg == "--help") {
      usage(stdout);
      return 0;
    }
    if (a == 1 && arg.find_first_not_of("0123456789") == std::string::npos) {
      size = std::atoi(arg.c_str());
      continue;
    }
    bool found = false;
    for (const Case& c : allCases()) {
      if (c.name == arg) {
        cases.push_back(c);
        found = true;
      }
    }
    if (!found) {
      std::fprintf(stderr, "DSCVoxelBaselineBenchmark: unknown case '%s' (see --help)\n", arg.c_str());
      return 2;
    }
  }
  if (cases.empty()) cases = allCases();

  try {
    PhantomParameters sizeOnly;  // reject a bad size before the table header is printed
    sizeOnly.size = {size, size, size};
    validate(sizeOnly);
    std::printf("Default phantom, %d^3 voxels of 1 mm, no blur, supersampling 1, noise seed %llu.\n\n", size,
                static_cast<unsigned long long>(kSeed));
    std::printf("| case | method | correct %% | time s | notes |\n|---|---|---:|---:|---|\n");
    std::vector<Row> rows;
    for (const Case& c : cases) rows.push_back(runCase(c, size));

    // Best beta is chosen against the ground truth: an oracle upper bound for ICM.
    std::printf("\n| case | Otsu | Gauss+Otsu | CurvDiff+Otsu | Potts ICM (best beta) |\n|---|---:|---:|---:|---:|\n");
    for (std::size_t n = 0; n < cases.size(); ++n) {
      const Row& r = rows[n];
      std::printf("| %s | %.2f | %.2f | %.2f | %.2f (%g) |\n", cases[n].name.c_str(), 100 * r.otsu, 100 * r.gauss,
                  100 * r.curv, 100 * r.potts, r.bestBeta);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "DSCVoxelBaselineBenchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
