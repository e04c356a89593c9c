#include "dsc/segmentation/VoxelClasses.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dsc/Error.h"
#include "dsc/segmentation/ImageField.h"

namespace dsc {

VoxelClasses::VoxelClasses(const std::array<int, 3>& size, const std::array<double, 3>& spacing,
                           std::vector<std::uint8_t> classes)
    : size_(size), classes_(std::move(classes)) {
  const std::size_t n = static_cast<std::size_t>(size[0]) * size[1] * size[2];
  if (classes_.size() != n) throw InternalError("VoxelClasses: one class per voxel expected");
  for (int a = 0; a < 3; ++a) {
    inv_[a] = 1.0 / spacing[a];
    blocks_[a] = (size[a] + kBlock - 1) / kBlock;
  }
  blockClass_.assign(static_cast<std::size_t>(blocks_[0]) * blocks_[1] * blocks_[2], kMixed);
  std::vector<std::uint8_t> seen(blockClass_.size(), 0);
  std::size_t i = 0;
  for (int z = 0; z < size[2]; ++z)
    for (int y = 0; y < size[1]; ++y) {
      const std::size_t row = (static_cast<std::size_t>(z / kBlock) * blocks_[1] + y / kBlock) * blocks_[0];
      for (int x = 0; x < size[0]; ++x, ++i) {
        const std::size_t b = row + x / kBlock;
        const std::uint8_t k = classes_[i];
        if (!seen[b]) {
          seen[b] = 1;
          blockClass_[b] = k;
        } else if (blockClass_[b] != k) {
          blockClass_[b] = kMixed;
        }
      }
    }
}

int VoxelClasses::uniformIn(const Vec3& lo, const Vec3& hi) const {
  // Voxel range read by trilinear samples in the box: floor of the clamped coordinate
  // and the next voxel (as ImageField::sample).
  int v0[3], v1[3];
  for (int a = 0; a < 3; ++a) {
    const double top = static_cast<double>(size_[a] - 1);
    v0[a] = static_cast<int>(std::floor(std::clamp(lo[a] * inv_[a], 0.0, top)));
    v1[a] = std::min(static_cast<int>(std::floor(std::clamp(hi[a] * inv_[a], 0.0, top))) + 1, size_[a] - 1);
  }
  int found = -1;
  for (int bz = v0[2] / kBlock; bz <= v1[2] / kBlock; ++bz)
    for (int by = v0[1] / kBlock; by <= v1[1] / kBlock; ++by)
      for (int bx = v0[0] / kBlock; bx <= v1[0] / kBlock; ++bx) {
        const std::uint8_t k =
            blockClass_[(static_cast<std::size_t>(bz) * blocks_[1] + by) * blocks_[0] + bx];
        if (k == kMixed || (found >= 0 && k != found)) return -1;
        found = k;
      }
  return found;
}

int VoxelClasses::nearest(const Vec3& x) const { return classes_[nearestVoxelIndex(size_, inv_, x)]; }

}  // namespace dsc
