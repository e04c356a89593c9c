// Atomic volume writing.
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "dsc/Error.h"
#include "dsc/io/ImageReader.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/io/OutputPath.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

dsc::PhantomVolumes smallPhantom() {
  dsc::PhantomParameters p;
  p.size = {16, 12, 10};
  p.phases = 4;
  return dsc::generatePhantom(p);
}

}  // namespace

TEST(ImageWriter, WritesLabelsAndLeavesNoTemporaryFile) {
  dsc::test::TempDir dir;
  const auto v = smallPhantom();
  for (const char* name : {"labels.nrrd", "labels.nii.gz", "labels.nii", "labels.mha"}) {
    dsc::writeVolume(v.labels, dir.file(name));
    const auto back = dsc::readImage(dir.file(name));
    EXPECT_EQ(back.info.pixelType, "unsigned_char") << name;
    ASSERT_EQ(back.volume.voxels.size(), v.labels.voxels.size());
    for (std::size_t i = 0; i < v.labels.voxels.size(); ++i) {
      ASSERT_EQ(back.volume.voxels[i], static_cast<float>(v.labels.voxels[i])) << name;
    }
  }
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 4u);
}

TEST(ImageWriter, OverwritesAnExistingFile) {
  dsc::test::TempDir dir;
  const auto v = smallPhantom();
  dsc::test::writeBytes(dir.file("image.nrrd"), "old");
  dsc::writeVolume(v.image, dir.file("image.nrrd"));
  EXPECT_EQ(dsc::readImage(dir.file("image.nrrd")).volume.voxels, v.image.voxels);
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 1u);
}

TEST(ImageWriter, RefusesUnsupportedFormatsAndMissingDirectories) {
  dsc::test::TempDir dir;
  const auto v = smallPhantom();
  EXPECT_THROW(dsc::writeVolume(v.image, dir.file("image.png")), dsc::OutputError);
  EXPECT_THROW(dsc::writeVolume(v.image, dir.file("image.mhd")), dsc::OutputError);
  EXPECT_THROW(dsc::writeVolume(v.image, dir.file("missing/image.nrrd")), dsc::OutputError);
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 0u);
}

TEST(OutputPath, ChecksTheDirectory) {
  dsc::test::TempDir dir;
  EXPECT_NO_THROW(dsc::requireWritableOutput(dir.file("out.vtu")));
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 0u);  // the probe is gone
  EXPECT_THROW(dsc::requireWritableOutput(dir.path().string()), dsc::OutputError);
  EXPECT_THROW(dsc::requireWritableOutput(dir.file("no/such/dir/out.vtu")), dsc::OutputError);
  dsc::test::writeBytes(dir.file("plain"), "x");
  EXPECT_THROW(dsc::requireWritableOutput(dir.file("plain/out.vtu")), dsc::OutputError);
  EXPECT_THROW(dsc::requireWritableOutput(""), dsc::OutputError);
  if (std::filesystem::exists("/proc/self")) {
    EXPECT_THROW(dsc::requireWritableOutput("/proc/dscseg-out.vtu"), dsc::OutputError);
  }
}
