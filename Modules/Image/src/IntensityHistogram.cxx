#include "dsc/image/IntensityHistogram.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"

namespace dsc {

IntensityHistogram computeHistogram(const FloatVolume& volume, int bins, double low, double high) {
  if (bins < 2) throw ParameterError("a histogram needs at least 2 bins");
  if (!(low < high)) throw ParameterError("histogram range must satisfy low < high");
  IntensityHistogram h;
  h.low = low;
  h.high = high;
  const std::size_t nb = static_cast<std::size_t>(bins);
  h.counts.assign(nb, 0);
  const double scale = bins / (high - low);
  // Counts per chunk on all threads (at most 64 chunks), added up after: exact.
  const std::size_t n = volume.voxels.size();
  const std::size_t grain = std::max<std::size_t>(std::size_t{1} << 20, (n + 63) / 64);
  const std::vector<std::vector<std::uint64_t>> partial =
      resultsInChunks<std::vector<std::uint64_t>>(n, grain, [&](std::size_t begin, std::size_t end) {
        std::vector<std::uint64_t> counts(nb, 0);
        for (std::size_t i = begin; i < end; ++i) {
          const double x = (static_cast<double>(volume.voxels[i]) - low) * scale;
          const int b = x <= 0.0 ? 0 : (x >= bins ? bins - 1 : static_cast<int>(std::floor(x)));
          ++counts[static_cast<std::size_t>(b)];
        }
        return counts;
      });
  for (const std::vector<std::uint64_t>& counts : partial)
    for (std::size_t b = 0; b < nb; ++b) h.counts[b] += counts[b];
  return h;
}

}  // namespace dsc
