// Edge-preserving smoothing by curvature-driven anisotropic diffusion (ITK), followed by
// multi-level Otsu. ITK stays inside the .cxx so that this header is ITK-free.
#pragma once

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// Runs itk::CurvatureAnisotropicDiffusionImageFilter (modified curvature diffusion,
// Whitaker and Xue) on `image` in its physical geometry.
//   image        non-empty and finite (InputError)
//   iterations   >= 0 (ParameterError); 0 returns a copy
//   conductance  > 0 and finite (ParameterError); ITK's conductance parameter, a
//                dimensionless factor on the image's mean squared gradient magnitude:
//                smaller values preserve weaker edges
// The time step is 0.0625 * (smallest spacing in mm), the largest ITK deems stable in
// 3-D (spacing / 2^(D+1)), so that no ITK warning is printed. O(#voxels * iterations).
FloatVolume curvatureDiffusion(const FloatVolume& image, int iterations, double conductance);

// curvatureDiffusion, then otsuLabels (OtsuLabels.h); same parameters, plus
//   phases  number of classes N in [2, 255] (ParameterError)
// Returns labels 0..N-1 (0 = darkest) with image's geometry. Conductance 1 (ITK's own
// default) was the most robust of {0.5, 1, 2, 3} over 3 and 5 phases at 10 iterations on
// the default phantom; larger values smooth more but can tip 5-phase Otsu thresholds into
// the dominant background class (Documentation/VoxelBaselines.md).
LabelVolume curvatureDiffusionOtsuLabels(const FloatVolume& image, int phases, int iterations = 10,
                                         double conductance = 1.0);

}  // namespace dsc::baselines
