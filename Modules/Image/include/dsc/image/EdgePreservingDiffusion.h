// Edge-preserving smoothing by nonlinear diffusion (Perona and Malik, 1990): noise is
// averaged away inside regions while steps between them diffuse little, so that layers
// one to three voxels thick keep their contrast (a Gaussian of one voxel takes half of
// it). The segmentation's first classification is made on its output.
#pragma once

#include <functional>

#include "dsc/image/Volume.h"

namespace dsc {

struct DiffusionParameters {
  // Explicit steps. The diffusion time is iterations * timeStep; 8 steps of 1/7 spread
  // noise like a Gaussian of 1.5 voxels in flat regions.
  int iterations = 8;
  // Per step, in units of the smallest spacing squared; stable below 1/6 (the 6-neighbour
  // explicit scheme).
  double timeStep = 1.0 / 7.0;
  // The edge scale K of the conductance g(d) = 1 / (1 + (d / K)^2), as a multiple of the
  // input's mean absolute difference between neighbours (per mm), which noise dominates
  // in noisy images: a difference of K diffuses at half the rate, steps much larger than
  // K hardly. Smaller values keep fainter steps and also more of the noise.
  double conductance = 1.0;
  // Called after each step (signs of life on a large volume); empty: not called.
  std::function<void()> afterStep;
};

// Throws ParameterError for iterations outside 0..1000, a time step outside (0, 1/6]
// or a conductance that is not positive and finite.
void checkDiffusionParameters(const DiffusionParameters& p);

// The diffused image, same geometry; iterations = 0 or a constant image returns a copy.
// Differences along an axis are divided by its spacing (mm). Deterministic for any
// thread count. O(#voxels * iterations).
FloatVolume edgePreservingDiffusion(const FloatVolume& volume, const DiffusionParameters& p = {});

}  // namespace dsc
