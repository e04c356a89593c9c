// Reading in a child process: the image and its description come back exactly; the
// child's InputError and ParameterError keep their type and message; a crash, an
// abort, exhausted memory or CPU time become one InputError naming the input.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "ChildProcessRead.h"
#include "TestSupport.h"
#include "dsc/Error.h"
#include "dsc/io/ImageReader.h"
#include "dsc/io/ImageWriter.h"

#if defined(__SANITIZE_ADDRESS__)
#define DSCSEG_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DSCSEG_TEST_ASAN 1
#endif
#endif

namespace {

using dsc::detail::ChildLimits;
using dsc::detail::readInChildProcess;

dsc::LoadedImage sample() {
  dsc::LoadedImage image;
  dsc::ImageGeometry& g = image.volume.geometry;
  g.size = {5, 4, 3};
  g.spacing = {0.5, 0.75, 2.5};
  g.origin = {-10.25, 3.0, 1e-7};
  g.direction = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  image.volume.voxels.resize(60);
  for (std::size_t i = 0; i < 60; ++i) image.volume.voxels[i] = static_cast<float>(i) * 0.37f - 7.0f;
  image.volume.voxels[3] = -0.0f;
  image.volume.voxels[4] = std::numeric_limits<float>::denorm_min();
  image.info.path = "some/dir";
  image.info.format = "DICOM";
  image.info.pixelType = "short";
  image.info.series = {"1.2.3", "T1 sag", "MR", 176, false};
  image.info.allSeries = {{"1.2.3", "T1 sag", "MR", 176, false}, {"1.2.4", "", "MR", 3, true}};
  image.info.notes = {"first note", ""};
  return image;
}

ChildLimits limits() {
  ChildLimits l;
  l.memoryBytes = std::uint64_t{1} << 30;
  l.cpuSeconds = 30;
  return l;
}

std::string messageOf(const std::function<dsc::LoadedImage()>& read, const ChildLimits& l = limits()) {
  try {
    readInChildProcess(read, "input.nrrd", l);
  } catch (const dsc::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(ChildProcessRead, TheImageAndItsDescriptionComeBackExactly) {
  const dsc::LoadedImage want = sample();
  const dsc::LoadedImage got = readInChildProcess([&] { return sample(); }, "x", limits());
  EXPECT_EQ(got.volume.geometry.size, want.volume.geometry.size);
  EXPECT_EQ(got.volume.geometry.spacing, want.volume.geometry.spacing);
  EXPECT_EQ(got.volume.geometry.origin, want.volume.geometry.origin);
  EXPECT_EQ(got.volume.geometry.direction, want.volume.geometry.direction);
  ASSERT_EQ(got.volume.voxels.size(), want.volume.voxels.size());
  EXPECT_EQ(std::memcmp(got.volume.voxels.data(), want.volume.voxels.data(), 60 * sizeof(float)), 0);
  EXPECT_EQ(got.info.path, want.info.path);
  EXPECT_EQ(got.info.format, want.info.format);
  EXPECT_EQ(got.info.pixelType, want.info.pixelType);
  EXPECT_EQ(got.info.series.uid, "1.2.3");
  EXPECT_EQ(got.info.series.sliceCount, 176u);
  ASSERT_EQ(got.info.allSeries.size(), 2u);
  EXPECT_EQ(got.info.allSeries[1].uid, "1.2.4");
  EXPECT_TRUE(got.info.allSeries[1].localizer);
  EXPECT_EQ(got.info.notes, want.info.notes);
}

TEST(ChildProcessRead, ErrorsKeepTheirTypeAndMessage) {
  try {
    readInChildProcess([]() -> dsc::LoadedImage { throw dsc::InputError("f.nrrd: truncated data"); }, "f.nrrd",
                       limits());
    FAIL();
  } catch (const dsc::InputError& e) {
    EXPECT_STREQ(e.what(), "f.nrrd: truncated data");
  }
  EXPECT_THROW(readInChildProcess([]() -> dsc::LoadedImage { throw dsc::ParameterError("bad spacing"); }, "f",
                                  limits()),
               dsc::ParameterError);
  EXPECT_EQ(messageOf([]() -> dsc::LoadedImage { throw std::runtime_error("surprise"); }),
            "input.nrrd: the reader failed: surprise");
}

TEST(ChildProcessRead, ACrashOrAnAbortBecomesAnInputError) {
  EXPECT_NE(messageOf([]() -> dsc::LoadedImage { std::abort(); }).find("input.nrrd: the reader crashed on this file"),
            std::string::npos);
  EXPECT_NE(messageOf([]() -> dsc::LoadedImage {
              ::raise(SIGSEGV);
              return {};
            }).find("crashed"),
            std::string::npos);
  EXPECT_NE(messageOf([]() -> dsc::LoadedImage { ::_exit(3); }).find("the reader stopped (exit status 3"),
            std::string::npos);
}

TEST(ChildProcessRead, ALoopIsStoppedByTheCpuLimit) {
  ChildLimits l = limits();
  l.cpuSeconds = 1;
  const std::string m = messageOf(
      []() -> dsc::LoadedImage {
        volatile unsigned long x = 0;
        for (;;) x = x + 1;
      },
      l);
  EXPECT_NE(m.find("input.nrrd: reading took more than 1 s of CPU time"), std::string::npos) << m;
}

TEST(ChildProcessRead, AnAllocationBeyondTheMemoryLimitIsRefused) {
#ifdef DSCSEG_TEST_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves more address space than any limit";
#else
  ChildLimits l = limits();
  l.memoryBytes = std::uint64_t{256} << 20;
  const std::string m = messageOf(
      []() -> dsc::LoadedImage {
        std::vector<float> huge(std::size_t{1} << 30);  // 4 GB
        huge[12345] = 1.0f;
        return {};
      },
      l);
  EXPECT_NE(m.find("input.nrrd: reading needs more than the 256 MB"), std::string::npos) << m;
#endif
}

TEST(ChildProcessRead, ReadImageGivesWhatTheInProcessReaderGives) {
  dsc::test::TempDir dir;
  dsc::FloatVolume v = sample().volume;
  const std::string path = dir.file("v.nrrd");
  dsc::writeVolume(v, path);
  dsc::ReadOptions here;
  here.isolation = dsc::ReadOptions::Isolation::InProcess;
  const dsc::LoadedImage a = dsc::readImage(path);
  const dsc::LoadedImage b = dsc::readImage(path, here);
  EXPECT_EQ(a.volume.voxels, b.volume.voxels);
  EXPECT_EQ(a.volume.geometry.origin, b.volume.geometry.origin);
  EXPECT_EQ(a.volume.geometry.direction, b.volume.geometry.direction);
  EXPECT_EQ(a.info.format, "NRRD");
  EXPECT_EQ(a.info.pixelType, b.info.pixelType);
  EXPECT_THROW(dsc::readImage(dir.file("missing.nrrd")), dsc::InputError);
}

}  // namespace
