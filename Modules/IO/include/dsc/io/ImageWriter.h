// Writing volumes, atomically: the data go to a temporary file in the destination's
// directory, which is renamed onto the destination only once complete, so a failure
// never leaves a half-written output.
#pragma once

#include <string>

#include "dsc/image/Volume.h"

namespace dsc {

// The format follows the extension: .nrrd (gzip), .nii, .nii.gz, .mha (compressed).
// Throws OutputError("<path>: <problem>") for another extension, an unwritable
// directory or a failed write (the temporary file is removed).
void writeVolume(const FloatVolume& volume, const std::string& path);
void writeVolume(const LabelVolume& volume, const std::string& path);

// True if writeVolume supports the extension of `path`.
bool isSupportedVolumeExtension(const std::string& path);

}  // namespace dsc
