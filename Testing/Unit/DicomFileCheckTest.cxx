// The DICOM check before any reader sees a file: decided by the file's first kilobyte,
// so that a volume of gigabytes is not read into memory to learn it is no DICOM.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "DicomFileCheck.h"
#include "TestSupport.h"

namespace {

// A pipe gives its first bytes and then nothing until its writer closes it: a check that
// read to the end would wait for the writer, which closes only after the check returned
// (or after a minute, so that a wrong check fails instead of hanging).
TEST(DicomFileCheck, AnImageIsToldFromItsFirstKilobyte) {
  dsc::test::TempDir dir;
  const std::string fifo = dir.file("volume.nrrd");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ::signal(SIGPIPE, SIG_IGN);  // a reader that closes early must not end the test
  std::atomic<bool> checked{false}, closed{false};
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    const std::string header = "NRRD0004\ntype: float\ndimension: 3\nsizes: 512 512 512\nencoding: raw\n\n";
    std::string bytes = header + std::string(4096, '\x01');
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    (void)written;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!checked && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    closed = true;
    ::close(fd);
  });
  const dsc::detail::DicomFileCheck c = dsc::detail::checkDicomFile(fifo);
  const bool beforeTheEnd = !closed;
  checked = true;
  writer.join();
  EXPECT_FALSE(c.dicom);
  EXPECT_TRUE(c.problem.empty()) << c.problem;
  EXPECT_TRUE(beforeTheEnd) << "the check read past the first kilobyte of an image";
}

// Files shorter than a kilobyte are decided as before: an empty file and a short text
// are no DICOM; a ".dcm" file shorter than the preamble is a slice cut short.
TEST(DicomFileCheck, ShortFilesAreDecidedByWhatTheyHold) {
  dsc::test::TempDir dir;
  dsc::test::writeBytes(dir.file("empty.nrrd"), "");
  dsc::test::writeBytes(dir.file("short.txt"), "not an image");
  dsc::test::writeBytes(dir.file("cut.dcm"), std::string(100, '\0'));
  EXPECT_FALSE(dsc::detail::checkDicomFile(dir.file("empty.nrrd")).dicom);
  EXPECT_FALSE(dsc::detail::checkDicomFile(dir.file("short.txt")).dicom);
  const dsc::detail::DicomFileCheck cut = dsc::detail::checkDicomFile(dir.file("cut.dcm"));
  EXPECT_TRUE(cut.dicom);
  EXPECT_EQ(cut.problem, "truncated: 100 bytes, too short for a DICOM file");
}

}  // namespace
