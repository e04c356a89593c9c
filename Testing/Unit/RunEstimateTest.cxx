// The run estimate is an upper bound of the peaks measured in Documentation/Benchmarks.md
// (a scheduler that asks for it must not kill the run), and grows with finer lattices,
// the thin-layer refinement and the blur model.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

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

// The peaks with an option and without it (Documentation/Batch.md, "Jobs and memory"):
// the estimate bounds the first, and adds at least what the option added.
TEST(RunEstimate, BoundsWhatTheThinLayersAndTheBlurModelAdd) {
  struct WithAndWithout {
    std::uint64_t voxels, withMB, withoutMB;
  };
  dsc::RunEstimateParameters thin, blur;
  thin.thinLayers = true;
  blur.blurModel = true;
  const std::pair<dsc::RunEstimateParameters, WithAndWithout> measured[] = {
      {thin, {128ull * 128 * 128, 211, 127}},   // cement 128^3
      {thin, {256ull * 256 * 256, 1252, 601}},  // the cement mirrored to 256^3
      {thin, {128ull * 128 * 128, 237, 145}},   // the electrode phantom
      {thin, {96ull * 96 * 96, 163, 95}},       // the layers phantom
      {blur, {256ull * 256 * 256, 925, 601}},   // the cement mirrored to 256^3, --blur 0.5
  };
  for (const auto& [option, m] : measured) {
    const std::uint64_t with = dsc::estimateRun(m.voxels, option).peakMB, without = dsc::estimateRun(m.voxels).peakMB;
    EXPECT_GE(with, m.withMB) << m.voxels;
    EXPECT_GE(with - without, m.withMB - m.withoutMB) << m.voxels;
  }
  const std::uint64_t v512 = 512ull * 512 * 512;
  EXPECT_GT(dsc::estimateRun(v512, blur).seconds, dsc::estimateRun(v512).seconds);
  EXPECT_GT(dsc::estimateRun(v512, thin).seconds, dsc::estimateRun(v512, blur).seconds);
}

TEST(RunEstimate, StaysFiniteForAnyEdge) {
  dsc::RunEstimateParameters tiny;
  tiny.edgeVoxels = 1e-300;
  const dsc::RunEstimate e = dsc::estimateRun(1024ull * 1024 * 1024, tiny);
  EXPECT_GT(e.peakMB, 1000000000u);
  EXPECT_TRUE(std::isfinite(e.seconds));
  EXPECT_EQ(e.timeClass, "over an hour");
}

TEST(RunEstimate, FinerLatticesNeedMoreAndTimeClassesFollowTheSeconds) {
  const std::uint64_t v = 200ull * 200 * 200;
  dsc::RunEstimateParameters fine, coarse;
  fine.edgeVoxels = 1.0;
  coarse.edgeVoxels = 3.0;
  EXPECT_GT(dsc::estimateRun(v, fine).peakMB, dsc::estimateRun(v).peakMB);
  EXPECT_EQ(dsc::estimateRun(v, coarse).peakMB, dsc::estimateRun(v).peakMB);
  // Voxel lengths are cube roots of the voxel volume, as --edge-voxels counts them.
  EXPECT_DOUBLE_EQ(dsc::edgeInVoxelLengths(1.0, {0.5, 0.5, 4.0}), 1.0);
  EXPECT_DOUBLE_EQ(dsc::edgeInVoxelLengths(3.0, {1.0, 1.0, 1.0}), 3.0);
  EXPECT_EQ(dsc::estimateRun(1000).timeClass, "under a minute");
  EXPECT_EQ(dsc::estimateRun(512ull * 512 * 512).timeClass, "10-60 minutes");
  EXPECT_EQ(dsc::estimateRun(1024ull * 1024 * 1024).timeClass, "over an hour");
}
