// Intensity statistics of a volume, and the finiteness check every input goes through.
#pragma once

#include <cstddef>
#include <string>

#include "dsc/image/Volume.h"

namespace dsc {

struct VolumeStatistics {
  double minimum = 0.0;            // over finite voxels
  double maximum = 0.0;            // over finite voxels
  double mean = 0.0;               // over finite voxels
  std::size_t nonFiniteCount = 0;  // NaN or +-infinity voxels
  std::size_t firstNonFinite = 0;  // linear index of the first one (valid if count > 0)
};

// One pass over the voxels, on all threads. An empty volume gives all zeros. O(#voxels).
VolumeStatistics computeStatistics(const FloatVolume& volume);

// Throws InputError("<what>: ...") if the volume is empty, or if any voxel is NaN or
// infinite (the message gives the count, `nonFinite` as the reason, and the first voxel's
// index).
void requireFiniteNonEmpty(const FloatVolume& volume, const std::string& what,
                           const std::string& nonFinite = "NaN or infinite");

}  // namespace dsc
