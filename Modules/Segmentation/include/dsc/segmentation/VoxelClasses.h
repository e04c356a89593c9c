// A first classification of the image, one class per voxel, with a summary per block of
// 4x4x4 voxels, so that "does this box hold one class only?" costs O(blocks), not
// O(voxels). The initial mesh asks it for every tetrahedron: uniform regions (most of
// a large volume) are then settled without sampling the image.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

class VoxelClasses {
 public:
  // classes: one per voxel, x fastest, values 0..254; the grid as ImageField's (voxel
  // (i, j, k) at (i sx, j sy, k sz)).
  VoxelClasses(const std::array<int, 3>& size, const std::array<double, 3>& spacing,
               std::vector<std::uint8_t> classes);

  // The class of every voxel that a trilinear sample at a point of [lo, hi] reads, when
  // they all agree; -1 otherwise. Exact for classifiers that commute with convex
  // combinations (thresholds on one image, the arg-max of several): then every sample in
  // the box has that class too.
  int uniformIn(const Vec3& lo, const Vec3& hi) const;
  // The class of the voxel nearest to x (clamped into the grid).
  int nearest(const Vec3& x) const;

 private:
  static constexpr int kBlock = 4;
  static constexpr std::uint8_t kMixed = 255;
  std::array<int, 3> size_, blocks_;
  std::array<double, 3> inv_;
  std::vector<std::uint8_t> classes_;
  std::vector<std::uint8_t> blockClass_;  // the block's class, or kMixed
};

}  // namespace dsc
