// The automatic phase count: distinct histogram modes, not plateaus between them or
// noise in the tails.
#include <cmath>

#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/image/PhaseCount.h"

namespace {

// 256 bins over [0, 1]: Gaussian peaks (centre, sigma, voxels) plus a flat plateau.
dsc::IntensityHistogram histogram(const std::vector<std::array<double, 3>>& peaks, double plateauLo = 0.0,
                                  double plateauHi = 0.0, double plateauCount = 0.0) {
  dsc::IntensityHistogram h;
  h.counts.assign(256, 0);
  for (int b = 0; b < 256; ++b) {
    const double x = h.binCentre(b);
    double c = 0.0;
    for (const auto& p : peaks) c += p[2] * h.binWidth() / (std::sqrt(2.0 * M_PI) * p[1]) *
                                     std::exp(-0.5 * std::pow((x - p[0]) / p[1], 2));
    if (x >= plateauLo && x < plateauHi) c += plateauCount;
    h.counts[static_cast<std::size_t>(b)] = static_cast<std::uint64_t>(std::lround(c));
  }
  return h;
}

}  // namespace

TEST(PhaseCount, CountsDistinctModesOnly) {
  // Three phases of very unequal size, with partial-volume plateaus between them.
  const auto h = histogram({{0.1, 0.02, 7.5e5}, {0.5, 0.03, 2e5}, {0.9, 0.02, 2e4}}, 0.15, 0.45, 300.0);
  const dsc::PhaseCountChoice c = dsc::choosePhaseCount(h);
  EXPECT_EQ(c.phases, 3);
  int counted = 0;
  for (const auto& m : c.modes) counted += m.counted;
  EXPECT_EQ(counted, 3);
  // Two peaks closer than their widths make one mode: the minimum of 2.
  EXPECT_EQ(dsc::choosePhaseCount(histogram({{0.50, 0.05, 1e5}, {0.55, 0.05, 1e5}})).phases, 2);
  // Seven distinct phases: clamped to the maximum.
  std::vector<std::array<double, 3>> seven;
  for (int k = 0; k < 7; ++k) seven.push_back({0.07 + 0.14 * k, 0.01, 1e5});
  EXPECT_EQ(dsc::choosePhaseCount(histogram(seven)).phases, 6);
  dsc::PhaseCountParameters p;
  p.maxPhases = 8;
  EXPECT_EQ(dsc::choosePhaseCount(histogram(seven), p).phases, 7);
}

TEST(PhaseCount, RefusesEmptyHistogramsAndBadBounds) {
  dsc::IntensityHistogram h;
  h.counts.assign(256, 0);
  EXPECT_THROW(dsc::choosePhaseCount(h), dsc::InputError);
  dsc::PhaseCountParameters p;
  p.minPhases = 1;
  EXPECT_THROW(dsc::choosePhaseCount(histogram({{0.5, 0.05, 1e5}}), p), dsc::ParameterError);
}
