#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/Parallel.h"
#include "dsc/segmentation/RampBands.h"

namespace dsc {
namespace {

constexpr int kN = 16;
const std::array<int, 3> kSize{kN, kN, kN};

std::size_t at(int x, int y, int z) { return static_cast<std::size_t>(x + kN * (y + kN * z)); }

// Below z = 8, classes along x: 0 below x = 8, `middle` voxels of class 1 from there,
// `after` beyond them. From z = 8, a layer of class 1 eight voxels thick (x from 4 to
// 11), which gives class 1 its grey. The image holds each class's grey (0, 0.5, 1) and,
// in the band, `bandValue`.
struct Edge {
  std::vector<std::uint8_t> classes;
  std::vector<float> image;
};

Edge edge(int middle, float bandValue, std::uint8_t after = 2) {
  Edge e;
  const std::size_t n = static_cast<std::size_t>(kN) * kN * kN;
  e.classes.resize(n);
  e.image.resize(n);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) {
        const bool band = z < 8 && x >= 8 && x < 8 + middle;
        const std::uint8_t c = z < 8 ? (x < 8 ? 0 : band ? 1 : after) : (x < 4 ? 0 : x < 12 ? 1 : after);
        e.classes[at(x, y, z)] = c;
        e.image[at(x, y, z)] = band ? bandValue : 0.5f * c;
      }
  return e;
}

TEST(RampBands, ABandOfTheMiddleClassOnADarkValueTakesTheDarkClass) {
  for (const int width : {1, 2}) {
    const Edge e = edge(width, 0.1f);
    std::vector<std::uint8_t> classes = e.classes;
    const RampBandStats s = resolveRampBands(kSize, e.image, {}, classes, 2);
    EXPECT_EQ(s.bandVoxels, static_cast<long>(width) * kN * 8) << width;
    EXPECT_EQ(s.changed, s.bandVoxels) << width;
    for (int y = 0; y < kN; ++y)
      for (int x = 8; x < 8 + width; ++x) EXPECT_EQ(classes[at(x, y, 5)], 0) << width;
    EXPECT_EQ(classes[at(8, 3, 10)], 1);  // the thick layer stays
  }
}

TEST(RampBands, ALayerOnItsOwnGreyStays) {
  const Edge e = edge(1, 0.5f);
  std::vector<std::uint8_t> classes = e.classes;
  const RampBandStats s = resolveRampBands(kSize, e.image, {}, classes, 2);
  EXPECT_EQ(s.bandVoxels, static_cast<long>(kN) * 8);
  EXPECT_EQ(s.changed, 0);
  EXPECT_EQ(classes, e.classes);
}

// One voxel of a real layer that the noise made dark is read with its neighbours along
// the layer: it stays.
TEST(RampBands, ANoisyVoxelOfALayerStays) {
  Edge e = edge(1, 0.5f);
  e.image[at(8, 5, 3)] = 0.1f;
  std::vector<std::uint8_t> classes = e.classes;
  EXPECT_EQ(resolveRampBands(kSize, e.image, {}, classes, 2).changed, 0);
  EXPECT_EQ(classes, e.classes);
}

// The smoothed image the classes came from follows them: a voxel that takes another class
// takes that class's mean there.
TEST(RampBands, TheSmoothedImageFollowsTheClasses) {
  const Edge e = edge(1, 0.1f);
  std::vector<float> smoothed = e.image;
  for (std::size_t v = 0; v < smoothed.size(); ++v)
    if (e.classes[v] == 0) smoothed[v] = 0.2f;  // the class's grey in the smoothed image
  std::vector<std::uint8_t> classes = e.classes;
  const RampBandStats s = resolveRampBands(kSize, e.image, {}, classes, 2, &smoothed);
  EXPECT_GT(s.changed, 0);
  EXPECT_FLOAT_EQ(smoothed[at(8, 2, 2)], 0.2f);
  EXPECT_FLOAT_EQ(smoothed[at(8, 2, 10)], e.image[at(8, 2, 10)]);  // the thick layer's
}

TEST(RampBands, ABrightValueTakesTheBrightClass) {
  const Edge e = edge(1, 0.9f);
  std::vector<std::uint8_t> classes = e.classes;
  resolveRampBands(kSize, e.image, {}, classes, 2);
  EXPECT_EQ(classes[at(8, 3, 3)], 2);
}

TEST(RampBands, WiderRunsAndRunsBetweenDarkerClassesAreNoBands) {
  const Edge wide = edge(3, 0.1f);
  std::vector<std::uint8_t> classes = wide.classes;
  EXPECT_EQ(resolveRampBands(kSize, wide.image, {}, classes, 2).bandVoxels, 0);
  // Class 1 between class 0 on both sides: a bright layer, not a ramp.
  const Edge peak = edge(1, 0.1f, 0);
  classes = peak.classes;
  EXPECT_EQ(resolveRampBands(kSize, peak.image, {}, classes, 2).bandVoxels, 0);
  EXPECT_EQ(classes, peak.classes);
}

TEST(RampBands, ExcludedVoxelsEndNoBand) {
  const Edge e = edge(1, 0.1f);
  std::vector<std::uint8_t> excluded(e.classes.size(), 0);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y) excluded[at(9, y, z)] = 1;  // the bright side's first voxels
  std::vector<std::uint8_t> classes = e.classes;
  EXPECT_EQ(resolveRampBands(kSize, e.image, excluded, classes, 2).bandVoxels, 0);
}

TEST(RampBands, TheSameForAnyThreadCount) {
  // A noisy three-class volume: classes by thresholds of a hashed grey.
  const std::size_t n = static_cast<std::size_t>(kN) * kN * kN;
  std::vector<float> image(n);
  std::vector<std::uint8_t> classes(n);
  std::uint32_t h = 12345;
  for (std::size_t v = 0; v < n; ++v) {
    h = h * 1664525u + 1013904223u;
    image[v] = static_cast<float>(h >> 8) / static_cast<float>(1u << 24);
    classes[v] = image[v] < 0.3f ? 0 : image[v] < 0.7f ? 1 : 2;
    image[v] = 0.5f * image[v] + 0.25f * ((h >> 4) & 1);  // values that disagree with some classes
  }
  std::vector<std::uint8_t> one = classes, four = classes;
  RampBandStats s1, s4;
  withThreads(1, [&] { s1 = resolveRampBands(kSize, image, {}, one, 2); });
  withThreads(4, [&] { s4 = resolveRampBands(kSize, image, {}, four, 2); });
  EXPECT_GT(s1.changed, 0);
  EXPECT_EQ(s1.bandVoxels, s4.bandVoxels);
  EXPECT_EQ(s1.changed, s4.changed);
  EXPECT_EQ(one, four);
}

}  // namespace
}  // namespace dsc
