// Internal: reading one series of a DICOM directory.
#pragma once

#include <string>

#include "dsc/io/ImageReader.h"

namespace dsc::detail {

// See readImage(); `directory` is an existing directory.
LoadedImage readDicomDirectory(const std::string& directory, const ReadOptions& options);

}  // namespace dsc::detail
