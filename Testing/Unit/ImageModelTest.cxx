// The image's own statistics that decide the segmentation's sampling and edge length:
// noise, contrast, and whether the voxels between two phases mix them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/IntensityHistogram.h"
#include "dsc/image/MixtureThresholds.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/ImageModel.h"

namespace dsc {
namespace {

PhantomParameters phantom(double variance, int supersampling = 1, double blur = 0.0) {
  PhantomParameters p;
  p.size = {48, 48, 48};
  p.phases = 3;
  p.intensities = {0.2, 0.5, 0.8};  // away from the clipping at 0 and 1
  p.noiseVariance = variance;
  p.supersampling = supersampling;
  p.blurSigma = blur;
  p.seed = 5;
  return p;
}

// The segmentation's first classification: mixture thresholds on the image smoothed by
// one voxel.
std::vector<std::uint8_t> firstClasses(const FloatVolume& image, int phases) {
  const FloatVolume smoothed = gaussianBlur(image, 1.0);
  const std::vector<double> t = fitMixtureThresholds(computeHistogram(smoothed, 256), phases).thresholds;
  std::vector<std::uint8_t> c(image.voxels.size());
  for (std::size_t v = 0; v < c.size(); ++v)
    c[v] = static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), smoothed.voxels[v]) - t.begin());
  return c;
}

ImageModelEstimate estimateOf(const PhantomParameters& p) {
  const PhantomVolumes v = generatePhantom(p);
  return estimateImageModel(v.image, firstClasses(v.image, p.phases), p.phases);
}

TEST(ImageModel, NoiseAndContrastOfASharpImage) {
  const ImageModelEstimate e = estimateOf(phantom(0.01));
  EXPECT_NEAR(e.noiseSigma, 0.1, 0.01);
  EXPECT_NEAR(e.minContrast, 0.3, 0.02);
  EXPECT_GT(e.transitionVoxels, 1000);
  EXPECT_LT(std::abs(e.mixedness), 0.1) << "each voxel is of one phase";
}

TEST(ImageModel, PartialVolumeAndBlurMixThePhases) {
  const double sharp = estimateOf(phantom(0.01)).mixedness;
  const double partial = estimateOf(phantom(0.01, 4)).mixedness;  // box filter of one voxel
  const double blurred = estimateOf(phantom(0.01, 1, 1.0)).mixedness;  // Gaussian, sigma 1 voxel
  EXPECT_GT(partial, 0.25);
  EXPECT_GT(blurred, 0.5);
  EXPECT_LT(sharp, partial);
  EXPECT_LT(partial, blurred);
}

TEST(ImageModel, FivePhasesSharpAndPartialVolume) {
  // Many phase pairs, junctions and thin layers: the sharp image stays below the rule's
  // bound and its partial-volume version above it.
  auto five = [](int supersampling) {
    PhantomParameters p;
    p.size = {61, 61, 61};
    p.phases = 5;
    p.noiseVariance = 0.02;
    p.supersampling = supersampling;
    p.seed = 5;
    return estimateOf(p).mixedness;
  };
  EXPECT_LT(five(1), 0.2);
  EXPECT_GT(five(4), 0.2);
}

TEST(ImageModel, APhaseSplitByThresholdsIsNoTransition) {
  // Practically one phase with noise: the first classification splits its noise into
  // three classes whose means are closer than twice the noise, so nothing is measured.
  PhantomParameters p = phantom(0.01);
  p.intensities = {0.5, 0.501, 0.502};
  const PhantomVolumes v = generatePhantom(p);
  const ImageModelEstimate e = estimateImageModel(v.image, firstClasses(v.image, 3), 3);
  EXPECT_TRUE(std::isnan(e.mixedness)) << e.mixedness;
  EXPECT_EQ(e.transitionVoxels, 0);

  const ImageModelEstimate one = estimateImageModel(v.image, std::vector<std::uint8_t>(v.image.voxels.size(), 0), 1);
  EXPECT_TRUE(std::isnan(one.mixedness));
  EXPECT_EQ(one.minContrast, 0.0);
  EXPECT_NEAR(one.noiseSigma, 0.1, 0.01);
}

// A volume of several chunks of slices (the pass runs on all threads): the estimate of
// one thread, the same for four, and like that of the same phantom at half the size.
TEST(ImageModel, TheSameOnAnyThreadCount) {
  PhantomParameters p = phantom(0.01);
  p.size = {96, 96, 96};  // 28 slices a chunk: 4 chunks
  const PhantomVolumes v = generatePhantom(p);
  const std::vector<std::uint8_t> classes = firstClasses(v.image, 3);
  ImageModelEstimate one, four;
  withThreads(1, [&] { one = estimateImageModel(v.image, classes, 3); });
  withThreads(4, [&] { four = estimateImageModel(v.image, classes, 3); });
  EXPECT_EQ(one.noiseSigma, four.noiseSigma);
  EXPECT_EQ(one.minContrast, four.minContrast);
  EXPECT_EQ(one.mixedness, four.mixedness);
  EXPECT_EQ(one.transitionVoxels, four.transitionVoxels);
  const ImageModelEstimate small = estimateOf(phantom(0.01));
  EXPECT_NEAR(one.noiseSigma, small.noiseSigma, 0.01);
  EXPECT_NEAR(one.minContrast, small.minContrast, 0.02);
  EXPECT_GT(one.transitionVoxels, 3 * small.transitionVoxels);  // twice the size: four times the area
}

TEST(ImageModel, RejectsMismatchedClasses) {
  const PhantomVolumes v = generatePhantom(phantom(0.0));
  EXPECT_THROW(estimateImageModel(v.image, std::vector<std::uint8_t>(10, 0), 3), ParameterError);
  EXPECT_THROW(estimateImageModel(v.image, std::vector<std::uint8_t>(v.image.voxels.size(), 0), 0), ParameterError);
}

}  // namespace
}  // namespace dsc
