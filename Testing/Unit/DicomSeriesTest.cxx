// DICOM directories: series selection, localizers, slope/intercept, refused stacks.
#include <gtest/gtest.h>

#include "SyntheticDicom.h"
#include "TestSupport.h"
#include "dsc/Error.h"
#include "dsc/image/PaddingMask.h"
#include "dsc/io/ImageReader.h"

namespace {

const std::string kUidA = "1.2.826.0.1.3680043.2.1125.7.1";
const std::string kUidB = "1.2.826.0.1.3680043.2.1125.7.2";

dsc::test::SyntheticSeries series(const std::string& uid, int slices, double dz) {
  dsc::test::SyntheticSeries s;
  s.seriesUid = uid;
  s.positions = dsc::test::stackPositions(slices, dz, -20.0);
  return s;
}

std::string errorOf(const std::string& path, const dsc::ReadOptions& options = {}) {
  try {
    dsc::readImage(path, options);
  } catch (const dsc::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(DicomSeries, TakesTheLargestSeriesOrTheOneAskedFor) {
  dsc::test::TempDir dir;
  dsc::test::writeSyntheticSeries(dir.path().string(), "a", series(kUidA, 6, 2.0));
  dsc::test::writeSyntheticSeries(dir.path().string(), "b", series(kUidB, 4, 3.0));

  const auto a = dsc::readImage(dir.path().string());
  EXPECT_EQ(a.info.series.uid, kUidA);
  EXPECT_EQ(a.info.allSeries.size(), 2u);
  EXPECT_EQ(a.volume.geometry.size, (std::array<int, 3>{8, 6, 6}));
  EXPECT_NEAR(a.volume.geometry.spacing[0], 0.5, 1e-9);
  EXPECT_NEAR(a.volume.geometry.spacing[2], 2.0, 1e-6);
  EXPECT_NEAR(a.volume.geometry.origin[2], -20.0, 1e-6);
  // Slope/intercept applied exactly once: the Hounsfield values come back as written.
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 8; ++i) ASSERT_EQ(a.volume.at(i, 3, k), dsc::test::syntheticValue(i, 3, k));
  bool interceptNoted = false;
  for (const auto& note : a.info.notes) interceptNoted = interceptNoted || note.find("intercept -1024") != std::string::npos;
  EXPECT_TRUE(interceptNoted) << "the files should store HU + 1024 with intercept -1024";

  dsc::ReadOptions o;
  o.seriesUid = kUidB;
  const auto b = dsc::readImage(dir.path().string(), o);
  EXPECT_EQ(b.info.series.uid, kUidB);
  EXPECT_EQ(b.volume.geometry.size[2], 4);
  EXPECT_NEAR(b.volume.geometry.spacing[2], 3.0, 1e-6);

  o.seriesUid = "1.2.3.4.5";
  const std::string message = errorOf(dir.path().string(), o);
  EXPECT_NE(message.find("no series with UID '1.2.3.4.5'"), std::string::npos) << message;
  EXPECT_NE(message.find(kUidA), std::string::npos) << message;
}

TEST(DicomSeries, SkipsLocalizers) {
  dsc::test::TempDir dir;
  auto scout = series(kUidA, 8, 1.0);
  scout.imageType = "ORIGINAL\\PRIMARY\\LOCALIZER";
  dsc::test::writeSyntheticSeries(dir.path().string(), "scout", scout);
  dsc::test::writeSyntheticSeries(dir.path().string(), "ct", series(kUidB, 5, 2.0));
  const auto in = dsc::readImage(dir.path().string());
  EXPECT_EQ(in.info.series.uid, kUidB);
}

TEST(DicomSeries, RefusesUnevenGaps) {
  dsc::test::TempDir dir;
  auto s = series(kUidA, 5, 2.0);
  s.positions[3][2] += 2.0;  // a missing slice
  s.positions[4][2] += 2.0;
  dsc::test::writeSyntheticSeries(dir.path().string(), "s", s);
  const std::string message = errorOf(dir.path().string());
  EXPECT_NE(message.find("uneven slice gaps"), std::string::npos) << message;
}

TEST(DicomSeries, RefusesGantryTilt) {
  dsc::test::TempDir dir;
  auto s = series(kUidA, 5, 2.0);
  for (std::size_t k = 0; k < s.positions.size(); ++k) s.positions[k][1] = 0.35 * static_cast<double>(k);
  dsc::test::writeSyntheticSeries(dir.path().string(), "s", s);
  const std::string message = errorOf(dir.path().string());
  EXPECT_NE(message.find("gantry tilt"), std::string::npos) << message;
}

TEST(DicomSeries, RefusesASingleSlice) {
  dsc::test::TempDir dir;
  dsc::test::writeSyntheticSeries(dir.path().string(), "s", series(kUidA, 1, 2.0));
  const std::string message = errorOf(dir.path().string());
  EXPECT_NE(message.find("single slice"), std::string::npos) << message;
}

namespace {

// A CT series that declares its padding (PixelPaddingValue): the reader passes it on in
// HU, and the padding mask takes exactly the voxels that hold it, even where a value so
// close to air that no heuristic would call it padding.
TEST(DicomSeries, PassesOnThePixelPaddingValueInTheVolumesUnits) {
  dsc::test::TempDir dir;
  dsc::test::SyntheticSeries s = series(kUidA, 5, 2.0);
  s.paddingValue = -1001;  // just below air: the heuristic needs -1024
  s.paddedColumns = 2;
  dsc::test::writeSyntheticSeries(dir.path().string(), "p", s);
  const dsc::LoadedImage image = dsc::readImage(dir.path().string());
  ASSERT_TRUE(image.info.declaredPadding.has_value());
  EXPECT_NEAR((*image.info.declaredPadding)[0], -1001.5, 1e-9);
  EXPECT_NEAR((*image.info.declaredPadding)[1], -1000.5, 1e-9);

  dsc::PaddingParameters p;
  EXPECT_FALSE(dsc::detectPadding(image.volume, p).found);
  p.declared = image.info.declaredPadding;
  const dsc::PaddingMask mask = dsc::detectPadding(image.volume, p);
  ASSERT_TRUE(mask.found);
  EXPECT_TRUE(mask.declared);
  EXPECT_EQ(mask.voxels, 2L * s.rows * 5);
  EXPECT_FLOAT_EQ(static_cast<float>(mask.value), -1001.0f);
  const dsc::ImageGeometry& g = image.volume.geometry;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i)
        EXPECT_EQ(mask.padded[image.volume.linearIndex(i, j, k)], i < 2 ? 1 : 0) << i << " " << j << " " << k;
}

TEST(DicomSeries, ANegativeStoredPaddingValueStaysNegative) {
  dsc::test::TempDir dir;
  dsc::test::SyntheticSeries s = series(kUidA, 3, 2.0);
  s.paddingValue = -3024;  // stored as -2000 (signed pixels)
  s.paddedColumns = 3;
  dsc::test::writeSyntheticSeries(dir.path().string(), "q", s);
  const dsc::LoadedImage image = dsc::readImage(dir.path().string());
  ASSERT_TRUE(image.info.declaredPadding.has_value());
  EXPECT_NEAR((*image.info.declaredPadding)[0], -3024.5, 1e-9);
  dsc::PaddingParameters p;
  p.declared = image.info.declaredPadding;
  EXPECT_EQ(dsc::detectPadding(image.volume, p).voxels, 3L * s.rows * 3);
}

TEST(DicomSeries, DeclaresNoPaddingWhereTheSeriesHasNone) {
  dsc::test::TempDir dir;
  dsc::test::writeSyntheticSeries(dir.path().string(), "n", series(kUidA, 4, 2.0));
  EXPECT_FALSE(dsc::readImage(dir.path().string()).info.declaredPadding.has_value());
}

}  // namespace
