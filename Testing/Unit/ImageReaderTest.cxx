// Reading volumes: geometry round trips, real scans, and every kind of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <vector>

#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkTIFFImageIOFactory.h>

#include "BadInputFiles.h"
#include "SyntheticDicom.h"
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

// The header alone, what a scheduler's estimate needs: the geometry a full read gives,
// no voxels, the same checks of the header; the data is not looked at.
TEST(ImageReader, HeaderOnlyGivesTheGeometryWithoutTheVoxels) {
  const auto p = rotatedAnisotropic();
  const auto v = dsc::generatePhantom(p);
  dsc::test::TempDir dir;
  dsc::ReadOptions header;
  header.headerOnly = true;
  const std::pair<const char*, double> formats[] = {{"h.nrrd", 1e-12}, {"h.mha", 1e-12}, {"h.nii.gz", 1e-6}};
  for (const auto& [name, tolerance] : formats) {
    dsc::writeVolume(v.image, dir.file(name));
    const auto h = dsc::readImage(dir.file(name), header);
    expectGeometryNear(h.volume.geometry, v.image.geometry, tolerance, name);
    EXPECT_TRUE(h.volume.voxels.empty()) << name;
    EXPECT_EQ(h.info.pixelType, "float") << name;
  }
  // Data shorter than the header announces: the header is read, the full read refuses.
  std::ofstream(dir.file("short.nrrd"), std::ios::binary)
      << dsc::test::nrrd("dimension: 3\nsizes: 4 4 4", dsc::test::rawFloats(std::vector<float>(40, 0.5f)));
  EXPECT_EQ(dsc::readImage(dir.file("short.nrrd"), header).volume.geometry.voxelCount(), 64u);
  EXPECT_THROW(dsc::readImage(dir.file("short.nrrd")), dsc::InputError);
  // A 2-D image, an axis beyond 2^31 - 1 voxels: refused by both.
  std::ofstream(dir.file("flat.nrrd"), std::ios::binary)
      << dsc::test::nrrd("dimension: 2\nsizes: 4 4", dsc::test::rawFloats(std::vector<float>(16, 0.5f)));
  EXPECT_THROW(dsc::readImage(dir.file("flat.nrrd"), header), dsc::InputError);
  std::ofstream(dir.file("long.mha"), std::ios::binary)
      << "ObjectType = Image\nNDims = 3\nDimSize = 4294967297 2 2\nElementType = MET_FLOAT\n"
         "CompressedData = True\nCompressedDataSize = 8\nElementDataFile = LOCAL\n"
      << std::string(8, '\0');
  for (const bool only : {true, false}) {
    dsc::ReadOptions o;
    o.headerOnly = only;
    EXPECT_THROW(dsc::readImage(dir.file("long.mha"), o), dsc::InputError) << only;
  }
  // A DICOM directory's series are read whole.
  EXPECT_THROW(dsc::readImage(dir.path().string(), header), dsc::ParameterError);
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
    // Named: the path, or for a directory the file in it at fault.
    EXPECT_TRUE(message.rfind(path + ": ", 0) == 0 || message.rfind(path + "/", 0) == 0) << message;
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

namespace {

// A three-slice synthetic series in dir/series; its slices, sorted.
std::vector<std::string> syntheticSeries(dsc::test::TempDir& dir, const std::string& uid) {
  dsc::test::SyntheticSeries s;
  s.seriesUid = uid;
  s.positions = dsc::test::stackPositions(3, 1.0);
  dsc::test::writeSyntheticSeries(dir.file("series"), "s", s);
  std::vector<std::string> slices;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("series"))) slices.push_back(e.path().string());
  std::sort(slices.begin(), slices.end());
  return slices;
}

// Every proper prefix of `file` (every `step`-th length) is refused with an InputError:
// none reads as a volume, none crashes. Returns the lengths that were read.
std::vector<std::size_t> prefixesRead(const std::string& file, const std::string& cut, std::size_t step,
                                      const std::function<std::string()>& readPath = {}) {
  const std::string bytes = dsc::test::readBytes(file);
  std::vector<std::size_t> read;
  for (std::size_t n = 0; n < bytes.size(); n += step) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << bytes.substr(0, n);
    try {
      dsc::readImage(readPath ? readPath() : cut);
      read.push_back(n);
    } catch (const dsc::InputError&) {
    }
  }
  return read;
}

}  // namespace

