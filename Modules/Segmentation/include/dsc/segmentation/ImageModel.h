// What an intensity image says about itself before the segmentation: its noise, the
// contrast between its phases, and whether the voxels between two phases hold a mix of
// both (partial volume, blur: a scanner's image) or one of them (a sharp image, as a
// label map with noise). The segmentation derives its image sampling and its default
// edge length from it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct ImageModelEstimate {
  // Pooled standard deviation of the voxels inside one class (all 6 neighbours agree).
  double noiseSigma = 0.0;
  // The smallest gap between the mean intensities of consecutive classes (0 with fewer
  // than two classes present).
  double minContrast = 0.0;
  // For the voxels whose two neighbours on each side along an axis are of classes a and b
  // (a != b; the voxel itself of a or b):
  // how far their values fall short of the spread a sharp image gives them (each is a
  // voxel of a or of b, so their values are drawn from the two classes' own values),
  // relative to the spread of a two-point mix: 0 for a sharp image; a box-filtered partial
  // volume gives about 1/3 (half of these voxels are the mixed ones), a blur of several
  // voxels more. Only voxels classed as a or b count (a third class between them is a thin
  // layer), and only pairs whose means are at least 2 noiseSigma apart and whose voxels
  // are not almost all of one class. NaN when fewer than 1000 voxels qualify (very noisy
  // or small images).
  double mixedness = std::numeric_limits<double>::quiet_NaN();
  std::int64_t transitionVoxels = 0;  // the voxel rows the mixedness is measured on
};

// `classes`: a first classification, one per voxel of `image` (0..classCount-1), e.g.
// thresholds on the image smoothed by one voxel. One pass over the voxels.
ImageModelEstimate estimateImageModel(const FloatVolume& image, const std::vector<std::uint8_t>& classes,
                                      int classCount);

}  // namespace dsc
