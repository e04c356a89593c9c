// The label of every voxel centre from the complex, by casting one ray along z through
// each column of voxel centres against the interface triangles (the idea of the paper's
// "sum table"): O(columns x nz + interface crossings), no point location. Used every
// iteration for the exact phase means (Eq. 3) and the data energy, and for the label
// map output.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

struct VoxelGrid {
  std::array<int, 3> size{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};  // voxel (i, j, k) at (i sx, j sy, k sz)
};

// A run of voxels of one label along a column: voxels (column, k) for k0 <= k < k1,
// column = i + nx * j.
struct VoxelRun {
  std::int32_t column;
  std::int32_t k0, k1;
  std::uint8_t label;
};

struct VoxelLabelling {
  std::vector<std::uint8_t> labels;  // x fastest, like the image (when filled)
  std::vector<VoxelRun> runs;        // every column as runs of one label, column order
  long inconsistentCrossings = 0;    // ray events whose "below" label disagreed (ties)
};

// Labels of all voxel centres, as runs and, with fillVoxels, voxel by voxel (O(voxels);
// the runs alone cost O(columns + crossings)). Preconditions: labels < 256, the complex
// covers the grid's box [-s/2, (n - 1/2) s].
void labelVoxels(const Complex& c, const VoxelGrid& grid, VoxelLabelling& out,
                 bool fillVoxels = true);

}  // namespace dsc
