#include "dsc/baselines/OtsuLabels.h"

#include <vector>

#include "PhaseCount.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/image/VolumeStatistics.h"

namespace dsc::baselines {

LabelVolume otsuLabels(const FloatVolume& image, int phases) {
  detail::requirePhaseCount(phases);
  requireFiniteNonEmpty(image, "Otsu labels");
  // 256 bins: the resolution the segmentation's own Otsu initialisation uses.
  const std::vector<double> thresholds = otsuThresholds(image, phases, 256);
  LabelVolume labels;
  labels.geometry = image.geometry;
  labels.voxels.resize(image.voxels.size());
  for (std::size_t n = 0; n < image.voxels.size(); ++n) {
    // Label = number of thresholds strictly below v: a linear scan beats binary search
    // for N <= 8 and keeps the "t[k-1] < v <= t[k]" convention obvious.
    const double v = image.voxels[n];
    unsigned char label = 0;
    for (const double t : thresholds) label = static_cast<unsigned char>(label + (v > t ? 1 : 0));
    labels.voxels[n] = label;
  }
  return labels;
}

}  // namespace dsc::baselines
