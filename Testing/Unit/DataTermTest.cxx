// The intensity data term's phase means and energy from voxel runs: the same as from the
// labels voxel by voxel, with and without excluded voxels, for any thread count; and the
// blur model's energy and compensated image against a direct computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/segmentation/DataTerm.h"

namespace dsc {
namespace {

struct Case {
  FloatVolume image;
  VoxelLabelling labels;  // labels only
  VoxelLabelling runs;    // runs only
  std::vector<std::uint8_t> excluded;
};

// A random image and labelling of n voxels, the labels in blocks along z so that
// columns hold several runs; every seventh voxel excluded when `masked`.
Case randomCase(std::array<int, 3> n, int phases, bool masked) {
  Case c;
  c.image.geometry.size = n;
  const std::size_t nx = n[0], ny = n[1], nz = n[2], columns = nx * ny;
  c.image.voxels.resize(columns * nz);
  c.labels.labels.resize(c.image.voxels.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::uniform_int_distribution<int> label(0, phases - 1), length(1, 4);
  for (float& v : c.image.voxels) v = value(rng);
  for (std::size_t col = 0; col < columns; ++col) {
    std::int32_t k = 0;
    while (k < static_cast<std::int32_t>(nz)) {
      const std::int32_t k1 = std::min<std::int32_t>(k + length(rng), static_cast<std::int32_t>(nz));
      const auto l = static_cast<std::uint8_t>(label(rng));
      c.runs.runs.push_back({static_cast<std::int32_t>(col), k, k1, l});
      for (std::int32_t z = k; z < k1; ++z) c.labels.labels[col + columns * static_cast<std::size_t>(z)] = l;
      k = k1;
    }
  }
  if (masked) {
    c.excluded.resize(c.image.voxels.size());
    for (std::size_t v = 0; v < c.excluded.size(); ++v) c.excluded[v] = v % 7 == 3 ? 1 : 0;
  }
  return c;
}

TEST(DataTerm, MeansAndEnergyFromRunsEqualThoseFromTheLabels) {
  for (const bool masked : {false, true}) {
    const Case c = randomCase({13, 6, 21}, 3, masked);
    DataTerm fromRuns = DataTerm::intensity(ImageField(c.image), 3, c.excluded);
    DataTerm fromLabels = DataTerm::intensity(ImageField(c.image), 3, c.excluded);
    const double eRuns = fromRuns.updateMeansAndEnergy(c.runs);
    const double eLabels = fromLabels.updateMeansAndEnergy(c.labels);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fromRuns.means()[k], fromLabels.means()[k], 1e-12) << "masked " << masked;
    EXPECT_NEAR(eRuns, eLabels, 1e-9 * eLabels) << "masked " << masked;
    // The means moved: the energy of the second update is that of the new means.
    EXPECT_NEAR(fromRuns.updateMeansAndEnergy(c.runs), eRuns, 1e-9 * eRuns);
  }
}

TEST(DataTerm, EmptyRunsCountForNothing) {
  const Case c = randomCase({6, 5, 9}, 3, true);
  VoxelLabelling withEmpty;
  for (const VoxelRun& r : c.runs.runs) {
    withEmpty.runs.push_back(r);
    if (r.column % 3 == 0) withEmpty.runs.push_back({r.column, r.k1, r.k1, 2});  // in the middle and at the end
  }
  withEmpty.runs.insert(withEmpty.runs.begin(), {0, 0, 0, 1});  // at the start
  DataTerm a = DataTerm::intensity(ImageField(c.image), 3, c.excluded);
  DataTerm b = DataTerm::intensity(ImageField(c.image), 3, c.excluded);
  EXPECT_EQ(a.updateMeansAndEnergy(withEmpty), b.updateMeansAndEnergy(c.runs));
  EXPECT_EQ(a.means(), b.means());
}

// The run sums, and the blur model's energy and rewritten image, are the same for any
// thread count.
TEST(DataTerm, MeansAndEnergyAreTheSameForAnyThreadCount) {
  const Case c = randomCase({40, 33, 50}, 4, true);
  VoxelLabelling both = c.labels;
  both.runs = c.runs.runs;
  for (const double blur : {0.0, 1.2}) {
    std::vector<double> means[2];
    double energy[2] = {0, 0};
    int i = 0;
    for (const int threads : {1, 3}) {
      withThreads(threads, [&] {
        DataTerm d = DataTerm::intensity(ImageField(c.image), 4, c.excluded, blur);
        d.updateMeansAndEnergy(both);
        energy[i] = d.updateMeansAndEnergy(both);  // with a blur, the second works on I'
        means[i] = d.means();
      });
      ++i;
    }
    EXPECT_EQ(energy[0], energy[1]) << "blur " << blur;
    EXPECT_EQ(means[0], means[1]) << "blur " << blur;
  }
}

TEST(DataTerm, RunsThatDoNotTileTheImageAreRefused) {
  const Case c = randomCase({5, 4, 6}, 2, false);
  DataTerm d = DataTerm::intensity(ImageField(c.image), 2);
  VoxelLabelling gap = c.runs;
  gap.runs[3].k1 -= 1;  // a voxel of no run
  EXPECT_THROW(d.updateMeansAndEnergy(gap), InternalError);
  VoxelLabelling missing = c.runs;
  missing.runs.pop_back();  // the last column ends early
  EXPECT_THROW(d.updateMeansAndEnergy(missing), InternalError);
  VoxelLabelling skipped = c.runs;
  for (VoxelRun& r : skipped.runs) r.column += r.column >= 7 ? 1 : 0;  // no column 7
  EXPECT_THROW(d.updateMeansAndEnergy(skipped), InternalError);
  EXPECT_THROW(d.updateMeansAndEnergy(VoxelLabelling{}), InternalError);
}

// The blur model: after a mean update the energy is sum (I - G*u)^2 over the model's
// voxels under the new means, and the field holds I' = I + u - G*u, so that each voxel's
// cost under its own label is its residual squared.
TEST(DataTerm, BlurModelEnergyIsTheResidualOfTheBlurredSegmentation) {
  for (const bool masked : {false, true}) {
    const Case c = randomCase({12, 9, 14}, 3, masked);
    const double sigma = 0.8;
    DataTerm d = DataTerm::intensity(ImageField(c.image), 3, c.excluded, sigma);
    ASSERT_TRUE(d.needsVoxelLabels());
    const double energy = d.updateMeansAndEnergy(c.labels);
    // The means are those of the image as read (I' = I before the first update).
    DataTerm plain = DataTerm::intensity(ImageField(c.image), 3, c.excluded);
    plain.updateMeansAndEnergy(c.labels);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d.means()[k], plain.means()[k], 1e-12);
    FloatVolume u = c.image;
    for (std::size_t v = 0; v < u.voxels.size(); ++v)
      u.voxels[v] = masked && c.excluded[v] ? c.image.voxels[v] : static_cast<float>(d.means()[c.labels.labels[v]]);
    const FloatVolume blurred = gaussianBlur(u, sigma);
    double expected = 0.0;
    for (std::size_t v = 0; v < u.voxels.size(); ++v) {
      if (masked && c.excluded[v]) continue;
      const double r = static_cast<double>(c.image.voxels[v]) - blurred.voxels[v];
      expected += r * r;
      EXPECT_NEAR(d.voxelCost(c.labels.labels[v], v), r * r, 1e-5) << v;
    }
    EXPECT_NEAR(energy, expected, 1e-9 * expected) << "masked " << masked;
    // The iterations pass the runs beside the labels: the means from the runs, the same.
    VoxelLabelling both = c.labels;
    both.runs = c.runs.runs;
    DataTerm withRuns = DataTerm::intensity(ImageField(c.image), 3, c.excluded, sigma);
    EXPECT_NEAR(withRuns.updateMeansAndEnergy(both), energy, 1e-9 * energy);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(withRuns.means()[k], d.means()[k], 1e-12);
  }
}

// Zero blur is the paper's model: the same means and energy, no voxel labels needed.
TEST(DataTerm, ZeroBlurIsThePlainModel) {
  const Case c = randomCase({10, 7, 9}, 2, false);
  DataTerm zero = DataTerm::intensity(ImageField(c.image), 2, {}, 0.0);
  DataTerm plain = DataTerm::intensity(ImageField(c.image), 2);
  EXPECT_FALSE(zero.needsVoxelLabels());
  EXPECT_EQ(zero.updateMeansAndEnergy(c.runs), plain.updateMeansAndEnergy(c.runs));
  EXPECT_EQ(zero.means(), plain.means());
  EXPECT_THROW(DataTerm::intensity(ImageField(c.image), 2, {}, -1.0), ParameterError);
}

}  // namespace
}  // namespace dsc
