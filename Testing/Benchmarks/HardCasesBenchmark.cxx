#include "HardCasesBenchmark.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "PercentCorrect.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/baselines/PottsIcm.h"
#include "dsc/mesh/Validator.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::bench {

namespace {

using Clock = std::chrono::steady_clock;

std::string fractions(const std::vector<std::uint8_t>& labels, int phases) {
  std::vector<double> n(static_cast<std::size_t>(phases), 0.0);
  for (std::uint8_t l : labels) n[l] += 1.0;
  std::ostringstream os;
  os.precision(1);
  os << std::fixed;
  for (int k = 0; k < phases; ++k) os << (k ? "/" : "") << 100.0 * n[static_cast<std::size_t>(k)] / labels.size();
  return os.str();
}

void row(const char* name, const PhantomParameters& pp, bool thinLayers = false) {
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  sp.phases = pp.phases;
  sp.refineThinLayers = thinLayers;
  const auto t0 = Clock::now();
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const double otsu = 100.0 * baselines::correctVoxelFraction(baselines::otsuLabels(ph.image, pp.phases), ph.labels);
  const double gauss =
      100.0 * baselines::correctVoxelFraction(baselines::gaussianOtsuLabels(ph.image, pp.phases), ph.labels);
  const double curv = 100.0 * baselines::correctVoxelFraction(
                                  baselines::curvatureDiffusionOtsuLabels(ph.image, pp.phases), ph.labels);
  const baselines::BestPotts potts = baselines::bestPottsIcm(ph.image, pp.phases, ph.labels);
  std::ostringstream means;
  means.precision(3);
  means << std::fixed;
  for (std::size_t k = 0; k < r.means.size(); ++k) means << (k ? "/" : "") << r.means[k];
  std::string warnings;
  for (const std::string& w : r.stats.warnings) warnings += (warnings.empty() ? "" : "; ") + w;
  std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f (%.2f) | %s | %s | %s | %s | %d%s | %.1f%s |\n", name,
              percentCorrect(r.voxels.labels, ph.labels), otsu, gauss, curv, 100.0 * potts.correct, potts.beta,
              fractions(ph.labels.voxels, pp.phases).c_str(), fractions(r.voxels.labels, pp.phases).c_str(),
              means.str().c_str(), warnings.empty() ? "-" : warnings.c_str(), r.stats.iterations,
              r.stats.converged ? "" : " (cap)", seconds, validateComplex(r.complex).ok() ? "" : " INVALID");
  std::fflush(stdout);
}

// Where a run on the electrode starts.
enum class Start {
  Truth,         // the phantom's own labels: where the model's minimum lies near the right answer
  CurvDiffOtsu,  // the curvature diffusion + Otsu labels
  Thresholds,    // DSCSeg's own start (the thresholds of the smoothed image)
  Staged,        // DSCSeg's own start at 1.5 mm, then its result's labels at the row's edge
};

const char* startName(Start s) {
  switch (s) {
    case Start::Truth: return "the truth";
    case Start::CurvDiffOtsu: return "CurvDiff+Otsu";
    case Start::Thresholds: return "DSCSeg's own";
    case Start::Staged: return "DSCSeg's own at 1.5 mm, then its labels";
  }
  return "";
}

// The electrode segmented from `start` for a blur, an alpha, an edge (0: the default) and
// the blur the model is told of (SegmentationParameters::blurSigma); Staged runs its first
// stage at firstAlpha. "start %": the initial mesh's right voxels (for Staged: the first
// stage's result's).
void ceilingRow(int size, Start from, double blur, double alpha, double edge, double modelBlur, double firstAlpha) {
  PhantomParameters pp;
  pp.layout = PhantomLayout::Electrode;
  pp.size = {size, size, size};
  pp.blurSigma = blur;
  pp.noiseVariance = 0.03;
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  sp.phases = 3;
  sp.alpha = alpha;
  sp.edgeLength = edge;
  sp.blurSigma = modelBlur;
  SegmentationParameters none = sp;  // the initial mesh as it is
  none.maxIterations = 0;
  none.interfaceFairing = false;
  none.finalQualityPass = false;
  std::vector<std::uint8_t> labels;
  double start = 0.0, firstStage = 0.0;  // Staged: the first stage's seconds count too
  if (from == Start::Truth) labels = ph.labels.voxels;
  if (from == Start::CurvDiffOtsu) labels = baselines::curvatureDiffusionOtsuLabels(ph.image, 3).voxels;
  if (from == Start::Staged) {
    SegmentationParameters first = sp;
    first.edgeLength = 1.5;
    first.alpha = firstAlpha;
    const auto t = Clock::now();
    labels = segmentIntensity(ph.image, first).voxels.labels;
    firstStage = std::chrono::duration<double>(Clock::now() - t).count();
    start = percentCorrect(labels, ph.labels);
  }
  const auto run = [&](const SegmentationParameters& q) {
    return from == Start::Thresholds ? segmentIntensity(ph.image, q)
                                     : segmentIntensityFromLabels(FloatVolume(ph.image), labels, {}, q);
  };
  if (from != Start::Staged) start = percentCorrect(run(none).voxels.labels, ph.labels);
  const auto t0 = Clock::now();
  const SegmentationResult r = run(sp);
  const double seconds = firstStage + std::chrono::duration<double>(Clock::now() - t0).count();
  char alphas[40];
  if (from == Start::Staged)
    std::snprintf(alphas, sizeof alphas, "%.2f, then %.2f", firstAlpha, alpha);
  else
    std::snprintf(alphas, sizeof alphas, "%.2f", alpha);
  std::printf("| %s | %.1f | %.1f | %s | %.1f | %.2f | %.2f | %s | %s | %d%s | %.1f%s |\n", startName(from), blur,
              modelBlur, alphas, r.stats.edgeLength, start, percentCorrect(r.voxels.labels, ph.labels),
              fractions(ph.labels.voxels, 3).c_str(), fractions(r.voxels.labels, 3).c_str(), r.stats.iterations,
              r.stats.converged ? "" : " (cap)", seconds, validateComplex(r.complex).ok() ? "" : " INVALID");
  std::fflush(stdout);
}

