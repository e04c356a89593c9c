#include "dsc/io/ImageReader.h"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

#include <itkImageFileReader.h>
#include <itkImageIOFactory.h>

#include "ChildProcessRead.h"
#include "DataSizeCheck.h"
#include "DetachedData.h"
#include "DicomFileCheck.h"
#include "DicomSeriesReader.h"
#include "MetaImageHeaderCheck.h"
#include "NiftiHeaderCheck.h"
#include "NrrdHeaderCheck.h"
#include "StderrCapture.h"
#include "TiffPageCheck.h"
#include "ItkErrorMessage.h"
#include "ItkImageIOFactories.h"
#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/Error.h"
#include "dsc/image/Volume.h"
#include "dsc/image/VolumeStatistics.h"

namespace dsc {
namespace {

namespace fs = std::filesystem;

std::string formatName(const itk::ImageIOBase& io) {
  const std::string cls = io.GetNameOfClass();
  if (cls == "NrrdImageIO") return "NRRD";
  if (cls == "NiftiImageIO") return "NIfTI";
  if (cls == "MetaImageIO") return "MetaImage";
  if (cls == "TIFFImageIO") return "TIFF";
  if (cls == "GDCMImageIO") return "DICOM";
  return cls;
}

// The mesh is placed by the direction matrix (row-major, columns = axes): a shear or a
// scale in it would distort and possibly invert it (ITK tolerates such headers).
void requireOrthonormalDirection(const std::string& path, const std::array<double, 9>& direction) {
  if (!isOrthonormal(direction, 1e-3))
    throw InputError(path + ": the direction matrix is not orthonormal (a shear or scale in the header)");
}

// spacingGiven: the caller replaces the header's spacing (ReadOptions::spacing).
// headerOnly: the checks and the geometry, no voxels (ReadOptions::headerOnly).
LoadedImage readImageFile(const std::string& path, bool spacingGiven, bool headerOnly) {
  // Before ITK picks a reader: its probes parse the header already (libtiff follows a
  // looping or bogus page chain for ever, NrrdIO and MetaIO abort on a long unparsable
  // line, niftilib's orientation never returns on denormals). The NRRD and TIFF checks
  // go by the file's magic bytes, the MetaImage and NIfTI ones by its name (as ITK does).
  if (const std::string problem = detail::nrrdHeaderProblem(path); !problem.empty())
    throw InputError(path + ": " + problem);
  if (const std::string problem = detail::metaImageHeaderProblem(path); !problem.empty())
    throw InputError(path + ": " + problem);
  if (const std::string problem = detail::niftiHeaderProblem(path); !problem.empty())
    throw InputError(path + ": " + problem);
  if (const std::string problem = detail::tiffPageProblem(path); !problem.empty())
    throw InputError(path + ": " + problem);
  // DICOM by the structure walk, never by GDCM's probe: GDCM's factory is not
  // registered, as its probe parses any file and allocates what hostile bytes ask for.
  if (detail::checkDicomFile(path).dicom)
    throw InputError(path + ": a single DICOM file; give the directory that holds the series");
  detail::requireSafeDetachedData(path);
  itk::ImageIOBase::Pointer io =
      itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  if (!io) {
    throw InputError(path + ": not an image in a supported format (NRRD, NIfTI, MetaImage, TIFF, DICOM directory)");
  }
  LoadedImage out;
  out.info.path = path;
  out.info.format = formatName(*io);
  io->SetFileName(path);
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path + ": cannot read the " + out.info.format + " header: " + detail::describe(e));
  }
  out.info.pixelType = itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType());
  const unsigned dims = io->GetNumberOfDimensions();
  std::ostringstream sizeText;
  for (unsigned a = 0; a < dims; ++a) sizeText << (a ? "x" : "") << io->GetDimensions(a);
  if (dims < 3) throw InputError(path + ": " + std::to_string(dims) + "-D image (" + sizeText.str() + "); a 3-D volume is needed");
  for (unsigned a = 3; a < dims; ++a) {
    if (io->GetDimensions(a) != 1) {
      throw InputError(path + ": " + std::to_string(dims) + "-D image (" + sizeText.str() + "); a 3-D volume is needed");
    }
  }
  for (unsigned a = 0; a < 3; ++a) {
    if (io->GetDimensions(a) == 0) throw InputError(path + ": empty image (" + sizeText.str() + ", 0 voxels)");
    if (io->GetDimensions(a) > static_cast<itk::SizeValueType>(std::numeric_limits<int>::max()))
      throw InputError(path + ": " + sizeText.str() + " voxels; at most 2^31 - 1 along an axis");
  }
  if (io->GetNumberOfComponents() != 1) {
    throw InputError(path + ": pixels have " + std::to_string(io->GetNumberOfComponents()) +
                     " components (colour or vector image); a scalar volume is needed");
  }
  if (io->GetDimensions(0) == 1 && io->GetDimensions(1) == 1 && io->GetDimensions(2) == 1)
    throw InputError(path + ": a single voxel (1x1x1); a 3-D volume is needed");
  if (io->GetDimensions(2) == 1) {
    throw InputError(path + ": 2-D image (" + sizeText.str() + ", a single slice); a 3-D volume is needed");
  }

  // The geometry before the voxels: ITK refuses a zero spacing or a singular direction
  // only while reading them, in words that blame the data.
  std::array<double, 9> direction{};
  for (unsigned a = 0; a < 3; ++a) {
    const double spacing = io->GetSpacing(a);
    if (!spacingGiven && !(std::isfinite(spacing) && spacing > 0.0)) {
      std::ostringstream text;
      text << path << ": the header gives axis " << a << " a voxel spacing of " << spacing << "; it must be positive";
      throw InputError(text.str());
    }
    const std::vector<double> axis = io->GetDirection(a);
    for (unsigned r = 0; r < 3; ++r) direction[r * 3 + a] = r < axis.size() ? axis[r] : 0.0;
  }
  requireOrthonormalDirection(path, direction);

  if (headerOnly) {  // the data is not looked at (a compressed stream is not inflated)
    ImageGeometry& g = out.volume.geometry;
    for (unsigned a = 0; a < 3; ++a) {
      g.size[a] = static_cast<int>(io->GetDimensions(a));
      g.spacing[a] = io->GetSpacing(a);
      g.origin[a] = io->GetOrigin(a);
    }
    g.direction = direction;
    return out;
  }
  detail::requireCompleteData(path, out.info.format, static_cast<std::uint64_t>(io->GetImageSizeInBytes()));
  using ImageType = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetFileName(path);
  reader->SetImageIO(io);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path + ": cannot read the voxel data (truncated or corrupt file?): " + detail::describe(e));
  }
  out.volume = detail::fromItk(*reader->GetOutput());
  if (out.info.format == "TIFF") {
    out.info.notes.push_back("TIFF stores no slice spacing: z spacing is 1 unless overridden");
  }
  return out;
}

