#include "dsc/image/GaussianBlur.h"

#include <array>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

FloatVolume gaussianBlur(const FloatVolume& volume, double sigmaMm) {
  if (!(std::isfinite(sigmaMm) && sigmaMm >= 0.0)) throw ParameterError("blur sigma must be >= 0");
  if (sigmaMm == 0.0 || volume.voxels.empty()) return volume;
  FloatVolume out;
  out.geometry = volume.geometry;
  std::vector<float> tmp;
  convolveSeparable(volume.voxels, out.voxels, tmp, volume.geometry.size, gaussianTaps(sigmaMm, volume.geometry.spacing));
  return out;
}

std::array<std::vector<double>, 3> gaussianTaps(double sigmaMm, const std::array<double, 3>& spacing) {
  std::array<std::vector<double>, 3> taps;  // an axis of a (practically) zero width stays
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double sigmaVoxels = sigmaMm / spacing[axis];
    if (sigmaVoxels >= 1e-3) taps[axis] = gaussianKernel(sigmaVoxels);
  }
  return taps;
}

}  // namespace dsc
