// The automatic phase count: the count of lowest segmentation energy, on phantoms whose
// phase count is known, the same for any thread count, and with its preconditions.
#include <limits>

#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/EdgePreservingDiffusion.h"
#include "dsc/image/PhaseCount.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

struct Start {
  dsc::FloatVolume image, smoothed;
  dsc::IntensityHistogram histogram;
};

Start phantomStart(int phases, double noiseVariance, int size = 48, std::vector<double> intensities = {}) {
  dsc::PhantomParameters p;
  p.intensities = std::move(intensities);
  p.size = {size, size, size};
  p.phases = phases;
  p.noiseVariance = noiseVariance;
  Start s;
  s.image = dsc::generatePhantom(p).image;
  s.smoothed = dsc::edgePreservingDiffusion(s.image);
  s.histogram = dsc::computeHistogram(s.smoothed, 256);
  return s;
}

int countOf(const Start& s, const dsc::PhaseCountParameters& p = {}, const std::vector<std::uint8_t>& excluded = {}) {
  return dsc::choosePhaseCount(s.image, s.smoothed, s.histogram, excluded, p).phases;
}

}  // namespace

TEST(PhaseCount, FindsThePhantomsPhaseCount) {
  EXPECT_EQ(countOf(phantomStart(2, 0.01)), 2);
  EXPECT_EQ(countOf(phantomStart(3, 0.01)), 3);
  EXPECT_EQ(countOf(phantomStart(3, 0.05)), 3);
  EXPECT_EQ(countOf(phantomStart(4, 0.01)), 4);
}

// In heavy noise the thresholds leave speckle whose faces would make every extra phase
// look expensive; the sweeps clear it, and the five phases are found.
TEST(PhaseCount, FindsFivePhasesInHeavyNoise) { EXPECT_EQ(countOf(phantomStart(5, 0.1, 80)), 5); }

// The candidates report what was compared: one per count, the winner of lowest energy,
// each energy its data term plus alpha times its area, and the data term falling as
// classes are added.
TEST(PhaseCount, ReportsEveryCandidatesEnergy) {
  const Start s = phantomStart(3, 0.01);
  dsc::PhaseCountParameters p;
  p.maxPhases = 5;
  int passes = 0;
  const dsc::PhaseCountChoice c = dsc::choosePhaseCount(s.image, s.smoothed, s.histogram, {}, p, [&] { ++passes; });
  ASSERT_EQ(c.candidates.size(), 4u);
  EXPECT_EQ(passes, 4 * (p.sweeps + 1));  // signs of life after every pass
  EXPECT_EQ(c.phases, 3);
  const double winner = c.candidates[1].energy;
  for (std::size_t i = 0; i < c.candidates.size(); ++i) {
    const auto& k = c.candidates[i];
    EXPECT_EQ(k.phases, static_cast<int>(i) + 2);
    EXPECT_NEAR(k.energy, k.dataTerm + p.alpha * k.interfaceArea, 1e-9 * k.energy);
    EXPECT_EQ(k.means.size(), static_cast<std::size_t>(k.phases));
    if (k.counted && k.phases != c.phases) {
      EXPECT_GT(k.energy, winner);
    }
  }
  EXPECT_LT(c.candidates[1].dataTerm, c.candidates[0].dataTerm);
  // The phantom's means 0, 0.5 and 1, as the 3-class labelling measures them.
  EXPECT_NEAR(c.candidates[1].means[0], 0.0, 0.05);
  EXPECT_NEAR(c.candidates[1].means[1], 0.5, 0.05);
  EXPECT_NEAR(c.candidates[1].means[2], 1.0, 0.05);
}

// The interface weight decides as in the segmentation: a weight large enough to make
// every interface cost more than the contrast pays leaves the fewest phases.
TEST(PhaseCount, ALargeAreaWeightMergesPhases) {
  const Start s = phantomStart(3, 0.01);
  dsc::PhaseCountParameters p;
  p.alpha = 100.0;
  EXPECT_EQ(countOf(s, p), 2);
}