// One row of a table: where the run starts, the phantom's blur, alpha, the edge (0: the
// default) and the blur the model is told of.
struct CeilingRun {
  Start from;
  double blur, alpha, edge, modelBlur;
  double firstAlpha = 0.03;  // Staged: the first stage's alpha
};

int printTable(int size, std::initializer_list<CeilingRun> rows) {
  std::printf("| start | blur | model's blur | alpha | edge mm | start %% | DSCSeg %% | true fractions %% | "
              "DSCSeg fractions %% | iterations | DSCSeg s |\n|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|\n");
  for (const CeilingRun& r : rows) ceilingRow(size, r.from, r.blur, r.alpha, r.edge, r.modelBlur, r.firstAlpha);
  return 0;
}

int ceilingTable(int size) {
  return printTable(size, {{Start::Truth, 0.4, 0.1, 0.0, 0.0},
                           {Start::Truth, 0.4, 0.1, 1.5, 0.0},
                           {Start::Truth, 0.4, 0.03, 1.5, 0.0},
                           {Start::Truth, 0.4, 0.03, 1.0, 0.0},
                           {Start::Truth, 0.4, 0.01, 1.5, 0.0},
                           {Start::Truth, 0.0, 0.03, 1.5, 0.0},
                           {Start::CurvDiffOtsu, 0.4, 0.1, 0.0, 0.0},
                           {Start::CurvDiffOtsu, 0.4, 0.03, 1.5, 0.0},
                           {Start::CurvDiffOtsu, 0.4, 0.03, 1.0, 0.0},
                           {Start::Thresholds, 0.4, 0.03, 1.5, 0.0},
                           {Start::Thresholds, 0.4, 0.03, 1.0, 0.0},
                           {Start::Staged, 0.4, 0.03, 1.0, 0.0}});
}

// The same electrode with the model told of its blur (0.4 voxel).
int blurTable(int size) {
  return printTable(size, {{Start::Truth, 0.4, 0.03, 1.0, 0.4},
                           {Start::Thresholds, 0.4, 0.1, 0.0, 0.4},
                           {Start::Thresholds, 0.4, 0.03, 1.5, 0.4},
                           {Start::Thresholds, 0.4, 0.03, 1.0, 0.4},
                           {Start::Staged, 0.4, 0.03, 1.0, 0.4},
                           {Start::Staged, 0.4, 0.05, 1.0, 0.4}});
}

}  // namespace

int hardCasesBenchmark(int argc, char** argv) {
  const std::string cases = argc > 2 ? argv[2] : "electrode,five";
  const int size = argc > 3 ? std::atoi(argv[3]) : 0;
  if (size != 0 && (size < 32 || size > 512)) {
    std::fprintf(stderr, "DSCSegmentationBenchmark: error: size must be 32..512\n");
    return 2;
  }
  if (cases == "ceiling") return ceilingTable(size ? size : 128);
  if (cases == "blur") return blurTable(size ? size : 128);
  std::printf("| case | DSCSeg %% | Otsu %% | Gauss+Otsu %% | CurvDiff+Otsu %% | Potts ICM best %% (beta) | "
              "true fractions %% | DSCSeg fractions %% | DSCSeg means | warnings | iterations | DSCSeg s |\n"
              "|---|---:|---:|---:|---:|---:|---|---|---|---|---:|---:|\n");
  std::stringstream list(cases);
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name == "electrode") {
      PhantomParameters pp;
      pp.layout = PhantomLayout::Electrode;
      const int n = size ? size : 128;
      pp.size = {n, n, n};
      pp.blurSigma = 0.4;
      pp.noiseVariance = 0.03;
      row("electrode, blur 0.4, variance 0.03", pp);
    } else if (name == "layers") {
      for (const double variance : {0.01, 0.05}) {
        PhantomParameters pp;
        pp.layout = PhantomLayout::Layers;
        const int n = size ? size : 96;
        pp.size = {n, n, n};
        pp.noiseVariance = variance;
        const std::string label = "layers 1-3 voxels thick, variance " + std::to_string(variance).substr(0, 4);
        row(label.c_str(), pp);
        row((label + ", thin-layer refinement").c_str(), pp, true);
      }
    } else if (name == "five") {
      for (int seed = 1; seed <= 5; ++seed) {
        PhantomParameters pp;
        const int n = size ? size : 100;
        pp.size = {n, n, n};
        pp.phases = 5;
        pp.noiseVariance = 0.1;
        pp.seed = static_cast<std::uint64_t>(seed);
        const std::string label = "5 phases, variance 0.1, seed " + std::to_string(seed);
        row(label.c_str(), pp);
      }
    } else {
      std::fprintf(stderr, "DSCSegmentationBenchmark: error: unknown hard case '%s' (electrode, five, layers)\n",
                   name.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace dsc::bench
