#include "dsc/io/ImageWriter.h"

#include <filesystem>

#include <itkImageFileWriter.h>

#include "HeaderText.h"
#include "ItkErrorMessage.h"
#include "ItkImageIOFactories.h"
#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/Error.h"
#include "dsc/StagedFile.h"
#include "dsc/io/OutputPath.h"

namespace dsc {
namespace {

namespace fs = std::filesystem;
using detail::endsWith;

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
  const std::string name = lower(fs::path(path).filename().string());
  StagedFile staged(path, endsWith(name, ".nii.gz") ? ".nii.gz" : fs::path(name).extension().string());
  try {
    auto writer = itk::ImageFileWriter<itk::Image<T, 3>>::New();
    writer->SetFileName(staged.writePath());
    writer->SetInput(detail::toItk(volume));
    writer->SetUseCompression(true);
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw OutputError(path + ": cannot write: " + detail::describe(e));
  }
  staged.commit();
}

}  // namespace

bool isSupportedVolumeExtension(const std::string& path) {
  const std::string p = lower(fs::path(path).filename().string());
  return endsWith(p, ".nrrd") || endsWith(p, ".nii") || endsWith(p, ".nii.gz") || endsWith(p, ".mha");
}

void writeVolume(const FloatVolume& volume, const std::string& path) { writeAtomically(volume, path); }
void writeVolume(const LabelVolume& volume, const std::string& path) { writeAtomically(volume, path); }

}  // namespace dsc
