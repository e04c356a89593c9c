// CT padding: found below air when it stands apart; never in images of other units, nor
// in a noise-free image whose darkest phase is a constant.
#include <gtest/gtest.h>

#include "PaddedCtPhantom.h"
#include "dsc/Parallel.h"
#include "dsc/image/PaddingMask.h"

TEST(PaddingMask, FindsTheReconstructionCirclesPadding) {
  const dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom();
  const dsc::PaddingMask m = dsc::detectPadding(ct.hu);
  ASSERT_TRUE(m.found);
  EXPECT_EQ(m.value, -1500.0);
  EXPECT_GT(m.nextValue, -1200.0);
  EXPECT_EQ(m.padded, ct.padded);
}

// The window's image: padding at the lowest value inside, every other voxel as it was.
TEST(PaddingMask, RaisedPaddingLeavesTheRestAlone) {
  const dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom();
  const dsc::PaddingMask m = dsc::detectPadding(ct.hu);
  ASSERT_TRUE(m.found);
  const dsc::FloatVolume raised = dsc::withPaddingRaised(ct.hu, m);
  ASSERT_EQ(raised.voxels.size(), ct.hu.voxels.size());
  for (std::size_t i = 0; i < raised.voxels.size(); ++i)
    ASSERT_EQ(raised.voxels[i], ct.padded[i] ? static_cast<float>(m.nextValue) : ct.hu.voxels[i]) << i;
  EXPECT_EQ(dsc::withPaddingRaised(ct.hu, dsc::PaddingMask{}).voxels, ct.hu.voxels);
}

TEST(PaddingMask, NoneInOtherImages) {
  dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom();
  // Padding at air's clip value: nothing stands apart.
  for (std::size_t i = 0; i < ct.hu.voxels.size(); ++i)
    if (ct.padded[i]) ct.hu.voxels[i] = -1000.0f;
  EXPECT_FALSE(dsc::detectPadding(ct.hu).found);
  // A noise-free image of three constants in [0, 1].
  dsc::FloatVolume sharp;
  sharp.geometry.size = {8, 8, 8};
  sharp.voxels.assign(512, 0.0f);
  for (std::size_t i = 0; i < 512; ++i) sharp.voxels[i] = i % 3 == 0 ? 0.0f : (i % 3 == 1 ? 0.5f : 1.0f);
  EXPECT_FALSE(dsc::detectPadding(sharp).found);
  // A few voxels below air are not padding either.
  ct = dsc::test::paddedCtPhantom();
  for (std::size_t i = 0; i < ct.hu.voxels.size(); ++i)
    if (ct.padded[i]) ct.hu.voxels[i] = -1000.0f;
  ct.hu.voxels[0] = -3000.0f;
  EXPECT_FALSE(dsc::detectPadding(ct.hu).found);
}

// A scanner's slice size: the pass runs in chunks on all threads, and finds the same
// padding for any thread count.
TEST(PaddingMask, ALargeSliceIsMaskedTheSameOnAnyThreadCount) {
  const dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom(256, 12);  // 786,432 voxels
  for (const int threads : {1, 4}) {
    dsc::PaddingMask m;
    dsc::withThreads(threads, [&] { m = dsc::detectPadding(ct.hu); });
    ASSERT_TRUE(m.found) << threads;
    EXPECT_EQ(m.value, -1500.0);
    EXPECT_EQ(m.padded, ct.padded) << threads;
    long padded = 0;
    for (const std::uint8_t b : ct.padded) padded += b;
    EXPECT_EQ(m.voxels, padded);
  }
}
