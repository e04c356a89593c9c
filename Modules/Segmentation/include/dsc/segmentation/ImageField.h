// A scalar image in the engine's frame: voxel (i, j, k) sits at (i sx, j sy, k sz) (the
// spacing applied, the direction and origin not), so the image box is
// [-s/2, (n - 1/2) s] per axis. Sampling is trilinear (or the nearest voxel's value: for
// sharp images, see ImageModel.h, and for the smoothed image the first mesh is labelled
// from) with clamping at the border.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "dsc/image/Volume.h"
#include "dsc/mesh/Complex.h"

namespace dsc {

// The voxel of a grid of `size` voxels (1 / spacing: `inverseSpacing`) nearest to the
// engine point p, clamped into the grid, as a linear index (x fastest).
inline std::size_t nearestVoxelIndex(const std::array<int, 3>& size, const std::array<double, 3>& inverseSpacing,
                                     const Vec3& p) {
  std::size_t linear = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    const double x = std::clamp(p[a] * inverseSpacing[a], 0.0, static_cast<double>(size[a] - 1));
    linear += stride * static_cast<std::size_t>(x + 0.5);
    stride *= static_cast<std::size_t>(size[a]);
  }
  return linear;
}

class ImageField {
 public:
  enum class Interpolation { Linear, Nearest };

  ImageField() = default;
  explicit ImageField(const FloatVolume& v, Interpolation interpolation = Interpolation::Linear)
      : size_(v.geometry.size), spacing_(v.geometry.spacing), data_(v.voxels), interpolation_(interpolation) {
    for (int a = 0; a < 3; ++a) inv_[a] = 1.0 / spacing_[a];
  }
  // Takes the voxels over instead of copying them.
  explicit ImageField(FloatVolume&& v, Interpolation interpolation = Interpolation::Linear)
      : size_(v.geometry.size), spacing_(v.geometry.spacing), data_(std::move(v.voxels)),
        interpolation_(interpolation) {
    for (int a = 0; a < 3; ++a) inv_[a] = 1.0 / spacing_[a];
  }

  const std::array<int, 3>& size() const { return size_; }
  const std::array<double, 3>& spacing() const { return spacing_; }
  float voxel(std::size_t linear) const { return data_[linear]; }
  const std::vector<float>& voxels() const { return data_; }
  double voxelVolume() const { return spacing_[0] * spacing_[1] * spacing_[2]; }

  // The box the complex must cover.
  Box box() const {
    Box b;
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = -0.5 * spacing_[a];
      b.hi[a] = (size_[a] - 0.5) * spacing_[a];
    }
    return b;
  }

  // The voxel nearest to p (clamped to the grid), as a linear index.
  std::size_t nearestVoxel(const Vec3& p) const { return nearestVoxelIndex(size_, inv_, p); }

  // The image at engine point p. O(1).
  double sample(const Vec3& p) const {
    if (interpolation_ == Interpolation::Nearest) return data_[nearestVoxel(p)];
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
      const double x = std::clamp(p[a] * inv_[a], 0.0, static_cast<double>(size_[a] - 1));
      i0[a] = std::min(static_cast<int>(x), std::max(size_[a] - 2, 0));
      f[a] = x - i0[a];
    }
    const std::size_t sx = 1, sy = static_cast<std::size_t>(size_[0]),
                      sz = sy * static_cast<std::size_t>(size_[1]);
    const std::size_t base = i0[0] + sy * i0[1] + sz * i0[2];
    const std::size_t dx = size_[0] > 1 ? sx : 0, dy = size_[1] > 1 ? sy : 0,
                      dz = size_[2] > 1 ? sz : 0;
    auto at = [&](std::size_t o) { return static_cast<double>(data_[base + o]); };
    const double c00 = at(0) * (1 - f[0]) + at(dx) * f[0];
    const double c10 = at(dy) * (1 - f[0]) + at(dy + dx) * f[0];
    const double c01 = at(dz) * (1 - f[0]) + at(dz + dx) * f[0];
    const double c11 = at(dz + dy) * (1 - f[0]) + at(dz + dy + dx) * f[0];
    return (c00 * (1 - f[1]) + c10 * f[1]) * (1 - f[2]) + (c01 * (1 - f[1]) + c11 * f[1]) * f[2];
  }

 private:
  friend class DataTerm;  // the blur model rewrites its image's values (DataTerm.h)
  std::array<int, 3> size_{0, 0, 0};
  std::array<double, 3> spacing_{1, 1, 1};
  std::array<double, 3> inv_{1, 1, 1};
  std::vector<float> data_;
  Interpolation interpolation_ = Interpolation::Linear;
};

}  // namespace dsc
