// Intensity rescaling to [0,1] and volume statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/image/VolumeStatistics.h"

namespace {

dsc::FloatVolume ramp(int n) {  // values 0 .. n^3-1
  dsc::FloatVolume v;
  v.geometry.size = {n, n, n};
  for (int i = 0; i < n * n * n; ++i) v.voxels.push_back(static_cast<float>(i));
  return v;
}

}  // namespace

TEST(Rescale, MinMaxMapsTheRangeOntoZeroOne) {
  dsc::FloatVolume v = ramp(4);
  v.voxels[5] = -1000.0f;
  v.voxels[7] = 3000.0f;
  const auto out = dsc::rescaleIntensity(v, {});
  EXPECT_FLOAT_EQ(out.voxels[5], 0.0f);
  EXPECT_FLOAT_EQ(out.voxels[7], 1.0f);
  EXPECT_NEAR(out.voxels[6], (6.0 + 1000.0) / 4000.0, 1e-6);
  EXPECT_TRUE(out.geometry == v.geometry);
}

TEST(Rescale, PercentilesInterpolateAndClamp) {
  const dsc::FloatVolume v = ramp(10);  // 0..999
  dsc::RescaleSettings s;
  s.method = dsc::RescaleMethod::Percentile;
  s.lowPercentile = 10.0;
  s.highPercentile = 90.0;
  const auto w = dsc::rescaleWindow(v, s);
  EXPECT_NEAR(w.low, 99.9, 1e-9);  // 0.1 * 999
  EXPECT_NEAR(w.high, 899.1, 1e-9);
  const auto out = dsc::applyWindow(v, w);
  EXPECT_FLOAT_EQ(out.voxels[0], 0.0f);
  EXPECT_FLOAT_EQ(out.voxels[999], 1.0f);
  s.lowPercentile = 0.5;
  s.highPercentile = 99.5;
  const auto robust = dsc::rescaleWindow(v, s);
  EXPECT_NEAR(robust.low, 4.995, 1e-9);
  EXPECT_NEAR(robust.high, 994.005, 1e-9);
}

TEST(Rescale, FixedWindowIsAHounsfieldWindow) {
  dsc::FloatVolume v;
  v.geometry.size = {3, 1, 1};
  v.voxels = {-1024.0f, 40.0f, 2000.0f};
  dsc::RescaleSettings s;
  s.method = dsc::RescaleMethod::Window;
  s.windowLow = -160.0;
  s.windowHigh = 240.0;
  const auto out = dsc::rescaleIntensity(v, s);
  EXPECT_FLOAT_EQ(out.voxels[0], 0.0f);
  EXPECT_FLOAT_EQ(out.voxels[1], 0.5f);
  EXPECT_FLOAT_EQ(out.voxels[2], 1.0f);
}

TEST(Rescale, BadSettingsAndConstantImagesAreRefused) {
  dsc::FloatVolume v = ramp(3);
  dsc::RescaleSettings s;
  s.method = dsc::RescaleMethod::Window;
  s.windowLow = 5;
  s.windowHigh = 5;
  EXPECT_THROW(dsc::rescaleWindow(v, s), dsc::ParameterError);
  s.method = dsc::RescaleMethod::Percentile;
  s.lowPercentile = 60;
  s.highPercentile = 40;
  EXPECT_THROW(dsc::rescaleWindow(v, s), dsc::ParameterError);
  std::fill(v.voxels.begin(), v.voxels.end(), 7.0f);
  EXPECT_THROW(dsc::rescaleWindow(v, {}), dsc::InputError);
  EXPECT_THROW(dsc::parseRescaleMethod("gamma"), dsc::ParameterError);
  EXPECT_EQ(dsc::parseRescaleMethod("percentile"), dsc::RescaleMethod::Percentile);
}

TEST(VolumeStatistics, FindsNonFiniteVoxels) {
  dsc::FloatVolume v = ramp(3);
  EXPECT_NO_THROW(dsc::requireFiniteNonEmpty(v, "x"));
  v.voxels[13] = std::numeric_limits<float>::quiet_NaN();
  v.voxels[20] = std::numeric_limits<float>::infinity();
  const auto s = dsc::computeStatistics(v);
  EXPECT_EQ(s.nonFiniteCount, 2u);
  EXPECT_EQ(s.firstNonFinite, 13u);
  EXPECT_EQ(s.maximum, 26.0);
  try {
    dsc::requireFiniteNonEmpty(v, "scan.nrrd");
    FAIL();
  } catch (const dsc::InputError& e) {
    EXPECT_STREQ(e.what(), "scan.nrrd: 2 voxel(s) are NaN or infinite (first at index 1,1,1)");
  }
  dsc::FloatVolume empty;
  EXPECT_THROW(dsc::requireFiniteNonEmpty(empty, "e"), dsc::InputError);
}

// Over many chunks of voxels (on all threads): the first non-finite voxel by index, the
// range and the mean, the same for any thread count.
TEST(VolumeStatistics, ManyChunksGiveOneAnswer) {
  dsc::FloatVolume v;
  v.geometry.size = {100, 100, 100};
  v.voxels.resize(v.geometry.voxelCount());
  for (std::size_t i = 0; i < v.voxels.size(); ++i) v.voxels[i] = static_cast<float>((i * 7919) % 1000) / 10.0f - 20.0f;
  v.voxels[700001] = std::numeric_limits<float>::infinity();
  v.voxels[300007] = std::numeric_limits<float>::quiet_NaN();
  long double finite = 0.0L;
  for (const float x : v.voxels)
    if (std::isfinite(x)) finite += x;
  dsc::VolumeStatistics one, four;
  dsc::withThreads(1, [&] { one = dsc::computeStatistics(v); });
  dsc::withThreads(4, [&] { four = dsc::computeStatistics(v); });
  EXPECT_EQ(one.nonFiniteCount, 2u);
  EXPECT_EQ(one.firstNonFinite, 300007u);
  EXPECT_EQ(one.minimum, -20.0);
  EXPECT_NEAR(one.maximum, 79.9, 1e-5);
  EXPECT_NEAR(one.mean, static_cast<double>(finite / (v.voxels.size() - 2)), 1e-9);
  EXPECT_EQ(four.nonFiniteCount, one.nonFiniteCount);
  EXPECT_EQ(four.firstNonFinite, one.firstNonFinite);
  EXPECT_EQ(four.minimum, one.minimum);
  EXPECT_EQ(four.maximum, one.maximum);
  EXPECT_EQ(four.mean, one.mean);
}
