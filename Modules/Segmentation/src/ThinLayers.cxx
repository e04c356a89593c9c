#include "dsc/segmentation/ThinLayers.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "AxisRuns.h"

namespace dsc {

namespace {

constexpr std::uint8_t kNoClass = 255;
// Neighbours across the thin axis, in the layer too: a sheet's voxels have four, its
// rim's and a strand's fewer, a speck of noise or the tip of a wedge at a junction line
// at most two.
constexpr int kAcross = 3;

}  // namespace

ThinLayers::ThinLayers(const std::array<int, 3>& size, const std::array<double, 3>& spacing,
                       const std::vector<std::uint8_t>& classes, int maxThickness)
    : size_(size) {
  const std::size_t nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]);
  const std::size_t nz = static_cast<std::size_t>(size[2]);
  if (classes.size() != nx * ny * nz) throw InternalError("ThinLayers: one class per voxel expected");
  if (maxThickness < 1) throw InternalError("ThinLayers: the thickness must be at least one voxel");
  for (int a = 0; a < 3; ++a) {
    inv_[a] = 1.0 / spacing[a];
    blocks_[a] = (size[a] + kBlock - 1) / kBlock;
  }
  const std::size_t stride[3] = {1, nx, nx * ny};
  // Bit a of candidate[v]: v's run along axis a is short and bounded by other classes.
  std::vector<std::uint8_t> candidate(classes.size(), 0);
  for (int a = 0; a < 3; ++a) {
    const std::size_t n = static_cast<std::size_t>(size[a]);
    const std::size_t lines = classes.size() / n;
    // Each line along the axis is one task and writes its own voxels.
    parallelFor(lines, 1024, [&](std::size_t begin, std::size_t end) {
      for (std::size_t line = begin; line < end; ++line)
        detail::forEachRunOnLine(
            size, a, line, [&](std::size_t v) { return classes[v]; },
            [&](std::size_t k, std::size_t e, const auto& at) {
              const bool bounded = k > 0 && e < n && classes[at(k - 1)] != kNoClass && classes[at(e)] != kNoClass;
              if (classes[at(k)] != kNoClass && bounded && e - k <= static_cast<std::size_t>(maxThickness))
                for (std::size_t r = k; r < e; ++r) candidate[at(r)] |= static_cast<std::uint8_t>(1u << a);
            });
    });
  }
  // A voxel is thin when kAcross of its neighbours across an axis are candidates along
  // it too, of its class. One z-row of kBlock^3 blocks per task, so that each task
  // writes its own voxels and blocks of the summary.
  thin_.assign(classes.size(), 0);
  blockThin_.assign(static_cast<std::size_t>(blocks_[0]) * blocks_[1] * blocks_[2], 0);
  std::vector<long> counts(static_cast<std::size_t>(blocks_[2]), 0);
  parallelFor(counts.size(), 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t bz = b0; bz < b1; ++bz)
      for (std::size_t z = bz * kBlock; z < std::min(nz, bz * kBlock + kBlock); ++z)
        for (std::size_t y = 0; y < ny; ++y)
          for (std::size_t x = 0; x < nx; ++x) {
            const std::size_t v = x + nx * (y + ny * z);
            if (!candidate[v]) continue;
            const std::size_t at[3] = {x, y, z};
            for (int a = 0; a < 3 && !thin_[v]; ++a) {
              if (!(candidate[v] & (1u << a))) continue;
              int same = 0;
              for (int q = 1; q <= 2; ++q) {
                const int across = (a + q) % 3;
                const std::size_t s = stride[across];
                if (at[across] > 0 && classes[v - s] == classes[v] && (candidate[v - s] & (1u << a))) ++same;
                if (at[across] + 1 < static_cast<std::size_t>(size[across]) && classes[v + s] == classes[v] &&
                    (candidate[v + s] & (1u << a)))
                  ++same;
              }
              if (same >= kAcross) thin_[v] = 1;
            }
            if (!thin_[v]) continue;
            ++counts[bz];
            blockThin_[(bz * blocks_[1] + y / kBlock) * blocks_[0] + x / kBlock] = 1;
          }
  });
  for (const long n : counts) count_ += n;
}

bool ThinLayers::anyIn(const Vec3& lo, const Vec3& hi) const {
  if (count_ == 0) return false;
  int v0[3], v1[3];
  for (int a = 0; a < 3; ++a) {
    const double top = static_cast<double>(size_[a] - 1);
    v0[a] = static_cast<int>(std::ceil(std::clamp(lo[a] * inv_[a], 0.0, top)));
    v1[a] = static_cast<int>(std::floor(std::clamp(hi[a] * inv_[a], 0.0, top)));
    if (v1[a] < v0[a]) return false;
  }
  for (int bz = v0[2] / kBlock; bz <= v1[2] / kBlock; ++bz)
    for (int by = v0[1] / kBlock; by <= v1[1] / kBlock; ++by)
      for (int bx = v0[0] / kBlock; bx <= v1[0] / kBlock; ++bx) {
        if (!blockThin_[(static_cast<std::size_t>(bz) * blocks_[1] + by) * blocks_[0] + bx]) continue;
        const int z1 = std::min(v1[2], bz * kBlock + kBlock - 1), y1 = std::min(v1[1], by * kBlock + kBlock - 1);
        const int x1 = std::min(v1[0], bx * kBlock + kBlock - 1);
        for (int z = std::max(v0[2], bz * kBlock); z <= z1; ++z)
          for (int y = std::max(v0[1], by * kBlock); y <= y1; ++y)
            for (int x = std::max(v0[0], bx * kBlock); x <= x1; ++x)
              if (thin_[static_cast<std::size_t>(x) +
                        static_cast<std::size_t>(size_[0]) * (y + static_cast<std::size_t>(size_[1]) * z)])
                return true;
      }
  return false;
}

}  // namespace dsc
