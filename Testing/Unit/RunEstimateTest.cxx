// The run estimate is an upper bound of the peaks measured in Documentation/Benchmarks.md
// (a scheduler that asks for it must not kill the run), and grows with finer lattices.
#include <gtest/gtest.h>

#include "dsc/segmentation/RunEstimate.h"

TEST(RunEstimate, BoundsTheMeasuredPeaks) {
  struct Measured {
    std::uint64_t voxels, peakMB;
  };
  // cement 128^3, cement mirrored 256^3, phantom 512^3, cement mirrored 512^3
  for (const Measured m : {Measured{128ull * 128 * 128, 176}, Measured{256ull * 256 * 256, 1143},
                           Measured{512ull * 512 * 512, 5064}, Measured{512ull * 512 * 512, 7741}})
    EXPECT_GE(dsc::estimateRun(m.voxels).peakMB, m.peakMB) << m.voxels;
  EXPECT_LT(dsc::estimateRun(128ull * 128 * 128).peakMB, 400u);  // and is not absurd
}

TEST(RunEstimate, FinerLatticesNeedMoreAndTimeClassesFollowTheSeconds) {
  const std::uint64_t v = 200ull * 200 * 200;
  EXPECT_GT(dsc::estimateRun(v, 1.0).peakMB, dsc::estimateRun(v).peakMB);
  EXPECT_EQ(dsc::estimateRun(v, 3.0).peakMB, dsc::estimateRun(v).peakMB);
  EXPECT_EQ(dsc::estimateRun(1000).timeClass, "under a minute");
  EXPECT_EQ(dsc::estimateRun(512ull * 512 * 512).timeClass, "10-60 minutes");
  EXPECT_EQ(dsc::estimateRun(1024ull * 1024 * 1024).timeClass, "over an hour");
}
