#include "dsc/segmentation/MemoryBudget.h"

#include <cstdio>
#include <string>

#include "dsc/Error.h"
#include "dsc/SystemMemory.h"
#include "dsc/segmentation/ParameterRanges.h"

namespace dsc {

MemoryBudget MemoryBudget::forRun(double limitMB, std::uint64_t voxels) {
  if (!inRange(ranges::memoryLimitMB, limitMB))
    throw ParameterError("memory limit must be in " + rangeText(ranges::memoryLimitMB) + " (0 = what is available)");
  MemoryBudget b;
  b.voxels = voxels;
  if (limitMB > 0.0) {
    b.limitBytes = static_cast<std::uint64_t>(limitMB * 1e6);
  } else if (const std::uint64_t available = availableMemoryBytes()) {
    b.limitBytes = available + residentMemoryBytes();
  }
  return b;
}

void MemoryBudget::require(double tetrahedra, double edgeLength, const char* what) const {
  if (limitBytes == 0 || peakBytes(tetrahedra) <= static_cast<double>(limitBytes)) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "%s would need about %.1f GB (%.3g tetrahedra at edge length %.3g mm), more than the %.1f GB "
                "available to this run; choose a larger edge length or a higher memory limit",
                what, peakBytes(tetrahedra) / 1e9, tetrahedra, edgeLength, static_cast<double>(limitBytes) / 1e9);
  throw ParameterError(text);
}

}  // namespace dsc
