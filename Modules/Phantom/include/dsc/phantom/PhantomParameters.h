// Settings of a synthetic phantom volume (the paper's Table 1 test images).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct PhantomParameters {
  std::array<int, 3> size{100, 100, 100};          // voxels, each >= 8
  std::array<double, 3> spacing{1.0, 1.0, 1.0};    // mm, > 0
  std::array<double, 3> origin{0.0, 0.0, 0.0};     // LPS mm of voxel (0,0,0)'s centre
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, orthonormal
  int phases = 3;                   // N, 2..8; label k = k-th darkest phase
  std::vector<double> intensities;  // N strictly increasing values in [0,1]; empty: k/(N-1)
  double blurSigma = 0.0;           // mm, standard deviation of a Gaussian point spread; 0 = none
  double noiseVariance = 0.0;       // variance of additive Gaussian noise (then clipped to [0,1])
  std::uint64_t seed = 1;           // noise seed; the same seed gives the same volume everywhere
  int supersampling = 1;            // s >= 1: intensity = mean over s^3 sub-voxel samples
};

// Throws ParameterError naming the first invalid field.
void validate(const PhantomParameters& parameters);

// The phase intensities in use (the explicit list, or k/(N-1)).
std::vector<double> phaseIntensities(const PhantomParameters& parameters);

// Geometry of the volumes the parameters describe.
ImageGeometry phantomGeometry(const PhantomParameters& parameters);

}  // namespace dsc
