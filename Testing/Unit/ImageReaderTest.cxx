// Reading volumes: geometry round trips, real scans, and every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkTIFFImageIOFactory.h>

#include "BadInputFiles.h"
#include "TestSupport.h"
#include "dsc/Error.h"
#include "dsc/image/VolumeStatistics.h"
#include "dsc/io/ImageReader.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

dsc::PhantomParameters rotatedAnisotropic() {
  dsc::PhantomParameters p;
  p.size = {24, 20, 16};
  p.spacing = {0.7, 1.1, 2.5};
  p.origin = {-31.25, 12.5, 100.75};
  const double a = kPi / 7;  // rotation about the axis (1,1,1)/sqrt(3)
  const double c = std::cos(a), s = std::sin(a), t = 1 - c, u = 1 / std::sqrt(3.0);
  p.direction = {t * u * u + c,     t * u * u - s * u, t * u * u + s * u,
                 t * u * u + s * u, t * u * u + c,     t * u * u - s * u,
                 t * u * u - s * u, t * u * u + s * u, t * u * u + c};
  p.phases = 4;
  p.noiseVariance = 0.001;
  return p;
}

void expectGeometryNear(const dsc::ImageGeometry& a, const dsc::ImageGeometry& b, double tolerance,
                        const std::string& what) {
  EXPECT_EQ(a.size, b.size) << what;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.spacing[i], b.spacing[i], tolerance * std::abs(b.spacing[i])) << what << " spacing " << i;
    EXPECT_NEAR(a.origin[i], b.origin[i], tolerance * 100.0) << what << " origin " << i;
  }
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a.direction[i], b.direction[i], tolerance) << what << " direction " << i;
}

bool haveData(const std::string& relative) {
  return std::filesystem::exists(dsc::test::dataDir() + "/" + relative);
}

#define REQUIRE_DATA(relative)                                                                        \
  if (!haveData(relative)) GTEST_SKIP() << dsc::test::dataDir() << "/" << relative                   \
                                        << " is absent (the real scans live in ../shared/data)"

}  // namespace

TEST(ImageReader, RotatedAnisotropicGeometryRoundTripsInEveryFormat) {
  const auto p = rotatedAnisotropic();
  const auto v = dsc::generatePhantom(p);
  dsc::test::TempDir dir;
  // NRRD and MetaImage store doubles as text; NIfTI stores float32 (qform/sform).
  const std::pair<const char*, double> formats[] = {{"rt.nrrd", 1e-12}, {"rt.mha", 1e-12}, {"rt.nii.gz", 1e-6}};
  for (const auto& [name, tolerance] : formats) {
    dsc::writeVolume(v.image, dir.file(name));
    const auto back = dsc::readImage(dir.file(name));
    expectGeometryNear(back.volume.geometry, v.image.geometry, tolerance, name);
    EXPECT_EQ(back.volume.voxels, v.image.voxels) << name;
    EXPECT_EQ(back.info.pixelType, "float") << name;
  }
  EXPECT_EQ(dsc::readImage(dir.file("rt.nrrd")).info.format, "NRRD");
  EXPECT_EQ(dsc::readImage(dir.file("rt.mha")).info.format, "MetaImage");
  EXPECT_EQ(dsc::readImage(dir.file("rt.nii.gz")).info.format, "NIfTI");
}

TEST(ImageReader, TiffKeepsSizeAndValuesAndTakesASpacingOverride) {
  itk::TIFFImageIOFactory::RegisterOneFactory();
  using ImageType = itk::Image<unsigned char, 3>;
  auto image = ImageType::New();
  ImageType::SizeType size;
  size[0] = 9;
  size[1] = 7;
  size[2] = 5;
  image->SetRegions(size);
  image->Allocate();
  unsigned char* buffer = image->GetBufferPointer();
  for (std::size_t i = 0; i < 9 * 7 * 5; ++i) buffer[i] = static_cast<unsigned char>((i * 37) % 251);
  dsc::test::TempDir dir;
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetFileName(dir.file("stack.tif"));
  writer->Update();

  const auto back = dsc::readImage(dir.file("stack.tif"));
  EXPECT_EQ(back.info.format, "TIFF");
  EXPECT_EQ(back.volume.geometry.size, (std::array<int, 3>{9, 7, 5}));
  for (std::size_t i = 0; i < back.volume.voxels.size(); ++i) ASSERT_EQ(back.volume.voxels[i], buffer[i]);
  dsc::ReadOptions o;
  o.spacing = std::array<double, 3>{0.254, 0.254, 0.3};
  const auto spaced = dsc::readImage(dir.file("stack.tif"), o);
  EXPECT_EQ(spaced.volume.geometry.spacing, (std::array<double, 3>{0.254, 0.254, 0.3}));
}

