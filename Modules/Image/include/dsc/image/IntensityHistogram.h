// A fixed-range histogram of voxel intensities with equal-width bins.
#pragma once

#include <cstdint>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct IntensityHistogram {
  double low = 0.0;                   // lower edge of bin 0
  double high = 1.0;                  // upper edge of the last bin
  std::vector<std::uint64_t> counts;  // counts[b] = voxels in [low + b*w, low + (b+1)*w)

  int binCount() const { return static_cast<int>(counts.size()); }
  double binWidth() const { return (high - low) / static_cast<double>(counts.size()); }
  double binCentre(int b) const { return low + (b + 0.5) * binWidth(); }
  double binUpperEdge(int b) const { return low + (b + 1) * binWidth(); }
};

// Bins [low, high] into `bins` equal bins; values <= low go to bin 0, values >= high
// to the last bin (high itself belongs to the last bin). Throws ParameterError if
// bins < 2 or !(low < high). O(#voxels).
IntensityHistogram computeHistogram(const FloatVolume& volume, int bins, double low = 0.0, double high = 1.0);

}  // namespace dsc
