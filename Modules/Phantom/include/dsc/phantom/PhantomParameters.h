// Settings of a synthetic phantom volume (the paper's Table 1 test images).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

// What the phantom holds.
enum class PhantomLayout {
  Shapes,     // seven shapes with junction lines, N phases (DefaultPhantom.h)
  Electrode,  // packed particles coated by a thin bright network in pores (ElectrodePhantom.h)
  Laminate,   // plies of fibres at 0, 45, 90, -45 degrees and resin, 5 phases (LaminatePhantom.h)
  Layers,     // tilted layers 1-3 voxels thick between two other phases, 3 phases (LayersPhantom.h)
};

struct PhantomParameters {
  PhantomLayout layout = PhantomLayout::Shapes;
  std::array<int, 3> size{100, 100, 100};          // voxels, each >= 8
  std::array<double, 3> spacing{1.0, 1.0, 1.0};    // mm, > 0
  std::array<double, 3> origin{0.0, 0.0, 0.0};     // LPS mm of voxel (0,0,0)'s centre
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, orthonormal
  int phases = 3;                   // N, 2..8 (the electrode: 3); label k = k-th darkest phase
  // N strictly increasing values in [0,1]; empty: k/(N-1), for the electrode 0.15/0.55/0.85.
  // The laminate: two values, resin and fibre (default 0.3/0.7).
  std::vector<double> intensities;
  double blurSigma = 0.0;           // mm, standard deviation of a Gaussian point spread; 0 = none;
                                    // at most kMaxGaussianScaleVoxels voxel lengths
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
