// Classes from increasing thresholds: value v is in class k when t[k-1] < v <= t[k]
// (class 0 below the first threshold, the last class above the last), the convention of
// the thresholds of OtsuThresholds.h and MixtureThresholds.h.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

inline int thresholdClass(const std::vector<double>& thresholds, double value) {
  return static_cast<int>(std::upper_bound(thresholds.begin(), thresholds.end(), value) - thresholds.begin());
}

// The class of every voxel, into `classes` (resized), in parallel. At most 255
// thresholds.
void thresholdClasses(const FloatVolume& image, const std::vector<double>& thresholds,
                      std::vector<std::uint8_t>& classes);

}  // namespace dsc
