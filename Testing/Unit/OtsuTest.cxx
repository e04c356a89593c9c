// Multi-level Otsu thresholds, against phantoms and itk::OtsuMultipleThresholdsCalculator.
#include <gtest/gtest.h>

#include <itkHistogram.h>
#include <itkOtsuMultipleThresholdsCalculator.h>

#include <cstdint>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/IntensityHistogram.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

dsc::FloatVolume phantomImage(int phases, double noiseVariance, double blur = 0.0) {
  dsc::PhantomParameters p;
  p.size = {64, 64, 64};
  p.phases = phases;
  p.noiseVariance = noiseVariance;
  p.blurSigma = blur;
  p.seed = 11;
  return dsc::generatePhantom(p).image;
}

std::vector<double> itkThresholds(const dsc::IntensityHistogram& h, int classes) {
  using Histogram = itk::Statistics::Histogram<double>;
  auto histogram = Histogram::New();
  Histogram::SizeType size(1);
  size[0] = static_cast<Histogram::SizeValueType>(h.binCount());
  Histogram::MeasurementVectorType lower(1), upper(1);
  lower[0] = h.low;
  upper[0] = h.high;
  histogram->SetMeasurementVectorSize(1);
  histogram->Initialize(size, lower, upper);
  for (int b = 0; b < h.binCount(); ++b) {
    histogram->SetFrequency(static_cast<Histogram::InstanceIdentifier>(b),
                            static_cast<double>(h.counts[static_cast<std::size_t>(b)]));
  }
  auto calculator = itk::OtsuMultipleThresholdsCalculator<Histogram>::New();
  calculator->SetInputHistogram(histogram);
  calculator->SetNumberOfThresholds(static_cast<itk::SizeValueType>(classes - 1));
  calculator->Compute();
  return calculator->GetOutput();
}

}  // namespace

TEST(Otsu, ThresholdsOfACleanThreePhasePhantomFallBetweenThePhases) {
  const auto image = phantomImage(3, 0.0);  // intensities 0, 0.5, 1
  const auto t = dsc::otsuThresholds(image, 3);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_GT(t[0], 0.0);
  EXPECT_LT(t[0], 0.5);
  EXPECT_GT(t[1], 0.5);
  EXPECT_LT(t[1], 1.0);
}

TEST(Otsu, ThresholdsOfCleanPhantomsFallBetweenThePhasesForUpToEightPhases) {
  for (int n = 2; n <= 8; ++n) {
    const auto t = dsc::otsuThresholds(phantomImage(n, 0.0), n, 256);
    ASSERT_EQ(static_cast<int>(t.size()), n - 1);
    for (int k = 0; k + 1 < n; ++k) {
      EXPECT_GT(t[static_cast<std::size_t>(k)], static_cast<double>(k) / (n - 1)) << "N=" << n << " k=" << k;
      EXPECT_LT(t[static_cast<std::size_t>(k)], static_cast<double>(k + 1) / (n - 1)) << "N=" << n << " k=" << k;
    }
  }
}

// With noise, Otsu separates the phases while they are few; for N >= 5 the large
// background class draws thresholds into itself (a property of Otsu, not a bug).
TEST(Otsu, ThresholdsOfNoisyPhantomsFallBetweenThePhases) {
  for (int n = 2; n <= 4; ++n) {
    const auto image = phantomImage(n, 0.002, 0.5);
    const auto t = dsc::otsuThresholds(image, n, 256);
    ASSERT_EQ(static_cast<int>(t.size()), n - 1);
    for (int k = 0; k + 1 < n; ++k) {
      EXPECT_GT(t[static_cast<std::size_t>(k)], static_cast<double>(k) / (n - 1)) << "N=" << n << " k=" << k;
      EXPECT_LT(t[static_cast<std::size_t>(k)], static_cast<double>(k + 1) / (n - 1)) << "N=" << n << " k=" << k;
    }
  }
}

TEST(Otsu, DynamicProgrammingEqualsExhaustiveSearch) {
  const auto image = phantomImage(5, 0.004, 0.7);
  for (int classes = 2; classes <= 4; ++classes) {
    const auto h = dsc::computeHistogram(image, 256);
    EXPECT_EQ(dsc::otsuThresholdBins(h, classes, dsc::OtsuSearch::Exhaustive),
              dsc::otsuThresholdBins(h, classes, dsc::OtsuSearch::DynamicProgramming))
        << classes << " classes";
  }
  const auto coarse = dsc::computeHistogram(image, 48);
  EXPECT_EQ(dsc::otsuThresholdBins(coarse, 5, dsc::OtsuSearch::Exhaustive),
            dsc::otsuThresholdBins(coarse, 5, dsc::OtsuSearch::DynamicProgramming));
}

TEST(Otsu, MatchesItkOtsuMultipleThresholdsCalculator) {
  const auto image = phantomImage(4, 0.003, 0.6);
  for (int classes = 2; classes <= 4; ++classes) {
    const auto h = dsc::computeHistogram(image, 256);
    const auto ours = dsc::otsuThresholds(h, classes);
    const auto theirs = itkThresholds(h, classes);
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t k = 0; k < ours.size(); ++k) EXPECT_NEAR(ours[k], theirs[k], 1e-12) << classes << " classes";
  }
  // Larger N (our dynamic programming) on a coarser histogram, so ITK's search stays quick.
  const auto h = dsc::computeHistogram(phantomImage(6, 0.002, 0.5), 64);
  const auto ours = dsc::otsuThresholds(h, 6);
  const auto theirs = itkThresholds(h, 6);
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t k = 0; k < ours.size(); ++k) EXPECT_NEAR(ours[k], theirs[k], 1e-12);
}

TEST(Otsu, InvalidRequestsAreRefused) {
  const auto h = dsc::computeHistogram(phantomImage(3, 0.0), 16);
  EXPECT_THROW(dsc::otsuThresholds(h, 1), dsc::ParameterError);
  EXPECT_THROW(dsc::otsuThresholds(h, 17), dsc::ParameterError);
  dsc::IntensityHistogram empty;
  empty.counts.assign(16, 0);
  EXPECT_THROW(dsc::otsuThresholds(empty, 3), dsc::InputError);
  EXPECT_THROW(dsc::computeHistogram(phantomImage(2, 0.0), 1), dsc::ParameterError);
}

TEST(IntensityHistogram, CountsEveryVoxelInItsBinOnAnyThreadCount) {
  // Several chunks of voxels, values below, inside and above the range.
  dsc::FloatVolume v;
  v.geometry.size = {160, 160, 130};
  v.voxels.resize(v.geometry.voxelCount());
  for (std::size_t i = 0; i < v.voxels.size(); ++i) v.voxels[i] = static_cast<float>((i * 7919) % 1201) / 1000.0f - 0.1f;
  std::vector<std::uint64_t> expected(50, 0);
  for (const float x : v.voxels) {
    const double b = (static_cast<double>(x) - 0.0) * 50.0;
    ++expected[b <= 0.0 ? 0 : (b >= 50.0 ? 49 : static_cast<std::size_t>(b))];
  }
  for (const int threads : {1, 2, 4}) {
    dsc::IntensityHistogram h;
    dsc::withThreads(threads, [&] { h = dsc::computeHistogram(v, 50); });
    EXPECT_EQ(h.counts, expected) << threads << " threads";
  }
}
