#include "dsc/image/IntensityRescale.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dsc/Error.h"
#include "dsc/HugePages.h"
#include "dsc/Parallel.h"
#include "dsc/image/VolumeStatistics.h"

namespace dsc {
namespace {

// Linear interpolation between order statistics: position p/100 * (n-1).
double percentile(std::vector<float>& values, double percent) {
  const double pos = percent / 100.0 * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(below);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(below), values.end());
  const double lo = values[below];
  if (frac == 0.0 || below + 1 >= values.size()) return lo;
  // The next order statistic is the minimum of the part above `below`.
  const double hi = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(below) + 1, values.end());
  return lo + frac * (hi - lo);
}

}  // namespace

IntensityWindow rescaleWindow(const FloatVolume& volume, const RescaleSettings& settings) {
  if (volume.voxels.empty()) throw InputError("cannot rescale an empty image");
  IntensityWindow w;
  switch (settings.method) {
    case RescaleMethod::MinMax: {
      const VolumeStatistics s = computeStatistics(volume);
      w = {s.minimum, s.maximum};
      break;
    }
    case RescaleMethod::Percentile: {
      const double lo = settings.lowPercentile, hi = settings.highPercentile;
      if (!(lo >= 0.0 && lo < hi && hi <= 100.0)) {
        std::ostringstream msg;
        msg << "percentiles must satisfy 0 <= low < high <= 100 (got " << lo << "," << hi << ")";
        throw ParameterError(msg.str());
      }
      std::vector<float> copy = volume.voxels;
      w.low = percentile(copy, lo);
      w.high = percentile(copy, hi);
      break;
    }
    case RescaleMethod::Window: {
      if (!(std::isfinite(settings.windowLow) && std::isfinite(settings.windowHigh) &&
            settings.windowLow < settings.windowHigh)) {
        std::ostringstream msg;
        msg << "window must satisfy low < high (got " << settings.windowLow << "," << settings.windowHigh << ")";
        throw ParameterError(msg.str());
      }
      w = {settings.windowLow, settings.windowHigh};
      break;
    }
  }
  if (!(w.high > w.low)) {
    std::ostringstream msg;
    msg << "intensity window is empty (" << w.low << " to " << w.high
        << "): the image has no contrast to segment";
    throw InputError(msg.str());
  }
  return w;
}

FloatVolume applyWindow(const FloatVolume& volume, const IntensityWindow& window) {
  FloatVolume out;
  out.geometry = volume.geometry;
  resizeOnHugePages(out.voxels, volume.voxels.size());
  const double scale = 1.0 / (window.high - window.low);
  parallelFor(volume.voxels.size(), std::size_t{1} << 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      const double v = (static_cast<double>(volume.voxels[n]) - window.low) * scale;
      out.voxels[n] = static_cast<float>(std::clamp(v, 0.0, 1.0));
    }
  });
  return out;
}

FloatVolume rescaleIntensity(const FloatVolume& volume, const RescaleSettings& settings) {
  return applyWindow(volume, rescaleWindow(volume, settings));
}

RescaleMethod parseRescaleMethod(const std::string& name) {
  if (name == "minmax") return RescaleMethod::MinMax;
  if (name == "percentile") return RescaleMethod::Percentile;
  if (name == "window") return RescaleMethod::Window;
  throw ParameterError("unknown rescale method '" + name + "' (use minmax, percentile or window)");
}

const char* rescaleMethodName(RescaleMethod method) {
  switch (method) {
    case RescaleMethod::MinMax: return "minmax";
    case RescaleMethod::Percentile: return "percentile";
    case RescaleMethod::Window: return "window";
  }
  return "?";
}

}  // namespace dsc
