// The voxel baselines of the accuracy benchmark (Testing/Benchmarks/Baselines): accuracy
// ordering on phantoms, the Potts ICM energy invariant, the label agreement measure and
// determinism. 40^3 phantoms keep the whole program to a few seconds.
#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/LabelOrder.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/baselines/PottsIcm.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

using namespace dsc;
using namespace dsc::baselines;

PhantomVolumes phantom(int phases, double noiseVariance, int size = 40) {
  PhantomParameters p;
  p.size = {size, size, size};
  p.phases = phases;
  p.noiseVariance = noiseVariance;
  p.seed = 5;
  return generatePhantom(p);
}

TEST(OtsuLabels, CleanPhantomIsLabelledExactly) {
  for (int phases : {2, 3, 5}) {
    const auto ph = phantom(phases, 0.0);
    EXPECT_GE(correctVoxelFraction(otsuLabels(ph.image, phases), ph.labels), 0.9999) << phases << " phases";
  }
}

TEST(OtsuLabels, RejectsBadPhaseCountsAndEmptyImages) {
  const auto ph = phantom(3, 0.0, 8);
  EXPECT_THROW(otsuLabels(ph.image, 1), ParameterError);
  EXPECT_THROW(otsuLabels(ph.image, 256), ParameterError);
  EXPECT_THROW(otsuLabels(FloatVolume{}, 3), InputError);
  EXPECT_THROW(gaussianOtsuLabels(ph.image, 3, -1.0), ParameterError);
  EXPECT_THROW(curvatureDiffusionOtsuLabels(ph.image, 3, -1), ParameterError);
  EXPECT_THROW(curvatureDiffusionOtsuLabels(ph.image, 3, 5, 0.0), ParameterError);
  EXPECT_THROW(pottsIcmLabels(ph.image, 3, -0.1), ParameterError);
  EXPECT_THROW(pottsIcmLabels(ph.image, 3, 0.1, 0), ParameterError);
}

TEST(GaussianOtsuLabels, BeatsPlainOtsuAtHighNoise) {
  const auto ph = phantom(3, 0.1);
  const double otsu = correctVoxelFraction(otsuLabels(ph.image, 3), ph.labels);
  const double gauss = correctVoxelFraction(gaussianOtsuLabels(ph.image, 3), ph.labels);
  EXPECT_GT(gauss, otsu + 0.05) << "Otsu " << otsu << ", Gauss+Otsu " << gauss;
}

TEST(GaussianOtsuLabels, ZeroSigmaIsPlainOtsu) {
  const auto ph = phantom(3, 0.05);
  EXPECT_EQ(gaussianOtsuLabels(ph.image, 3, 0.0).voxels, otsuLabels(ph.image, 3).voxels);
}

TEST(CurvatureDiffusionOtsuLabels, BeatsPlainOtsuAtHighNoiseAndKeepsGeometry) {
  auto ph = phantom(3, 0.05);
  ph.image.geometry.origin = {-3.0, 2.0, 7.5};  // geometry must survive the ITK round trip
  ph.labels.geometry = ph.image.geometry;
  const LabelVolume labels = curvatureDiffusionOtsuLabels(ph.image, 3);
  EXPECT_TRUE(labels.geometry == ph.image.geometry);
  const double otsu = correctVoxelFraction(otsuLabels(ph.image, 3), ph.labels);
  EXPECT_GT(correctVoxelFraction(labels, ph.labels), otsu);
}

TEST(PottsIcm, EnergyNeverIncreasesAndMatchesItsDefinition) {
  const auto ph = phantom(3, 0.05);
  for (double beta : {0.0, 0.02, 0.1}) {
    const PottsResult r = pottsIcmLabels(ph.image, 3, beta);
    ASSERT_EQ(r.energyHistory.size(), static_cast<std::size_t>(r.sweeps) + 1);
    for (std::size_t s = 1; s < r.energyHistory.size(); ++s) {
      EXPECT_LE(r.energyHistory[s], r.energyHistory[s - 1] * (1 + 1e-12)) << "beta " << beta << " sweep " << s;
    }
    EXPECT_LT(r.energy, r.energyHistory.front()) << "beta " << beta;
    EXPECT_NEAR(pottsEnergy(ph.image, r.labels, r.means, beta), r.energy, 1e-9 * r.energy);
    ASSERT_EQ(r.means.size(), 3u);
    EXPECT_LT(r.means[0], r.means[1]);
    EXPECT_LT(r.means[1], r.means[2]);
  }
}

