#include "dsc/image/ProbabilityMaps.h"

#include <cmath>

#include "dsc/Error.h"

namespace dsc {

ProbabilityMapSummary checkProbabilityMaps(const std::vector<const FloatVolume*>& maps, const ImageGeometry& geometry,
                                           const std::vector<std::string>& names) {
  const auto name = [&](std::size_t k) {
    return k < names.size() ? names[k] : "probability map " + std::to_string(k + 1);
  };
  if (maps.size() < 2) throw InputError("the probability model needs at least two maps, one per phase");
  ProbabilityMapSummary s;
  s.voxels = geometry.voxelCount();
  std::vector<float> sums(s.voxels, 0.0f);
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const FloatVolume& m = *maps[k];
    if (!sameGrid(m.geometry, geometry) || m.voxels.size() != s.voxels)
      throw InputError(name(k) + ": probability map does not share the input's geometry");
    for (std::size_t i = 0; i < s.voxels; ++i) {
      const float x = m.voxels[i];
      if (!(x >= 0.0f && x <= 1.0f)) throw InputError(name(k) + ": probability values must lie in [0, 1]");
      sums[i] += x;
    }
  }
  double total = 0.0;
  for (const float v : sums) {
    total += v;
    s.voxelsOffOne += std::abs(v - 1.0f) > 0.05f ? 1 : 0;
  }
  if (!(total > 0.0)) throw InputError(name(0) + ": the probability maps are zero everywhere");
  s.meanSum = total / static_cast<double>(s.voxels);
  return s;
}

}  // namespace dsc
