#include "dsc/segmentation/RunEstimate.h"

#include <algorithm>
#include <cmath>

namespace dsc {

RunEstimate estimateRun(std::uint64_t voxels, const RunEstimateParameters& p) {
  RunEstimate e;
  const double n = static_cast<double>(voxels);
  // A thousandth of a voxel at least: an edge that small is refused by every budget
  // anyway, and the estimate stays finite.
  const double edge = p.edgeVoxels > 0.0 ? std::max(p.edgeVoxels, 1e-3) : 0.0;
  double bytes = 200e6 + 60.0 * n;
  if (edge > 0.0 && edge < 2.0)  // the default's lattice is in the 60 bytes
    bytes += 200.0 * 4.0 * n * (1.0 / std::pow(edge, 3) - 1.0 / 8.0);
  if (p.thinLayers) bytes += kThinLayerBytesPerVoxel * n;
  if (p.blurModel) bytes += kBlurModelBytesPerVoxel * n;
  e.peakMB = static_cast<std::uint64_t>(std::min(bytes / (1 << 20), 1e15)) + 1;
  e.seconds = 13e-6 * n;
  if (edge > 0.0 && edge < 2.0) e.seconds *= 8.0 / std::pow(edge, 3);
  if (p.thinLayers) e.seconds *= kThinLayerTimeFactor;
  if (p.blurModel) e.seconds *= kBlurModelTimeFactor;
  e.seconds = std::min(e.seconds, 1e15);
  e.timeClass = e.seconds < 60 ? "under a minute"
                : e.seconds < 600 ? "1-10 minutes"
                : e.seconds < 3600 ? "10-60 minutes" : "over an hour";
  return e;
}

double edgeInVoxelLengths(double edgeMm, const std::array<double, 3>& spacingMm) {
  return edgeMm / std::cbrt(spacingMm[0] * spacingMm[1] * spacingMm[2]);
}

}  // namespace dsc