TEST(PottsIcm, ConvergesAndBeatsGaussianOtsuOnANoisyPhantom) {
  const auto ph = phantom(3, 0.05);
  const double gauss = correctVoxelFraction(gaussianOtsuLabels(ph.image, 3), ph.labels);
  const PottsResult r = pottsIcmLabels(ph.image, 3, 0.05);
  EXPECT_TRUE(r.converged);
  const double potts = correctVoxelFraction(r.labels, ph.labels);
  EXPECT_GT(potts, gauss) << "Gauss+Otsu " << gauss << ", Potts " << potts;
}

TEST(PottsIcm, EnergyCountsDisagreeingNeighbourPairs) {
  // 2x2x1 volume: labels 0 1 / 1 1 -> two disagreeing pairs; data term 0.
  FloatVolume image;
  image.geometry.size = {2, 2, 1};
  image.voxels = {0.0f, 1.0f, 1.0f, 1.0f};
  LabelVolume labels;
  labels.geometry = image.geometry;
  labels.voxels = {0, 1, 1, 1};
  EXPECT_DOUBLE_EQ(pottsEnergy(image, labels, {0.0, 1.0}, 0.5), 1.0);
  EXPECT_THROW(pottsEnergy(image, labels, {0.0}, 0.5), InputError);
}

TEST(LabelAgreement, IdenticalVolumesAgreeFullyAndMismatchedGeometryThrows) {
  const auto ph = phantom(3, 0.0, 12);
  EXPECT_DOUBLE_EQ(correctVoxelFraction(ph.labels, ph.labels), 1.0);
  LabelVolume other = ph.labels;
  other.voxels[0] = static_cast<unsigned char>(other.voxels[0] + 1);
  EXPECT_DOUBLE_EQ(correctVoxelFraction(other, ph.labels), 1.0 - 1.0 / 1728.0);
  other = ph.labels;
  other.geometry.spacing[1] = 2.0;
  EXPECT_THROW(correctVoxelFraction(other, ph.labels), ParameterError);
  const auto smaller = phantom(3, 0.0, 10);
  EXPECT_THROW(correctVoxelFraction(smaller.labels, ph.labels), ParameterError);
}

TEST(LabelOrder, RelabelByMeanOrdersLabelsDarkestFirst) {
  const auto ph = phantom(3, 0.0, 12);
  LabelVolume shuffled = ph.labels;
  applyLabelMap(shuffled, {2, 0, 1});
  const std::vector<int> map = relabelByMean(shuffled, ph.image, 3);
  EXPECT_EQ(map, (std::vector<int>{1, 2, 0}));
  applyLabelMap(shuffled, map);
  EXPECT_EQ(shuffled.voxels, ph.labels.voxels);
  // An ordered labelling maps to itself; an unused label goes last.
  EXPECT_EQ(relabelByMean(ph.labels, ph.image, 4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_THROW(relabelByMean(ph.labels, ph.image, 2), InputError);
}

TEST(VoxelBaselines, AreDeterministic) {
  const auto ph = phantom(3, 0.05);
  EXPECT_EQ(otsuLabels(ph.image, 3).voxels, otsuLabels(ph.image, 3).voxels);
  EXPECT_EQ(gaussianOtsuLabels(ph.image, 3).voxels, gaussianOtsuLabels(ph.image, 3).voxels);
  EXPECT_EQ(curvatureDiffusionOtsuLabels(ph.image, 3).voxels, curvatureDiffusionOtsuLabels(ph.image, 3).voxels);
  const PottsResult a = pottsIcmLabels(ph.image, 3, 0.05);
  const PottsResult b = pottsIcmLabels(ph.image, 3, 0.05);
  EXPECT_EQ(a.labels.voxels, b.labels.voxels);
  EXPECT_EQ(a.energyHistory, b.energyHistory);
  EXPECT_EQ(a.means, b.means);
}

}  // namespace
