#include "dsc/baselines/GaussianOtsuLabels.h"

#include <cmath>
#include <string>

#include "PhaseCount.h"
#include "dsc/Error.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/VolumeStatistics.h"

namespace dsc::baselines {

LabelVolume gaussianOtsuLabels(const FloatVolume& image, int phases, double sigmaVoxels) {
  detail::requirePhaseCount(phases);
  if (!(std::isfinite(sigmaVoxels) && sigmaVoxels >= 0.0)) {
    throw ParameterError("Gaussian sigma must be >= 0 voxels, got " + std::to_string(sigmaVoxels));
  }
  requireFiniteNonEmpty(image, "Gaussian + Otsu labels");
  // dsc::gaussianBlur takes millimetres and divides by each axis's spacing; on unit
  // spacing that is sigma in voxels on every axis, which is what this baseline promises.
  FloatVolume unit;
  unit.geometry.size = image.geometry.size;
  unit.voxels = image.voxels;
  FloatVolume smoothed = gaussianBlur(unit, sigmaVoxels);
  smoothed.geometry = image.geometry;
  return otsuLabels(smoothed, phases);
}

}  // namespace dsc::baselines