TEST(ImageReader, RealDicomMrSeries) {
  REQUIRE_DATA("dicom_mr_t1_sag");
  const auto in = dsc::readImage(dsc::test::dataDir() + "/dicom_mr_t1_sag");
  const auto& g = in.volume.geometry;
  EXPECT_EQ(in.info.format, "DICOM");
  EXPECT_EQ(g.size, (std::array<int, 3>{256, 256, 35}));
  EXPECT_NEAR(g.spacing[0], 1.016, 1e-3);
  EXPECT_NEAR(g.spacing[1], 1.016, 1e-3);
  EXPECT_NEAR(g.spacing[2], 4.8, 1e-3);
  EXPECT_EQ(in.info.series.sliceCount, 35u);
  EXPECT_EQ(in.info.series.modality, "MR");
  EXPECT_FALSE(in.info.series.uid.empty());
  // Sagittal: the slice normal is (anti)parallel to the patient's x (L) axis.
  EXPECT_NEAR(std::abs(g.direction[0 * 3 + 2]), 1.0, 0.05);
}

TEST(ImageReader, RealNrrdVolumes) {
  REQUIRE_DATA("pyradiomics/brain1_image.nrrd");
  const auto brain = dsc::readImage(dsc::test::dataDir() + "/pyradiomics/brain1_image.nrrd");
  EXPECT_EQ(brain.volume.geometry.size, (std::array<int, 3>{256, 256, 25}));
  EXPECT_NEAR(brain.volume.geometry.spacing[2], 6.5, 0.01);
  EXPECT_LT(brain.volume.geometry.direction[4], 0.0);  // a negative y axis, kept
  EXPECT_EQ(brain.info.pixelType, "short");
  REQUIRE_DATA("cranium_ct/cranium_ct.nrrd");
  const auto ct = dsc::readImage(dsc::test::dataDir() + "/cranium_ct/cranium_ct.nrrd");
  EXPECT_EQ(ct.volume.geometry.size, (std::array<int, 3>{256, 256, 108}));
  EXPECT_NEAR(ct.volume.geometry.spacing[2], 1.5, 1e-6);
  const auto stats = dsc::computeStatistics(ct.volume);
  EXPECT_LT(stats.minimum, -500.0);  // air in Hounsfield units
  EXPECT_GT(stats.maximum, 500.0);   // bone
}

TEST(ImageReader, RealTiffVolumes) {
  for (const char* name : {"qim3d/cement_128x128x128.tif", "qim3d/bone_128x128x128.tif"}) {
    REQUIRE_DATA(name);
    const auto in = dsc::readImage(dsc::test::dataDir() + "/" + name);
    EXPECT_EQ(in.volume.geometry.size, (std::array<int, 3>{128, 128, 128})) << name;
    EXPECT_EQ(in.info.format, "TIFF");
  }
  REQUIRE_DATA("puma/small_weave.tif");
  dsc::ReadOptions o;
  o.spacing = std::array<double, 3>{0.254, 0.254, 0.254};
  const auto weave = dsc::readImage(dsc::test::dataDir() + "/puma/small_weave.tif", o);
  EXPECT_EQ(weave.volume.geometry.size, (std::array<int, 3>{150, 150, 150}));
  EXPECT_EQ(weave.volume.geometry.spacing[2], 0.254);
  const auto stats = dsc::computeStatistics(weave.volume);
  EXPECT_GE(stats.minimum, 0.0);
  EXPECT_LE(stats.maximum, 255.0);
}

namespace {

void expectInputError(const std::string& path, const std::string& fragment) {
  try {
    dsc::readImage(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const dsc::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace

TEST(ImageReader, BadInputsGiveOneLineErrorsNamingTheFile) {
  dsc::test::TempDir dir;
  const dsc::test::BadInputFiles bad(dir);
  expectInputError(dir.file("does-not-exist.nrrd"), "no such file");
  expectInputError(bad.textFile, "not an image");
  expectInputError(bad.truncatedNrrd, "");
  expectInputError(bad.image2d, "2-D");
  expectInputError(bad.singleSlice, "2-D");
  expectInputError(bad.emptyImage, "");
  expectInputError(bad.nanImage, "NaN or infinite");
  expectInputError(bad.infImage, "NaN or infinite");
  expectInputError(bad.noDicomDir, "no DICOM");
}
