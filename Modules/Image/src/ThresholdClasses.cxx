#include "dsc/image/ThresholdClasses.h"

#include "dsc/Parallel.h"

namespace dsc {

void thresholdClasses(const FloatVolume& image, const std::vector<double>& thresholds,
                      std::vector<std::uint8_t>& classes) {
  classes.resize(image.voxels.size());
  parallelFor(classes.size(), 1 << 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      classes[i] = static_cast<std::uint8_t>(thresholdClass(thresholds, image.voxels[i]));
  });
}

}  // namespace dsc