// Files cut at every length, in every format: refused, never read with whatever memory
// or the rest of a buffer held.
TEST(ImageReader, EveryPrefixOfAFileIsRefused) {
  dsc::PhantomParameters p;
  p.size = {8, 8, 8};
  p.noiseVariance = 0.01;
  const auto v = dsc::generatePhantom(p);
  dsc::test::TempDir dir;
  for (const std::string name : {"v.nrrd", "v.mha", "v.nii", "v.nii.gz"}) {
    dsc::writeVolume(v.image, dir.file(name));
    const auto read = prefixesRead(dir.file(name), dir.file("cut_" + name), 1);
    EXPECT_TRUE(read.empty()) << name << ": " << read.size() << " prefixes read, the first of " << read.front()
                              << " bytes";
  }
  // A raw NRRD and an 8-bit TIFF stack written by ITK.
  std::ofstream(dir.file("raw.nrrd"), std::ios::binary)
      << dsc::test::nrrd("dimension: 3\nsizes: 4 4 4", dsc::test::rawFloats(std::vector<float>(64, 0.5f)));
  EXPECT_TRUE(prefixesRead(dir.file("raw.nrrd"), dir.file("cut_raw.nrrd"), 1).empty());
  using ImageType = itk::Image<unsigned char, 3>;
  auto image = ImageType::New();
  ImageType::SizeType size;
  size.Fill(6);
  image->SetRegions(size);
  image->Allocate();
  for (std::size_t i = 0; i < 216; ++i) image->GetBufferPointer()[i] = static_cast<unsigned char>(i);
  itk::TIFFImageIOFactory::RegisterOneFactory();
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetFileName(dir.file("stack.tif"));
  writer->Update();
  const auto tiffRead = prefixesRead(dir.file("stack.tif"), dir.file("cut.tif"), 1);
  EXPECT_TRUE(tiffRead.empty()) << tiffRead.size() << " TIFF prefixes read, the first of " << tiffRead.front();
}

// One slice of a DICOM series cut at every length: the series is refused.
TEST(ImageReader, EveryPrefixOfADicomSliceIsRefused) {
  dsc::test::TempDir dir;
  const std::vector<std::string> slices = syntheticSeries(dir, "1.2.826.0.1.3680043.2.1125.1");
  const std::string series = dir.file("series");
  const std::string whole = dir.file("whole.dcm");
  std::filesystem::copy_file(slices[1], whole);
  const auto read = prefixesRead(whole, slices[1], 3, [&] { return series; });
  EXPECT_TRUE(read.empty()) << read.size() << " prefixes read, the first of " << read.front() << " bytes";
}

// A Part 10 slice whose file meta information (group 0002) is missing: GDCM would guess
// the encoding and abort on it, so the series is refused with the reason.
TEST(ImageReader, ADicomSliceWithoutFileMetaInformationIsRefused) {
  dsc::test::TempDir dir;
  const std::string slice = syntheticSeries(dir, "1.2.826.0.1.3680043.2.1125.2").front();
  const std::string series = dir.file("series");
  const std::string bytes = dsc::test::readBytes(slice);
  // (0002,0000) UL, the group's length, opens the meta information at byte 132.
  ASSERT_EQ(bytes.substr(132, 6), std::string("\x02\x00\x00\x00UL", 6));
  const auto groupLength = static_cast<std::size_t>(static_cast<unsigned char>(bytes[140])) |
                           static_cast<std::size_t>(static_cast<unsigned char>(bytes[141])) << 8;
  dsc::test::writeBytes(slice, bytes.substr(0, 132) + bytes.substr(144 + groupLength));
  expectInputError(series, "no transfer syntax");
  // A few bytes appended, too few for an element: GDCM would read them as one and abort.
  dsc::test::writeBytes(slice, bytes + std::string(5, '\0'));
  expectInputError(series, "truncated: 5 bytes after element (7FE0,0010), too few for another");
}

