// The accuracy figure of the segmentation benchmarks.
#pragma once

#include <cstdint>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc::bench {

// Percent of voxels whose label equals the truth's.
inline double percentCorrect(const std::vector<std::uint8_t>& labels, const LabelVolume& truth) {
  long ok = 0;
  for (std::size_t v = 0; v < labels.size(); ++v) ok += labels[v] == truth.voxels[v];
  return 100.0 * static_cast<double>(ok) / static_cast<double>(labels.size());
}

}  // namespace dsc::bench
