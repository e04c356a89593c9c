#include "FibresBenchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "BenchmarkSupport.h"
#include "PercentCorrect.h"
#include "dsc/Parallel.h"
#include "dsc/baselines/PottsOnMaps.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/io/ImageReader.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Validator.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// 6-connected pieces of each label.
std::vector<int> voxelPieces(const LabelVolume& labels, int phases) {
  std::vector<int> pieces(static_cast<std::size_t>(phases), 0);
  std::vector<char> seen(labels.voxels.size(), 0);
  std::vector<std::size_t> stack;
  const auto& s = labels.geometry.size;
  for (std::size_t start = 0; start < labels.voxels.size(); ++start) {
    if (seen[start]) continue;
    const std::uint8_t l = labels.voxels[start];
    ++pieces[l];
    seen[start] = 1;
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(v % static_cast<std::size_t>(s[0]));
      const int j = static_cast<int>((v / static_cast<std::size_t>(s[0])) % static_cast<std::size_t>(s[1]));
      const int k = static_cast<int>(v / (static_cast<std::size_t>(s[0]) * static_cast<std::size_t>(s[1])));
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= s[0] || q[1] >= s[1] || q[2] >= s[2]) continue;
        const std::size_t u = labels.linearIndex(q[0], q[1], q[2]);
        if (!seen[u] && labels.voxels[u] == l) {
          seen[u] = 1;
          stack.push_back(u);
        }
      }
    }
  }
  return pieces;
}

std::string joined(const std::vector<int>& v) {
  std::ostringstream os;
  for (std::size_t k = 0; k < v.size(); ++k) os << (k ? "/" : "") << v[k];
  return os.str();
}

// The truth's labels renamed to the maps' by the permutation of the fibre labels (the
// matrix label 0 stays) that best matches the arg-max of the maps.
LabelVolume matchedTruth(const LabelVolume& truth, const LabelVolume& argmax, int phases, int firstFibre) {
  std::vector<int> perm(static_cast<std::size_t>(phases));
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  double bestScore = -1.0;
  do {
    long ok = 0;
    for (std::size_t v = 0; v < truth.voxels.size(); ++v) ok += perm[truth.voxels[v]] == argmax.voxels[v];
    if (ok > bestScore) {
      bestScore = static_cast<double>(ok);
      best = perm;
    }
  } while (std::next_permutation(perm.begin() + firstFibre, perm.end()));
  LabelVolume out = truth;
  for (auto& l : out.voxels) l = static_cast<std::uint8_t>(best[l]);
  return out;
}