// Datasets without preamble and file meta information (as old scanners wrote them) are
// read like Part 10 files, and checked like them before GDCM sees them.
TEST(ImageReader, DicomDatasetsWithoutPreambleAreReadAndChecked) {
  dsc::test::TempDir dir;
  const std::vector<std::string> slices = syntheticSeries(dir, "1.2.826.0.1.3680043.2.1125.3");
  const std::string series = dir.file("series");
  const dsc::LoadedImage whole = dsc::readImage(series);
  for (const std::string& slice : slices) {
    const std::string bytes = dsc::test::readBytes(slice);
    const auto groupLength = static_cast<std::size_t>(static_cast<unsigned char>(bytes[140])) |
                             static_cast<std::size_t>(static_cast<unsigned char>(bytes[141])) << 8;
    dsc::test::writeBytes(slice, bytes.substr(144 + groupLength));  // the dataset alone
  }
  expectInputError(slices[0], "a single DICOM file; give the directory");
  const dsc::LoadedImage bare = dsc::readImage(series);
  EXPECT_EQ(bare.volume.geometry.size, whole.volume.geometry.size);
  EXPECT_EQ(bare.volume.voxels, whole.volume.voxels);
  // Cut inside its pixel data: refused, not read as if whole.
  const std::string bytes = dsc::test::readBytes(slices[1]);
  dsc::test::writeBytes(slices[1], bytes.substr(0, bytes.size() - 100));
  expectInputError(series, "a dataset without the DICOM preamble: truncated");
}

