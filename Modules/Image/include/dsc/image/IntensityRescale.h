// Mapping of raw intensities (HU, MR units, grey values) onto [0,1], the range the
// segmentation model and the Otsu initialisation work in.
#pragma once

#include <string>

#include "dsc/image/Volume.h"

namespace dsc {

enum class RescaleMethod {
  MinMax,      // [min, max] of the volume -> [0, 1]
  Percentile,  // [p_low, p_high] percentiles -> [0, 1], values outside clamped (robust to outliers)
  Window,      // a fixed window [low, high] (e.g. a Hounsfield window) -> [0, 1], clamped
};

struct RescaleSettings {
  RescaleMethod method = RescaleMethod::MinMax;
  double lowPercentile = 0.5;    // percent, 0 <= low < high <= 100 (Percentile only)
  double highPercentile = 99.5;  // percent
  double windowLow = 0.0;        // input units (Window only), low < high
  double windowHigh = 1.0;
};

// The input interval [low, high] that is mapped onto [0, 1].
struct IntensityWindow {
  double low = 0.0;
  double high = 1.0;
};

// The window the settings select for this volume. Percentiles interpolate linearly
// between order statistics (numpy's default). Throws ParameterError for invalid
// settings and InputError if the window is empty (low == high, e.g. a constant image).
// O(#voxels) (percentiles use nth_element on a copy).
IntensityWindow rescaleWindow(const FloatVolume& volume, const RescaleSettings& settings);

// v -> clamp((v - low) / (high - low), 0, 1) for every voxel; geometry unchanged.
FloatVolume applyWindow(const FloatVolume& volume, const IntensityWindow& window);

// rescaleWindow + applyWindow.
FloatVolume rescaleIntensity(const FloatVolume& volume, const RescaleSettings& settings);

// "minmax", "percentile", "window" <-> RescaleMethod (ParameterError on an unknown name).
RescaleMethod parseRescaleMethod(const std::string& name);
const char* rescaleMethodName(RescaleMethod method);

}  // namespace dsc
