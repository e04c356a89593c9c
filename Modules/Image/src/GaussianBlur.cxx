#include "dsc/image/GaussianBlur.h"

#include <cmath>

#include "dsc/Error.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

FloatVolume gaussianBlur(const FloatVolume& volume, double sigmaMm) {
  if (!(std::isfinite(sigmaMm) && sigmaMm >= 0.0)) throw ParameterError("blur sigma must be >= 0");
  FloatVolume out = volume;
  if (sigmaMm == 0.0 || volume.voxels.empty()) return out;
  std::vector<float> tmp(volume.voxels.size());
  for (int axis = 0; axis < 3; ++axis) {
    const double sigmaVoxels = sigmaMm / volume.geometry.spacing[axis];
    if (volume.geometry.size[axis] < 2 || sigmaVoxels < 1e-3) continue;
    convolveAxis(out.voxels, tmp, volume.geometry.size, axis, gaussianKernel(sigmaVoxels));
    out.voxels.swap(tmp);
  }
  return out;
}

}  // namespace dsc
