#include "PhaseCountBenchmark.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dsc/image/IntensityRescale.h"
#include "dsc/image/PaddingMask.h"
#include "dsc/io/ImageReader.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::bench {

namespace {

void row(const std::string& name, const FloatVolume& image, const std::vector<std::uint8_t>& excluded,
         const char* truth) {
  SegmentationParameters p;
  p.phases = kAutoPhases;
  const auto t0 = std::chrono::steady_clock::now();
  const PhaseCountChoice c = automaticPhaseCount(image, excluded, p);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("| %s | %s | %d |", name.c_str(), truth, c.phases);
  for (const PhaseCountCandidate& k : c.candidates) std::printf(" %d: %.0f%s", k.phases, k.energy, k.counted ? "" : " (empty class)");
  std::printf(" | %.2f |\n", seconds);
  std::fflush(stdout);
}

}  // namespace

int phaseCountBenchmark(int, char**) {
  std::printf("| volume | true phases | chosen | energy per count (voxel units) | s |\n|---|---:|---:|---|---:|\n");
  for (const auto& [phases, variance] : std::vector<std::pair<int, double>>{
           {3, 0.003}, {3, 0.01}, {3, 0.05}, {3, 0.1}, {5, 0.02}, {5, 0.05}, {5, 0.1}}) {
    PhantomParameters pp;
    pp.phases = phases;
    pp.noiseVariance = variance;
    char name[64];
    std::snprintf(name, sizeof name, "accuracy phantom, %d phases, variance %g", phases, variance);
    row(name, generatePhantom(pp).image, {}, phases == 3 ? "3" : "5");
  }
  PhantomParameters electrode;
  electrode.layout = PhantomLayout::Electrode;
  electrode.size = {128, 128, 128};
  electrode.blurSigma = 0.4;
  electrode.noiseVariance = 0.03;
  row("electrode, blur 0.4, variance 0.03", generatePhantom(electrode).image, {}, "3");
  for (const char* path : {"../shared/data/qim3d/bone_128x128x128.tif", "../shared/data/qim3d/cement_128x128x128.tif",
                           "../shared/data/cranium_ct/cranium_ct.nrrd"}) {
    if (!std::ifstream(path)) {
      std::fprintf(stderr, "phasecount: %s absent, skipped\n", path);
      continue;
    }
    // As the CLI reads a scan: padding outside the model, the rest rescaled by its range.
    const LoadedImage scan = readImage(path);
    PaddingParameters pp;
    pp.declared = scan.info.declaredPadding;
    const PaddingMask padding = detectPadding(scan.volume, pp);
    const FloatVolume rescaled =
        applyWindow(scan.volume, rescaleWindow(withPaddingRaised(scan.volume, padding), RescaleSettings{}));
    row(std::string("`") + (std::string(path).substr(std::string("../shared/data/").size())) + "`", rescaled,
        padding.padded, "-");
  }
  return 0;
}

}  // namespace dsc::bench
