#include "dsc/image/PaddingMask.h"

#include <algorithm>
#include <limits>

namespace dsc {

namespace {

PaddingMask declaredPadding(const FloatVolume& volume, double lo, double hi) {
  PaddingMask out;
  long count = 0;
  double lowest = std::numeric_limits<double>::infinity();
  double next = std::numeric_limits<double>::infinity();
  for (float v : volume.voxels) {
    if (v >= lo && v <= hi) {
      ++count;
      lowest = std::min(lowest, static_cast<double>(v));
    } else {
      next = std::min(next, static_cast<double>(v));
    }
  }
  if (count == 0 || count == static_cast<long>(volume.voxels.size())) return out;  // none, or nothing else
  out.found = out.declared = true;
  out.value = lowest;
  out.nextValue = next;
  out.voxels = count;
  out.padded.resize(volume.voxels.size());
  for (std::size_t i = 0; i < volume.voxels.size(); ++i)
    out.padded[i] = volume.voxels[i] >= lo && volume.voxels[i] <= hi ? 1 : 0;
  return out;
}

}  // namespace

PaddingMask detectPadding(const FloatVolume& volume, const PaddingParameters& p) {
  PaddingMask out;
  if (volume.voxels.empty()) return out;
  if (p.declared) {
    const double lo = std::min((*p.declared)[0], (*p.declared)[1]);
    const double hi = std::max((*p.declared)[0], (*p.declared)[1]);
    PaddingMask declared = declaredPadding(volume, lo, hi);
    if (declared.found) return declared;
  }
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

FloatVolume withPaddingRaised(const FloatVolume& volume, const PaddingMask& mask) {
  FloatVolume out = volume;
  if (!mask.found) return out;
  for (std::size_t i = 0; i < out.voxels.size(); ++i)
    if (mask.padded[i]) out.voxels[i] = static_cast<float>(mask.nextValue);
  return out;
}

}  // namespace dsc
