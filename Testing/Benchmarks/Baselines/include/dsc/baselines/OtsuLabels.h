// Multi-level Otsu labelling of voxels: the simplest baseline the DSC segmentation is
// measured against, and the first stage of the other voxel baselines.
#pragma once

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// Labels every voxel by the multi-level Otsu thresholds t of a 256-bin histogram of
// [0,1] (dsc::otsuThresholds): label k when t[k-1] < v <= t[k], so label 0 is the
// darkest class, the convention of the phantoms' ground truth.
//   image   intensities rescaled to [0,1] (values outside fall into the end bins);
//           non-empty and finite (InputError otherwise)
//   phases  number of classes N in [2, 255] (ParameterError otherwise); labels 0..N-1
// Returns a volume with image's geometry. A class may come out empty when the histogram
// has fewer than N populated bins. O(#voxels * N) plus the threshold search.
LabelVolume otsuLabels(const FloatVolume& image, int phases);

}  // namespace dsc::baselines
