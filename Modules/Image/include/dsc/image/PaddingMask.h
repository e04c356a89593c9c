// The padding of a CT: the constant written outside the reconstruction circle (DICOM's
// PixelPaddingValue, commonly -2000 or -3024 HU, or any value far below air). It is not
// a phase: left in, it takes a class of its own or drags a threshold. It shows as the
// image's minimum, below any Hounsfield unit a material can have (air is -1000), held by
// many voxels and standing apart from every other value. The HU bound keeps the darkest
// phase of a noise-free image (a constant standing apart too) from being taken for it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct PaddingParameters {
  // What the file declares (DICOM's PixelPaddingValue, with PixelPaddingRangeLimit a
  // range), in the volume's units: the voxels within [lo, hi] are the padding, whatever
  // their value. Where none holds it, the padding is looked for as below.
  std::optional<std::array<double, 2>> declared;
  double belowValue = -1024.0;  // the minimum is padding only when it lies below this,
  double minFraction = 0.005;   // this share of voxels holds it
  double minGap = 0.05;         // and the next value lies this fraction of the range above it
};

struct PaddingMask {
  bool found = false;
  bool declared = false;             // found from PaddingParameters::declared
  double value = 0.0;                // the padding value (declared: the lowest), volume units
  double nextValue = 0.0;            // the lowest value that is not padding
  long voxels = 0;                   // how many voxels hold it
  std::vector<std::uint8_t> padded;  // found: one byte per voxel, 1 = padding; else empty
};

// O(#voxels). A constant image has no padding.
PaddingMask detectPadding(const FloatVolume& volume, const PaddingParameters& p = {});

// A copy of the volume with its padding raised to the lowest value that is not padding:
// the image a rescaling window is taken on, so that the padding does not stretch it.
// The volume itself where nothing was found.
FloatVolume withPaddingRaised(const FloatVolume& volume, const PaddingMask& mask);

}  // namespace dsc