LoadedImage readImageHere(const std::string& path, const ReadOptions& options) {
  detail::registerImageIOFactories();
  if (options.spacing) {
    for (const double s : *options.spacing) {
      if (!(std::isfinite(s) && s > 0.0)) throw ParameterError("spacing override must be > 0 in every axis");
    }
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (path.empty() || !fs::exists(status)) throw InputError(path + ": no such file or directory");
  if (!fs::is_directory(status) && !fs::is_regular_file(status))
    throw InputError(path + ": not a regular file (a device, FIFO or socket); refusing to read it");
  if (::access(path.c_str(), fs::is_directory(status) ? (R_OK | X_OK) : R_OK) != 0)
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");

  LoadedImage out;
  const detail::StderrCapture quiet;  // the readers' own lines stay off the terminal
  try {
    if (fs::is_directory(status)) {
      if (options.headerOnly)
        throw ParameterError(path + ": a header-only read is for image files, not DICOM directories");
      out = detail::readDicomDirectory(path, options);
    } else {
      if (!options.seriesUid.empty()) throw InputError(path + ": --series-uid applies to a DICOM directory only");
      out = readImageFile(path, options.spacing.has_value(), options.headerOnly);
    }
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path + ": " + detail::describe(e));
  }
  // Voxels are computed in single precision: a double beyond its range arrives infinite.
  if (!options.headerOnly)
    requireFiniteNonEmpty(out.volume, path,
                          out.info.pixelType == "double"
                              ? "NaN, infinite or beyond the single-precision range (+-3.4e38)"
                              : "NaN or infinite");
  // Again on the volume as read: a DICOM series' direction comes from its slices.
  requireOrthonormalDirection(path, out.volume.geometry.direction);
  if (options.spacing) {
    out.volume.geometry.spacing = *options.spacing;
    out.info.notes.push_back("spacing overridden by the user");
  }
  return out;
}

}  // namespace

LoadedImage readImage(const std::string& path, const ReadOptions& options) {
  if (options.isolation == ReadOptions::Isolation::InProcess) return readImageHere(path, options);
  return detail::readInChildProcess([&] { return readImageHere(path, options); }, path,
                                    detail::defaultChildLimits());
}

}  // namespace dsc
