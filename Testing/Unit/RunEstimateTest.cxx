// The run estimate is an upper bound of the peaks measured in Documentation/Benchmarks.md
// (a scheduler that asks for it must not kill the run), and grows with finer lattices,
// the thin-layer refinement and the blur model.
#include <gtest/gtest.h>

#include "dsc/segmentation/RunEstimate.h"

namespace {

struct Measured {
  std::uint64_t voxels, peakMB;
};

}  // namespace

TEST(RunEstimate, BoundsTheMeasuredPeaks) {
  // cement 128^3, cement mirrored 256^3, phantom 512^3, cement mirrored 512^3
  for (const Measured m : {Measured{128ull * 128 * 128, 176}, Measured{256ull * 256 * 256, 1143},
                           Measured{512ull * 512 * 512, 5064}, Measured{512ull * 512 * 512, 7741}})
    EXPECT_GE(dsc::estimateRun(m.voxels).peakMB, m.peakMB) << m.voxels;
  EXPECT_LT(dsc::estimateRun(128ull * 128 * 128).peakMB, 400u);  // and is not absurd
}

TEST(RunEstimate, BoundsTheMeasuredPeaksOfThinLayersAndTheBlurModel) {
  dsc::RunEstimateParameters thin;
  thin.thinLayers = true;
  // With --thin-layers (DSCSegmentation at its defaults otherwise, 2026-12-25): the cement
  // 128^3 and mirrored 256^3, the electrode phantom 128^3, the layers phantom 96^3.
  for (const Measured m : {Measured{128ull * 128 * 128, 211}, Measured{256ull * 256 * 256, 1252},
                           Measured{128ull * 128 * 128, 237}, Measured{96ull * 96 * 96, 163}})
    EXPECT_GE(dsc::estimateRun(m.voxels, thin).peakMB, m.peakMB) << m.voxels;
  // With --blur 0.5: the cement mirrored to 256^3; and the extra it took there (19 bytes
  // per voxel) on the 512^3 run whose default peak is within 8 % of the estimate (the
  // mirrored cement: 7741 MB).
  dsc::RunEstimateParameters blur;
  blur.blurModel = true;
  EXPECT_GE(dsc::estimateRun(256ull * 256 * 256, blur).peakMB, 908u);
  const std::uint64_t v512 = 512ull * 512 * 512;
  EXPECT_GE(dsc::estimateRun(v512, blur).peakMB, 7741u + 19u * v512 / (1 << 20));
  EXPECT_GT(dsc::estimateRun(v512, blur).seconds, dsc::estimateRun(v512).seconds);
  EXPECT_GT(dsc::estimateRun(v512, thin).seconds, dsc::estimateRun(v512, blur).seconds);
}

TEST(RunEstimate, FinerLatticesNeedMoreAndTimeClassesFollowTheSeconds) {
  const std::uint64_t v = 200ull * 200 * 200;
  dsc::RunEstimateParameters fine, coarse;
  fine.edgeVoxels = 1.0;
  coarse.edgeVoxels = 3.0;
  EXPECT_GT(dsc::estimateRun(v, fine).peakMB, dsc::estimateRun(v).peakMB);
  EXPECT_EQ(dsc::estimateRun(v, coarse).peakMB, dsc::estimateRun(v).peakMB);
  EXPECT_EQ(dsc::estimateRun(1000).timeClass, "under a minute");
  EXPECT_EQ(dsc::estimateRun(512ull * 512 * 512).timeClass, "10-60 minutes");
  EXPECT_EQ(dsc::estimateRun(1024ull * 1024 * 1024).timeClass, "over an hour");
}
