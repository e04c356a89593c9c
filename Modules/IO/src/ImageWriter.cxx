#include "dsc/io/ImageWriter.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include <itkImageFileWriter.h>

#include "ItkErrorMessage.h"
#include "ItkImageIOFactories.h"
#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/Error.h"
#include "dsc/io/OutputPath.h"

namespace dsc {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

template <typename T>
void writeAtomically(const Volume<T>& volume, const std::string& path) {
  if (!isSupportedVolumeExtension(path)) {
    throw OutputError(path + ": unsupported output format (use .nrrd, .nii, .nii.gz or .mha)");
  }
  if (volume.voxels.size() != volume.geometry.voxelCount() || volume.voxels.empty()) {
    throw InternalError(path + ": volume to write is empty or inconsistent");
  }
  requireWritableOutput(path);
  detail::registerImageIOFactories();
  // The temporary name keeps the destination's extension, which selects the ITK writer.
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temp = dir / (".dscseg-tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                               target.filename().string());
  std::error_code ec;
  try {
    auto writer = itk::ImageFileWriter<itk::Image<T, 3>>::New();
    writer->SetFileName(temp.string());
    writer->SetInput(detail::toItk(volume));
    writer->SetUseCompression(true);
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    fs::remove(temp, ec);
    throw OutputError(path + ": cannot write: " + detail::describe(e));
  }
  fs::rename(temp, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temp, ec);
    throw OutputError(path + ": cannot move the written file into place: " + reason);
  }
}

}  // namespace

bool isSupportedVolumeExtension(const std::string& path) {
  const std::string p = lower(fs::path(path).filename().string());
  return endsWith(p, ".nrrd") || endsWith(p, ".nii") || endsWith(p, ".nii.gz") || endsWith(p, ".mha");
}

void writeVolume(const FloatVolume& volume, const std::string& path) { writeAtomically(volume, path); }
void writeVolume(const LabelVolume& volume, const std::string& path) { writeAtomically(volume, path); }

}  // namespace dsc
