#include "dsc/phantom/GaussianNoise.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"

namespace dsc {

double GaussianSource::uniformOpen() {
  // (k + 0.5) / 2^53 for a 53-bit integer k: never 0, never 1.
  const std::uint64_t k = engine_() >> 11;
  return (static_cast<double>(k) + 0.5) * (1.0 / 9007199254740992.0);
}

double GaussianSource::next() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  constexpr double kTwoPi = 6.28318530717958647692;
  const double u1 = uniformOpen();
  const double u2 = uniformOpen();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  hasSpare_ = true;
  return r * std::cos(kTwoPi * u2);
}

void addGaussianNoise(FloatVolume& volume, double variance, std::uint64_t seed) {
  if (!(std::isfinite(variance) && variance >= 0.0)) throw ParameterError("noise variance must be >= 0");
  if (variance == 0.0) return;
  const double sigma = std::sqrt(variance);
  GaussianSource source(seed);
  for (float& v : volume.voxels) {
    v = static_cast<float>(std::clamp(static_cast<double>(v) + sigma * source.next(), 0.0, 1.0));
  }
}

}  // namespace dsc
