#include "dsc/image/IntensityHistogram.h"

#include <cmath>

#include "dsc/Error.h"

namespace dsc {

IntensityHistogram computeHistogram(const FloatVolume& volume, int bins, double low, double high) {
  if (bins < 2) throw ParameterError("a histogram needs at least 2 bins");
  if (!(low < high)) throw ParameterError("histogram range must satisfy low < high");
  IntensityHistogram h;
  h.low = low;
  h.high = high;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  const double scale = bins / (high - low);
  for (const float v : volume.voxels) {
    const double x = (static_cast<double>(v) - low) * scale;
    int b = x <= 0.0 ? 0 : (x >= bins ? bins - 1 : static_cast<int>(std::floor(x)));
    ++h.counts[static_cast<std::size_t>(b)];
  }
  return h;
}

}  // namespace dsc
