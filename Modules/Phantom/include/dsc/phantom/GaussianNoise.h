// Deterministic Gaussian noise: std::mt19937_64 with our own Box-Muller transform, so
// a seed gives bit-identical noise with every standard library (the output of
// std::normal_distribution is implementation-defined).
#pragma once

#include <cstdint>
#include <random>

#include "dsc/image/Volume.h"

namespace dsc {

class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  // A standard normal sample (mean 0, variance 1).
  double next();

 private:
  double uniformOpen();  // in (0, 1), 53 random bits
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

// v <- clamp(v + sqrt(variance) * z, 0, 1) for every voxel in storage order, as
// Matlab's imnoise(I, 'gaussian', 0, variance) does. variance >= 0 (ParameterError).
void addGaussianNoise(FloatVolume& volume, double variance, std::uint64_t seed);

}  // namespace dsc
