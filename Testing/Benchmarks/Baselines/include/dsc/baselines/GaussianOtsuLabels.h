// Gaussian smoothing followed by multi-level Otsu: the textbook denoise-then-threshold
// voxel pipeline.
#pragma once

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// Smooths `image` with a Gaussian of standard deviation sigmaVoxels along every index
// axis (the same number of voxels on each axis whatever the spacing; dsc::gaussianBlur,
// truncated at 3 sigma, edge voxels replicated), then labels the result with
// otsuLabels (OtsuLabels.h).
//   image        intensities in [0,1], non-empty and finite (InputError)
//   phases       number of classes N in [2, 255] (ParameterError)
//   sigmaVoxels  >= 0 and finite (ParameterError); 0 means plain Otsu
// Returns labels 0..N-1 (0 = darkest) with image's geometry.
// O(#voxels * sigmaVoxels) for the blur.
LabelVolume gaussianOtsuLabels(const FloatVolume& image, int phases, double sigmaVoxels = 1.0);

}  // namespace dsc::baselines
