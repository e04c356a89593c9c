// The segmentation on real scans (../shared/data): cement and bone micro-CT and a head
// CT in Hounsfield units give valid meshes whose phases are ordered and plausible.
// Skips where the data folder is absent (a user's fresh clone).
#include <gtest/gtest.h>

#include <filesystem>

#include "TestSupport.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/io/ImageReader.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Validator.h"
#include "dsc/segmentation/Segmentation.h"

namespace {

struct Scan {
  const char* path;
  int phases;
  double edgeVoxels;
  bool tiff;
};

void segmentScan(const Scan& s) {
  const std::string file = dsc::test::dataDir() + "/" + s.path;
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " absent: real-data test skipped";
  dsc::ReadOptions ro;
  if (s.tiff) ro.spacing = std::array<double, 3>{1.0, 1.0, 1.0};  // TIFF: no z spacing
  const dsc::LoadedImage in = dsc::readImage(file, ro);
  dsc::RescaleSettings rs;
  rs.method = dsc::RescaleMethod::Percentile;  // robust to a few outlier voxels
  const dsc::FloatVolume img = dsc::rescaleIntensity(in.volume, rs);
  dsc::SegmentationParameters p;
  p.phases = s.phases;
  const auto& sp = img.geometry.spacing;
  p.edgeLength = s.edgeVoxels * std::cbrt(sp[0] * sp[1] * sp[2]);
  p.maxIterations = 40;  // the suite stays fast; validity is what is tested here
  const dsc::SegmentationResult r = dsc::segmentIntensity(img, p);
  const dsc::ValidationReport v = dsc::validateComplex(r.complex);
  EXPECT_TRUE(v.ok()) << v.summary();
  ASSERT_EQ(r.means.size(), static_cast<std::size_t>(s.phases));
  for (int k = 1; k < s.phases; ++k) EXPECT_LT(r.means[k - 1], r.means[k]) << "labels ordered by mean";
  const auto vol = dsc::labelVolumes(r.complex);
  double total = 0.0;
  for (double x : vol) total += x;
  const auto box = r.complex.box();
  EXPECT_NEAR(total, box.volume(), 1e-9 * box.volume());
  for (int k = 0; k < s.phases && k < static_cast<int>(vol.size()); ++k)
    EXPECT_GT(vol[k], 0.001 * total) << "phase " << k << " survived";
  EXPECT_LT(r.complex.tetCount(), r.stats.initialTetrahedra) << "the mesh adapted";
}

TEST(RealDataSegmentation, CementMicroCT) { segmentScan({"qim3d/cement_128x128x128.tif", 3, 3.0, true}); }
TEST(RealDataSegmentation, BoneMicroCT) { segmentScan({"qim3d/bone_128x128x128.tif", 2, 3.0, true}); }
TEST(RealDataSegmentation, CraniumCTInHounsfieldUnits) {
  segmentScan({"cranium_ct/cranium_ct.nrrd", 3, 4.0, false});
}

}  // namespace
