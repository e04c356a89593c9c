// CT padding: found below air when it stands apart; never in images of other units, nor
// in a noise-free image whose darkest phase is a constant.
#include <gtest/gtest.h>

#include "PaddedCtPhantom.h"
#include "dsc/image/PaddingMask.h"

TEST(PaddingMask, FindsTheReconstructionCirclesPadding) {
  const dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom();
  const dsc::PaddingMask m = dsc::detectPadding(ct.hu);
  ASSERT_TRUE(m.found);
  EXPECT_EQ(m.value, -1500.0);
  EXPECT_GT(m.nextValue, -1200.0);
  EXPECT_EQ(m.padded, ct.padded);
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