TEST(PhaseCount, ExcludedVoxelsAreNotAPhase) {
  Start s = phantomStart(2, 0.01, 48, {0.5, 1.0});
  // A slab of padding far below both phases: a phase of its own unless flagged as outside
  // the model.
  std::vector<std::uint8_t> excluded(s.image.voxels.size(), 0);
  const int n = s.image.geometry.size[0];
  for (std::size_t i = 0; i < excluded.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(n)) < n / 3) excluded[i] = 1;
  for (std::size_t i = 0; i < excluded.size(); ++i)
    if (excluded[i]) s.image.voxels[i] = s.smoothed.voxels[i] = 0.0f;
  dsc::FloatVolume inside;
  inside.geometry = s.image.geometry;
  for (std::size_t i = 0; i < excluded.size(); ++i)
    if (!excluded[i]) inside.voxels.push_back(s.smoothed.voxels[i]);
  inside.geometry.size = {static_cast<int>(inside.voxels.size()), 1, 1};
  s.histogram = dsc::computeHistogram(inside, 256);
  EXPECT_EQ(countOf(s, {}, excluded), 2);
  s.histogram = dsc::computeHistogram(s.smoothed, 256);
  EXPECT_EQ(countOf(s), 3);
}

TEST(PhaseCount, SameCandidatesOnAnyThreadCount) {
  const Start s = phantomStart(4, 0.05);
  std::vector<dsc::PhaseCountChoice> runs;
  for (int threads : {1, 2, 4})
    dsc::withThreads(threads, [&] { runs.push_back(dsc::choosePhaseCount(s.image, s.smoothed, s.histogram, {})); });
  for (const auto& r : runs) {
    EXPECT_EQ(r.phases, runs[0].phases);
    ASSERT_EQ(r.candidates.size(), runs[0].candidates.size());
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      EXPECT_EQ(r.candidates[i].energy, runs[0].candidates[i].energy);  // bit for bit
      EXPECT_EQ(r.candidates[i].means, runs[0].candidates[i].means);
    }
  }
}

TEST(PhaseCount, RefusesBadParametersAndInputs) {
  const Start s = phantomStart(2, 0.01, 16);
  auto call = [&](const dsc::PhaseCountParameters& p, const std::vector<std::uint8_t>& excluded = {}) {
    dsc::choosePhaseCount(s.image, s.smoothed, s.histogram, excluded, p);
  };
  dsc::PhaseCountParameters p;
  p.minPhases = 1;
  EXPECT_THROW(call(p), dsc::ParameterError);
  p = {};
  p.maxPhases = 1;
  EXPECT_THROW(call(p), dsc::ParameterError);
  p = {};
  p.alpha = -1.0;
  EXPECT_THROW(call(p), dsc::ParameterError);
  p = {};
  p.alpha = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(call(p), dsc::ParameterError);
  p = {};
  p.sweeps = -1;
  EXPECT_THROW(call(p), dsc::ParameterError);
  p = {};
  p.minClassFraction = 1.0;
  EXPECT_THROW(call(p), dsc::ParameterError);
  EXPECT_THROW(call({}, std::vector<std::uint8_t>(3, 0)), dsc::ParameterError);
  EXPECT_THROW(call({}, std::vector<std::uint8_t>(s.image.voxels.size(), 1)), dsc::InputError);
  dsc::FloatVolume other = s.smoothed;
  other.voxels.pop_back();
  other.geometry.size[0] -= 1;
  EXPECT_THROW(dsc::choosePhaseCount(s.image, other, s.histogram, {}), dsc::ParameterError);
  dsc::IntensityHistogram empty;
  empty.counts.assign(256, 0);
  EXPECT_THROW(dsc::choosePhaseCount(s.image, s.smoothed, empty, {}), dsc::InputError);
}
