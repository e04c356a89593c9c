#include "dsc/segmentation/RunEstimate.h"

#include <cmath>

namespace dsc {

RunEstimate estimateRun(std::uint64_t voxels, double edgeVoxels) {
  RunEstimate e;
  double bytes = 200e6 + 60.0 * static_cast<double>(voxels);
  if (edgeVoxels > 0.0 && edgeVoxels < 2.0)  // the default's lattice is in the 60 bytes
    bytes += 200.0 * 4.0 * static_cast<double>(voxels) * (1.0 / std::pow(edgeVoxels, 3) - 1.0 / 8.0);
  e.peakMB = static_cast<std::uint64_t>(bytes / (1 << 20)) + 1;
  e.seconds = 13e-6 * static_cast<double>(voxels);
  if (edgeVoxels > 0.0 && edgeVoxels < 2.0) e.seconds *= 8.0 / std::pow(edgeVoxels, 3);
  e.timeClass = e.seconds < 60 ? "under a minute"
                : e.seconds < 600 ? "1-10 minutes"
                : e.seconds < 3600 ? "10-60 minutes" : "over an hour";
  return e;
}

}  // namespace dsc