void runCase(const char* name, const FloatVolume& image, const LabelVolume& truthIn, const OrientationParameters& op) {
  const int phases = static_cast<int>(op.directions.empty() ? op.classes : static_cast<int>(op.directions.size())) +
                     (op.matrix == MatrixPhase::None ? 0 : 1);
  auto t0 = Clock::now();
  const OrientationMaps om = orientationProbabilityMaps(image, op);
  const double filterSeconds = secondsSince(t0);
  std::printf("%s: %dx%dx%d voxels, orientation maps in %.2f s (sigma %.2f, rho %.2f mm); directions:", name,
              image.geometry.size[0], image.geometry.size[1], image.geometry.size[2], filterSeconds, om.sigmaMm, om.rhoMm);
  for (const auto& d : om.directions) std::printf(" [%s]", describeDirection(d, image.geometry).c_str());
  std::printf("\n\n");
  std::fflush(stdout);

  t0 = Clock::now();
  const LabelVolume argmax = baselines::argmaxLabels(om.maps);
  const double argmaxSeconds = secondsSince(t0) + filterSeconds;
  const LabelVolume truth = matchedTruth(truthIn, argmax, phases, om.matrixMap == 0 ? 1 : 0);
  if (om.matrixMap == 0) {  // how much of the error is resin against fibre
    long ok = 0;
    for (std::size_t v = 0; v < truth.voxels.size(); ++v) ok += (argmax.voxels[v] == 0) == (truth.voxels[v] == 0);
    std::printf("%s: resin against fibre right at %.2f %% of the voxels (arg-max)\n\n", name,
                100.0 * static_cast<double>(ok) / static_cast<double>(truth.voxels.size()));
  }
  std::printf("| case | method | correct %% | pieces per phase | s |\n|---|---|---:|---|---:|\n");
  std::printf("| %s | arg-max of the maps | %.2f | %s | %.1f |\n", name, percentCorrect(argmax.voxels, truth),
              joined(voxelPieces(argmax, phases)).c_str(), argmaxSeconds);
  std::fflush(stdout);

  double bestCorrect = -1.0, bestBeta = 0.0, pottsSeconds = 0.0;
  LabelVolume bestPotts;
  for (const double beta : {0.01, 0.02, 0.05, 0.1, 0.2}) {
    t0 = Clock::now();
    LabelVolume l = baselines::pottsOnMapsLabels(om.maps, beta);
    const double s = secondsSince(t0);
    const double c = percentCorrect(l.voxels, truth);
    if (c > bestCorrect) {
      bestCorrect = c;
      bestBeta = beta;
      bestPotts = std::move(l);
      pottsSeconds = s + filterSeconds;
    }
  }
  std::printf("| %s | Potts on the maps, best beta %.2f | %.2f | %s | %.1f |\n", name, bestBeta, bestCorrect,
              joined(voxelPieces(bestPotts, phases)).c_str(), pottsSeconds);
  std::fflush(stdout);

  SegmentationParameters sp;
  sp.phases = phases;
  t0 = Clock::now();
  const SegmentationResult r = segmentProbabilities(om.maps, sp);
  const double dscSeconds = secondsSince(t0) + filterSeconds;
  std::printf("| %s | DSCSeg on the maps | %.2f | %s (mesh: %s) | %.1f%s |\n\n", name,
              percentCorrect(r.voxels.labels, truth), joined(voxelPieces([&] {
                LabelVolume l;
                l.geometry = image.geometry;
                l.voxels = r.voxels.labels;
                return l;
              }(), phases)).c_str(),
              joined(componentsPerLabel(r.complex)).c_str(), dscSeconds,
              validateComplex(r.complex).ok() ? "" : " INVALID");
  std::fflush(stdout);
}

}  // namespace

int fibresBenchmark(int argc, char** argv) {
  const std::string cases = argc > 2 ? argv[2] : "laminate,weave";
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  int status = 0;
  withThreads(threads, [&] {
    if (cases.find("laminate") != std::string::npos) {
      PhantomParameters pp;
      pp.layout = PhantomLayout::Laminate;
      pp.phases = 5;
      pp.size = {128, 128, 128};
      pp.noiseVariance = 0.01;
      pp.supersampling = 2;
      const PhantomVolumes ph = generatePhantom(pp);
      OrientationParameters op;
      op.classes = 4;
      op.matrix = MatrixPhase::Intensity;
      runCase("laminate", ph.image, ph.labels, op);
    }
    if (cases.find("filter512") != std::string::npos) {  // the maps alone, at a user's size
      PhantomParameters pp;
      pp.layout = PhantomLayout::Laminate;
      pp.phases = 5;
      pp.size = {512, 512, 512};
      pp.noiseVariance = 0.01;
      const FloatVolume image = generatePhantom(pp).image;
      const long before = peakRssKb();
      OrientationParameters op;
      op.classes = 4;
      op.matrix = MatrixPhase::Intensity;
      const auto t0 = Clock::now();
      const OrientationMaps om = orientationProbabilityMaps(image, op);
      std::printf("laminate 512^3: orientation maps in %.1f s, peak %.0f MB (%.0f MB before), %zu maps\n",
                  secondsSince(t0), peakRssKb() / 1024.0, before / 1024.0, om.maps.size());
    }
    if (cases.find("weave") != std::string::npos) {
      const std::string dir = "../shared/data/puma/";
      try {
        ReadOptions ro;
        ro.spacing = std::array<double, 3>{1.0, 1.0, 1.0};
        const FloatVolume image = rescaleIntensity(readImage(dir + "small_weave.tif", ro).volume, RescaleSettings{});
        const FloatVolume tags = readImage(dir + "small_weave_tag.tif", ro).volume;
        LabelVolume truth;
        truth.geometry = tags.geometry;
        for (const float t : tags.voxels) truth.voxels.push_back(static_cast<std::uint8_t>(t));
        OrientationParameters op;
        op.classes = 2;
        op.matrix = MatrixPhase::Intensity;
        runCase("weave", image, truth, op);
      } catch (const std::exception& e) {
        std::printf("weave: skipped (%s)\n", e.what());
      }
    }
  });
  return status;
}

}  // namespace dsc::bench
