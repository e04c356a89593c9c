// Separable Gaussian smoothing with a physical (mm) standard deviation.
#pragma once

#include "dsc/image/Volume.h"

namespace dsc {

// Convolves with a normalised Gaussian of standard deviation sigmaMm along each axis
// (sigmaMm / spacing voxels, truncated at 3 sigma), replicating edge voxels at the
// border. sigmaMm = 0 returns a copy; sigmaMm < 0 throws ParameterError.
// O(#voxels * kernel width) per axis.
FloatVolume gaussianBlur(const FloatVolume& volume, double sigmaMm);

}  // namespace dsc
