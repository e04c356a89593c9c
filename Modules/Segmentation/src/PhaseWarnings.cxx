#include "dsc/segmentation/PhaseWarnings.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "dsc/Parallel.h"

namespace dsc {

namespace {

std::string format(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, f, a, b, c, d);
  return buffer;
}

}  // namespace

std::vector<std::string> phaseWarnings(const std::vector<std::uint8_t>& labels, int phases,
                                       const std::vector<double>& means, double noiseSigma) {
  std::vector<std::string> out;
  if (labels.empty() || phases < 2) return out;
  // The voxels per phase, by chunks on all threads (exact counts, in any order).
  constexpr std::size_t kGrain = std::size_t{1} << 20;
  using Counts = std::array<std::uint64_t, 256>;
  const std::vector<Counts> parts = resultsInChunks<Counts>(labels.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    Counts c{};
    for (std::size_t i = begin; i < end; ++i) ++c[labels[i]];
    return c;
  });
  std::vector<double> count(static_cast<std::size_t>(phases), 0.0);
  for (const auto& c : parts)
    for (int k = 0; k < phases; ++k) count[static_cast<std::size_t>(k)] += static_cast<double>(c[static_cast<std::size_t>(k)]);
  const double n = static_cast<double>(labels.size());
  const bool intensity = static_cast<int>(means.size()) == phases;
  for (int k = 0; k < phases; ++k) {
    const double share = count[static_cast<std::size_t>(k)] / n;
    if (share >= kLostPhaseFraction) continue;
    std::string s = "phase " + std::to_string(k) + " holds " + format("%.3g %% of the volume", 100.0 * share);
    if (intensity) s += format(" (mean %.3f)", means[static_cast<std::size_t>(k)]);
    s += ": the image may hold fewer than " + std::to_string(phases) +
         " phases, or a phase too thin or too faint for the area weight (a smaller alpha with a finer edge keeps "
         "more of it, e.g. a third of the alpha and edges of 1.5 voxel lengths)";
    out.push_back(s);
  }
  if (intensity && noiseSigma > 0.0)
    for (int k = 0; k + 1 < phases; ++k) {
      if (count[static_cast<std::size_t>(k)] / n < kLostPhaseFraction ||
          count[static_cast<std::size_t>(k) + 1] / n < kLostPhaseFraction)
        continue;  // reported above
      const double gap = means[static_cast<std::size_t>(k) + 1] - means[static_cast<std::size_t>(k)];
      if (gap >= kIndistinctMeansSigmas * noiseSigma) continue;
      out.push_back("phases " + std::to_string(k) + " and " + std::to_string(k + 1) +
                    format(" have means %.3f and %.3f, %.2f noise sigmas apart (sigma %.3f)",
                           means[static_cast<std::size_t>(k)], means[static_cast<std::size_t>(k) + 1],
                           gap / noiseSigma, noiseSigma) +
                    ": they may be one phase split by shading or noise (try " + std::to_string(phases - 1) +
                    " phases), or share what was a thin phase that the area weight took in (a smaller alpha with a "
                    "finer edge keeps more of it, e.g. a third of the alpha and edges of 1.5 voxel lengths)");
    }
  return out;
}

}  // namespace dsc
