#include "dsc/image/GaussianBlur.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"

namespace dsc {
namespace {

std::vector<double> kernel(double sigmaVoxels) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigmaVoxels)));
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int t = -radius; t <= radius; ++t) {
    const double v = std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    w[static_cast<std::size_t>(t + radius)] = v;
    sum += v;
  }
  for (double& v : w) v /= sum;
  return w;
}

void blurAxis(const std::vector<float>& in, std::vector<float>& out, const std::array<int, 3>& size, int axis,
              const std::vector<double>& w) {
  const int radius = static_cast<int>(w.size() / 2);
  const std::size_t stride = axis == 0 ? 1 : (axis == 1 ? static_cast<std::size_t>(size[0])
                                                        : static_cast<std::size_t>(size[0]) * size[1]);
  const int n = size[axis];
  for (int k = 0; k < size[2]; ++k) {
    for (int j = 0; j < size[1]; ++j) {
      for (int i = 0; i < size[0]; ++i) {
        const int pos = axis == 0 ? i : (axis == 1 ? j : k);
        const std::size_t idx = static_cast<std::size_t>(i) +
                                static_cast<std::size_t>(size[0]) *
                                    (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
        const std::size_t base = idx - static_cast<std::size_t>(pos) * stride;
        double acc = 0.0;
        for (int t = -radius; t <= radius; ++t) {
          const int q = std::clamp(pos + t, 0, n - 1);
          acc += w[static_cast<std::size_t>(t + radius)] * in[base + static_cast<std::size_t>(q) * stride];
        }
        out[idx] = static_cast<float>(acc);
      }
    }
  }
}

}  // namespace

FloatVolume gaussianBlur(const FloatVolume& volume, double sigmaMm) {
  if (!(std::isfinite(sigmaMm) && sigmaMm >= 0.0)) throw ParameterError("blur sigma must be >= 0");
  FloatVolume out = volume;
  if (sigmaMm == 0.0 || volume.voxels.empty()) return out;
  std::vector<float> tmp(volume.voxels.size());
  for (int axis = 0; axis < 3; ++axis) {
    const double sigmaVoxels = sigmaMm / volume.geometry.spacing[axis];
    if (volume.geometry.size[axis] < 2 || sigmaVoxels < 1e-3) continue;
    blurAxis(out.voxels, tmp, volume.geometry.size, axis, kernel(sigmaVoxels));
    out.voxels.swap(tmp);
  }
  return out;
}

}  // namespace dsc
