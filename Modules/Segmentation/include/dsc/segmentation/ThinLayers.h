// The voxels of a first classification that lie in a layer too thin for the mesh's
// edge: a run of one class, at most maxThickness voxels long along an axis, between
// voxels of other classes at both ends, with at least three of its four neighbours
// across that axis in such runs of its class too (a sheet, not an isolated speck of noise
// or the tapering tip of a wedge at a junction line). The initial mesh is refined to a
// finer edge around them, so that a coating or a membrane one or two voxels thick is in
// the first mesh at all; elsewhere the edge stays as the image model chose it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Geometry.h"

namespace dsc {

class ThinLayers {
 public:
  ThinLayers() = default;  // none
  // classes: one per voxel, x fastest (as VoxelClasses); 255 = no class (never thin, and
  // never bounds a layer). O(voxels), on all threads.
  ThinLayers(const std::array<int, 3>& size, const std::array<double, 3>& spacing,
             const std::vector<std::uint8_t>& classes, int maxThickness);

  // Whether any thin voxel's centre lies in [lo, hi] (engine coordinates, as
  // ImageField's grid; a box beyond the grid is clamped onto its border voxels).
  // O(blocks + voxels of the flagged blocks in the box).
  bool anyIn(const Vec3& lo, const Vec3& hi) const;
  long count() const { return count_; }
  bool empty() const { return count_ == 0; }

 private:
  static constexpr int kBlock = 4;
  std::array<int, 3> size_{}, blocks_{};
  std::array<double, 3> inv_{};
  std::vector<std::uint8_t> thin_;       // per voxel, 0 or 1
  std::vector<std::uint8_t> blockThin_;  // per block of kBlock^3 voxels: any thin voxel
  long count_ = 0;
};

}  // namespace dsc
