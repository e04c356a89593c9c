#include "dsc/image/VolumeStatistics.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "dsc/Error.h"

namespace dsc {

VolumeStatistics computeStatistics(const FloatVolume& volume) {
  VolumeStatistics s;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  std::size_t finite = 0;
  for (std::size_t n = 0; n < volume.voxels.size(); ++n) {
    const double v = volume.voxels[n];
    if (!std::isfinite(v)) {
      if (s.nonFiniteCount == 0) s.firstNonFinite = n;
      ++s.nonFiniteCount;
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    ++finite;
  }
  if (finite > 0) {
    s.minimum = lo;
    s.maximum = hi;
    s.mean = sum / static_cast<double>(finite);
  }
  return s;
}

void requireFiniteNonEmpty(const FloatVolume& volume, const std::string& what, const std::string& nonFinite) {
  const auto& sz = volume.geometry.size;
  if (volume.geometry.voxelCount() == 0 || volume.voxels.empty()) {
    std::ostringstream msg;
    msg << what << ": empty image (" << sz[0] << "x" << sz[1] << "x" << sz[2] << ", 0 voxels)";
    throw InputError(msg.str());
  }
  if (volume.voxels.size() != volume.geometry.voxelCount()) {
    throw InternalError(what + ": voxel array does not match the image size");
  }
  const VolumeStatistics s = computeStatistics(volume);
  if (s.nonFiniteCount > 0) {
    const std::size_t n = s.firstNonFinite;
    const std::size_t nx = static_cast<std::size_t>(sz[0]);
    const std::size_t ny = static_cast<std::size_t>(sz[1]);
    std::ostringstream msg;
    msg << what << ": " << s.nonFiniteCount << " voxel(s) are " << nonFinite << " (first at index "
        << n % nx << "," << (n / nx) % ny << "," << n / (nx * ny) << ")";
    throw InputError(msg.str());
  }
}

}  // namespace dsc
