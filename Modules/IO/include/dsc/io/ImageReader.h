// Reading a volume from a file (NRRD, NIfTI, MetaImage, TIFF) or a DICOM directory
// into a FloatVolume, keeping the physical geometry exactly as the file states it
// (origin, spacing, direction, in ITK's LPS convention).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct ReadOptions {
  // DICOM directory: SeriesInstanceUID (0020,000E) of the series to read. Empty: the
  // series with the most slices that is not a localizer.
  std::string seriesUid;
  // Replaces the spacing the file states (mm, each > 0); needed for TIFF, whose z
  // spacing ITK reads as 1.
  std::optional<std::array<double, 3>> spacing;
  // Where the third-party readers run. ChildProcess (the default): in a forked child
  // under limits of memory (what the machine has free) and CPU time (600 s), so that a
  // reader that crashes, loops or allocates without bound on a file no check knows yet
  // ends in an InputError, not in the caller's death. InProcess: in the caller (what a
  // fuzzer needs, to see the crash).
  enum class Isolation { ChildProcess, InProcess };
  Isolation isolation = Isolation::ChildProcess;
  // An image file's header only: its geometry, format and pixel type, after the checks
  // of the header (not of the data, which is not looked at: a compressed stream is not
  // inflated); the volume comes back without voxels (what a scheduler needs to know
  // before the run). Not for a DICOM directory.
  bool headerOnly = false;
};

struct DicomSeriesSummary {
  std::string uid;          // SeriesInstanceUID
  std::string description;  // SeriesDescription (0008,103E)
  std::string modality;     // Modality (0008,0060)
  std::size_t sliceCount = 0;
  bool localizer = false;   // ImageType (0008,0008) contains LOCALIZER
};

struct ImageInfo {
  std::string path;
  std::string format;     // "NRRD", "NIfTI", "MetaImage", "TIFF" or "DICOM"
  std::string pixelType;  // component type stored in the file, e.g. "short", "unsigned_char"
  // DICOM only: the series read, and every series found in the directory.
  DicomSeriesSummary series;
  std::vector<DicomSeriesSummary> allSeries;
  std::vector<std::string> notes;  // remarks for the user, e.g. "spacing overridden"
  // DICOM only: the padding the series declares (PixelPaddingValue, up to
  // PixelPaddingRangeLimit), in the volume's units (rescale applied), widened by half a
  // stored step. Absent when the series declares none.
  std::optional<std::array<double, 2>> declaredPadding;
};

struct LoadedImage {
  FloatVolume volume;
  ImageInfo info;
};

// Reads `path`: a directory is read as a DICOM series (slope/intercept applied once,
// by GDCM, so CT comes out in Hounsfield units), anything else as an image file.
// Throws InputError("<path>: <problem>") for: a missing path, a file in no supported
// format, unreadable or truncated data, an image that is not 3-D (or has a single
// slice), multi-component pixels, an empty image, NaN or infinite voxels, a directory
// without DICOM, an unknown series UID, a series with uneven slice gaps, duplicate
// positions, varying orientation or gantry tilt, and for a reader that crashed or ran
// out of its limits (options.isolation); ParameterError for a bad spacing.
LoadedImage readImage(const std::string& path, const ReadOptions& options = {});

}  // namespace dsc
