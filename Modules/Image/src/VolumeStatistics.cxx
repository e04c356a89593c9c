#include "dsc/image/VolumeStatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"

namespace dsc {

VolumeStatistics computeStatistics(const FloatVolume& volume) {
  // Per chunk of voxels on all threads, joined in chunk order: the chunks do not depend
  // on the thread count, so neither does the mean's last bit.
  struct Part {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    double sum = 0.0;
    std::size_t finite = 0, nonFinite = 0, firstNonFinite = 0;
  };
  constexpr std::size_t kGrain = std::size_t{1} << 18;
  const std::vector<Part> parts =
      resultsInChunks<Part>(volume.voxels.size(), kGrain, [&](std::size_t begin, std::size_t end) {
        Part q;
        const float* x = volume.voxels.data();
        for (std::size_t k = begin; k < end; ++k) {
          const double v = x[k];
          if (!std::isfinite(v)) {
            if (q.nonFinite == 0) q.firstNonFinite = k;
            ++q.nonFinite;
            continue;
          }
          q.lo = std::min(q.lo, v);
          q.hi = std::max(q.hi, v);
          q.sum += v;
          ++q.finite;
        }
        return q;
      });
  VolumeStatistics s;
  Part all;
  for (const Part& q : parts) {
    if (q.nonFinite > 0 && s.nonFiniteCount == 0) s.firstNonFinite = q.firstNonFinite;
    s.nonFiniteCount += q.nonFinite;
    all.lo = std::min(all.lo, q.lo);
    all.hi = std::max(all.hi, q.hi);
    all.sum += q.sum;
    all.finite += q.finite;
  }
  if (all.finite > 0) {
    s.minimum = all.lo;
    s.maximum = all.hi;
    s.mean = all.sum / static_cast<double>(all.finite);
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