// MetaIO copies a field name, read up to the next '=' across lines, into a fixed buffer:
// a header line without '=' before binary data is refused before it parses the header.
TEST(ImageReader, MetaImageHeaderLinesMetaIOCannotParseAreRefused) {
  dsc::test::TempDir dir;
  const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";
  dsc::test::writeBytes(dir.file("spliced.mha"), head + "ElementDataFile " + std::string(600, '\x7f') + "\n= x\n");
  expectInputError(dir.file("spliced.mha"), "header line 5 is not a 'Name = Value' field");
  dsc::test::writeBytes(dir.file("long.mhd"), head + std::string(300, 'N') + " = 1\nElementDataFile = LOCAL\n");
  expectInputError(dir.file("long.mhd"), "header line 5 has a field name of 300 characters");
  dsc::test::writeBytes(dir.file("endless.mha"), head);
  expectInputError(dir.file("endless.mha"), "no ElementDataFile");
  dsc::test::writeBytes(dir.file("dims.mha"), "ObjectType = Image\nNDims = 5555555555555\nDimSize = 2 2 2\n"
                                               "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expectInputError(dir.file("dims.mha"), "header line 2: NDims must be 1 to 10");
  dsc::test::writeBytes(dir.file("value.mha"), "ObjectType = Ima" + std::string(300, '\xff') + "\n" + head.substr(19) +
                                                "ElementDataFile = LOCAL\n");
  expectInputError(dir.file("value.mha"), "header line 1 has a value of 303 characters (at most 250)");
  // A whole header with its data reads.
  dsc::test::writeBytes(dir.file("good.mha"), head + "ElementDataFile = LOCAL\n" + std::string(8, '\x01'));
  EXPECT_EQ(dsc::readImage(dir.file("good.mha")).volume.voxels.size(), 8u);
}

// niftilib's orientation (an SVD) never returns on some sform and qform values: headers
// with denormal, infinite or absurd orientation values are refused before ITK reads them.
TEST(ImageReader, NiftiOrientationsThatHangTheReaderAreRefused) {
  dsc::test::TempDir dir;
  dsc::FloatVolume v;
  v.geometry.size = {4, 4, 4};
  v.voxels.resize(64);
  for (std::size_t i = 0; i < v.voxels.size(); ++i) v.voxels[i] = static_cast<float>(i % 7);
  const std::string good = dir.file("good.nii");
  dsc::writeVolume(v, good);
  const std::string bytes = dsc::test::readBytes(good);
  const auto patched = [&](const std::string& name, std::size_t at, float value) {
    std::string b = bytes;
    b[254] = 1;  // sform_code
    b[255] = 0;
    std::memcpy(&b[at], &value, 4);
    dsc::test::writeBytes(dir.file(name), b);
    return dir.file(name);
  };
  EXPECT_EQ(dsc::readImage(patched("sform.nii", 292, 12.5f)).volume.voxels, v.voxels);  // srow_x[3], an offset
  expectInputError(patched("denormal.nii", 292, 3.4e-43f), "the sform (srow_x[3]) holds a denormal number");
  expectInputError(patched("far.nii", 292, 5.8e13f), "the sform (srow_x[3]) holds 5.8e+13, beyond 1e9");
  expectInputError(patched("nan.nii", 80, std::nanf("")), "the voxel size (pixdim[1]) is not finite");
  // A vox_offset below the header's end (niftilib reads from byte 352 then): the data
  // are still checked against the size the header announces.
  {
    std::string b = bytes;
    const float tiny = 2.27e-19f;
    std::memcpy(&b[108], &tiny, 4);
    const std::int16_t rows = 16000;
    std::memcpy(&b[44], &rows, 2);
    dsc::test::writeBytes(dir.file("offset.nii"), b);
    expectInputError(dir.file("offset.nii"), "truncated");
    const float far = 7e28f;  // beyond the file, and beyond any integer offset
    std::memcpy(&b[108], &far, 4);
    dsc::test::writeBytes(dir.file("far.nii"), b);
    expectInputError(dir.file("far.nii"), "truncated: 0 bytes of voxel data");
  }
  // niftilib guessed at a header of another size and allocated what its fields said.
  std::string b = bytes;
  b[3] = '\xfe';
  dsc::test::writeBytes(dir.file("size.nii"), b);
  expectInputError(dir.file("size.nii"), "not a NIfTI or ANALYZE header (its size field is");
}

// A few bytes under a header announcing a large volume: refused before ITK allocates it
// (NrrdIO would allocate the whole volume before finding the file short).
TEST(ImageReader, NrrdDataShorterThanItsHeaderAnnouncesIsRefusedBeforeAllocating) {
  dsc::test::TempDir dir;
  const std::string head = "NRRD0004\ntype: float\ndimension: 3\nsizes: 1000 1000 1000\nendian: little\n";
  dsc::test::writeBytes(dir.file("raw.nrrd"), head + "encoding: raw\n\n0123456789");
  expectInputError(dir.file("raw.nrrd"), "truncated: 10 bytes of voxel data where the header announces 4000000000");
  dsc::test::writeBytes(dir.file("detached.nhdr"), head + "encoding: raw\ndata file: detached.raw\n");
  dsc::test::writeBytes(dir.file("detached.raw"), std::string(100, '\0'));
  expectInputError(dir.file("detached.nhdr"), "truncated: 100 bytes");
  // A complete gzip NRRD of 2x2x2 reads; announced 1000^3, its 32 bytes are refused.
  const std::string small = dir.file("small.nrrd");
  dsc::FloatVolume v;
  v.geometry.size = {2, 2, 2};
  v.voxels = {0, 1, 2, 3, 4, 5, 6, 7};
  dsc::writeVolume(v, small);
  EXPECT_EQ(dsc::readImage(small).volume.voxels, v.voxels);
  std::string bytes = dsc::test::readBytes(small);
  const std::size_t sizes = bytes.find("sizes: 2 2 2");
  ASSERT_NE(sizes, std::string::npos);
  bytes.replace(sizes, 12, "sizes: 1000 1000 1000");
  dsc::test::writeBytes(dir.file("inflated.nrrd"), bytes);
  expectInputError(dir.file("inflated.nrrd"), "truncated: 32 bytes of voxel data where the header announces 4000000000");
}

// A DICOM finding of the fuzzer replayed as it ran it (its bytes after the first as two
// slices of one series): refused with `message`.
void expectRegressionSeriesRefused(const std::string& name, const std::string& message) {
  dsc::test::TempDir dir;
  const std::string input = dsc::test::readBytes(std::string(DSCSEG_FUZZ_REGRESSIONS_DIR) + "/" + name);
  ASSERT_GT(input.size(), 1u);
  std::filesystem::create_directories(dir.file("series"));
  dsc::test::writeBytes(dir.file("series/0001.dcm"), input.substr(1));
  dsc::test::writeBytes(dir.file("series/0002.dcm"), input.substr(1));
  expectInputError(dir.file("series"), message);
}

// The elements GDCM orders a series by must have their standard VR: an InstanceNumber of
// VR AS made its ordering assert (a finding that the child-process reader had turned
// into "the reader crashed" already).
TEST(ImageReader, DicomOrderingElementsOfAnotherVrAreRefused) {
  expectRegressionSeriesRefused("dicom-instance-number-of-vr-as", "element (0020,0013) has VR AS, not IS");
}

// Elements GDCM reads as fixed attributes (the pixel module's counts) must have their
// standard form, or GDCM asserts; the fuzzer's input for it is replayed as a directory.
TEST(ImageReader, DicomPixelCountsOfAnotherFormAreRefused) {
  expectRegressionSeriesRefused("dicom-samples-per-pixel-wrong-length",
                                "element (0028,0002) must hold one US value, not 2 bytes of VR UL");
}
