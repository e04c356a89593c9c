// Fuzz target: the image readers (NRRD, MetaImage, NIfTI, TIFF, a DICOM directory) on
// hostile bytes. The first byte picks the format; the rest is the file. Every outcome but
// a volume or an InputError/ParameterError is a finding: a crash, a sanitizer report, another exception,
// or a volume that breaks the reader's own promises (size, finite voxels).
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsc/Error.h"
#include "dsc/io/ImageReader.h"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch() {
  static const fs::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    fs::path d = fs::path(base && *base ? base : "/tmp") / ("dscseg-fuzz-reader-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void writeFile(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

// The readers send stderr to a capture while ITK runs (StderrCapture.h): sanitizer
// reports must go to the real stderr, so they get a duplicate of it before any read.
extern "C" __attribute__((weak)) void __sanitizer_set_report_fd(void* fd);

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (__sanitizer_set_report_fd)
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(::dup(2))));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kFormats[] = {".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".tif", "dicom"};
  const std::string format = kFormats[data[0] % 8];
  const fs::path dir = scratch() / "case";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  fs::path input;
  if (format == "dicom") {  // the same bytes as two slices of a series
    input = dir / "series";
    fs::create_directories(input);
    writeFile(input / "0001.dcm", data + 1, size - 1);
    writeFile(input / "0002.dcm", data + 1, size - 1);
  } else {
    input = dir / ("image" + format);
    writeFile(input, data + 1, size - 1);
    // A detached header may name a data file beside it: give it one to read.
    writeFile(dir / "image.raw", data + 1, size - 1);
  }
  try {
    dsc::ReadOptions inProcess;  // a crash must reach the fuzzer
    inProcess.isolation = dsc::ReadOptions::Isolation::InProcess;
    const dsc::LoadedImage image = dsc::readImage(input.string(), inProcess);
    const dsc::FloatVolume& v = image.volume;
    if (v.voxels.size() != v.geometry.voxelCount() || v.voxels.empty()) std::abort();
    for (const float x : v.voxels)
      if (!std::isfinite(x)) std::abort();
  } catch (const dsc::InputError&) {
    // refused with a message: the expected answer to most inputs
  } catch (const dsc::ParameterError&) {
  }
  fs::remove_all(dir, ec);
  return 0;
}
