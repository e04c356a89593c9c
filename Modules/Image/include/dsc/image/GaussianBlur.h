// Separable Gaussian smoothing with a physical (mm) standard deviation.
#pragma once

#include <array>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

// Convolves with a normalised Gaussian of standard deviation sigmaMm along each axis
// (sigmaMm / spacing voxels, truncated at 3 sigma), replicating edge voxels at the
// border. sigmaMm = 0 returns a copy; sigmaMm < 0 throws ParameterError.
// O(#voxels * kernel width) per axis.
FloatVolume gaussianBlur(const FloatVolume& volume, double sigmaMm);

// The taps gaussianBlur convolves with along each axis of a grid of this spacing, for
// convolveSeparable (SeparableFilter.h); an axis where sigmaMm is below 1e-3 voxel gets
// none and is left alone. sigmaMm > 0.
std::array<std::vector<double>, 3> gaussianTaps(double sigmaMm, const std::array<double, 3>& spacing);

}  // namespace dsc
