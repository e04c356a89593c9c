#include "dsc/image/PaddingMask.h"

#include <algorithm>
#include <limits>

namespace dsc {

PaddingMask detectPadding(const FloatVolume& volume, const PaddingParameters& p) {
  PaddingMask out;
  if (volume.voxels.empty()) return out;
  const auto [lo, hi] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
  const float minimum = *lo, maximum = *hi;
  if (!(maximum > minimum) || !(minimum < p.belowValue)) return out;
  long count = 0;
  float next = std::numeric_limits<float>::infinity();
  for (float v : volume.voxels) {
    if (v == minimum) ++count;
    else next = std::min(next, v);
  }
  const double share = static_cast<double>(count) / static_cast<double>(volume.voxels.size());
  if (share < p.minFraction || (next - minimum) < p.minGap * (maximum - minimum)) return out;
  out.found = true;
  out.value = minimum;
  out.nextValue = next;
  out.voxels = count;
  out.padded.resize(volume.voxels.size());
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) out.padded[i] = volume.voxels[i] == minimum ? 1 : 0;
  return out;
}

}  // namespace dsc
