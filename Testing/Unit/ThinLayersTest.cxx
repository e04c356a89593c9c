#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/segmentation/ThinLayers.h"

namespace dsc {
namespace {

constexpr int kN = 20;

std::size_t at(int x, int y, int z) { return static_cast<std::size_t>(x + kN * (y + kN * z)); }

// Class 0 below x = 10, class 2 from x = 10 + thickness, class 1 between.
std::vector<std::uint8_t> slab(int thickness) {
  std::vector<std::uint8_t> c(static_cast<std::size_t>(kN) * kN * kN);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) c[at(x, y, z)] = x < 10 ? 0 : x < 10 + thickness ? 1 : 2;
  return c;
}

const std::array<int, 3> kSize{kN, kN, kN};
const std::array<double, 3> kSpacing{1.0, 1.0, 1.0};

TEST(ThinLayers, ASheetOneOrTwoVoxelsThickIsThin) {
  for (const int thickness : {1, 2}) {
    const ThinLayers thin(kSize, kSpacing, slab(thickness), 2);
    // The four corner lines of the sheet have two neighbours across it, the rest three or four.
    EXPECT_EQ(thin.count(), static_cast<long>(thickness) * (kN * kN - 4)) << thickness;
    EXPECT_TRUE(thin.anyIn(Vec3(9.6, 3.0, 3.0), Vec3(10.4, 4.0, 4.0)));
    EXPECT_FALSE(thin.anyIn(Vec3(0.0, 0.0, 0.0), Vec3(9.4, 19.0, 19.0)));   // class 0 only
    EXPECT_FALSE(thin.anyIn(Vec3(12.6, 0.0, 0.0), Vec3(19.0, 19.0, 19.0)));  // class 2 only
  }
}

TEST(ThinLayers, AThickerSlabIsNot) {
  EXPECT_EQ(ThinLayers(kSize, kSpacing, slab(3), 2).count(), 0);
  EXPECT_EQ(ThinLayers(kSize, kSpacing, slab(3), 3).count(), 3L * (kN * kN - 4));
}

TEST(ThinLayers, SpecksAndStrandsOfNoiseAreNot) {
  std::vector<std::uint8_t> c(static_cast<std::size_t>(kN) * kN * kN, 0);
  c[at(5, 5, 5)] = 1;                                // a speck
  for (int z = 2; z < 18; ++z) c[at(12, 12, z)] = 2;  // a strand one voxel wide: two neighbours in it
  c[at(8, 14, 3)] = c[at(9, 14, 3)] = 1;              // a pair
  EXPECT_EQ(ThinLayers(kSize, kSpacing, c, 2).count(), 0);
}

TEST(ThinLayers, ALayerAtTheBoxFaceIsNotBoundedAndUnclassifiedVoxelsBoundNothing) {
  std::vector<std::uint8_t> c = slab(1);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y) c[at(9, y, z)] = 255;  // no class before the layer
  EXPECT_EQ(ThinLayers(kSize, kSpacing, c, 2).count(), 0);
  std::vector<std::uint8_t> face(static_cast<std::size_t>(kN) * kN * kN, 0);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y) face[at(0, y, z)] = 1;  // on the box face: one side only
  EXPECT_EQ(ThinLayers(kSize, kSpacing, face, 2).count(), 0);
}

TEST(ThinLayers, TheBoxQueryUsesTheSpacing) {
  const ThinLayers thin(kSize, {2.0, 1.0, 1.0}, slab(1), 2);
  EXPECT_TRUE(thin.anyIn(Vec3(19.5, 0.0, 0.0), Vec3(20.5, 1.0, 1.0)));  // voxel x = 10 at 20 mm
  EXPECT_FALSE(thin.anyIn(Vec3(10.5, 0.0, 0.0), Vec3(19.5, 1.0, 1.0)));
  EXPECT_TRUE(ThinLayers().empty());
  EXPECT_FALSE(ThinLayers().anyIn(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 1.0, 1.0)));
}

}  // namespace
}  // namespace dsc
