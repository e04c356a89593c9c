#include "dsc/segmentation/MemoryBudget.h"

#include <algorithm>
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

MemoryBudget MemoryBudget::forProbabilityRun(double limitMB, std::uint64_t voxels, int maps) {
  MemoryBudget b = forRun(limitMB, voxels);
  // The maps, the arg-max classes and the voxel labels, per voxel; the mesh costs as in
  // the intensity model.
  const double held = 4.0 * std::max(maps, 1) + 3.0;
  b.start.bytesPerVoxel = b.initialMesh.bytesPerVoxel = b.iterations.bytesPerVoxel = held;
  return b;
}

const MemoryStageCost& MemoryBudget::cost(MemoryStage stage) const {
  switch (stage) {
    case MemoryStage::Start: return start;
    case MemoryStage::InitialMesh: return initialMesh;
    case MemoryStage::Iterations: break;
  }
  return iterations;
}

std::uint64_t MemoryBudget::maxTetrahedra() const {
  if (limitBytes == 0) return 0;
  auto room = [&](MemoryStage stage) {
    return (static_cast<double>(limitBytes) - peakBytes(stage, 0.0)) / cost(stage).bytesPerTetrahedron;
  };
  const double most = std::min(room(MemoryStage::InitialMesh), room(MemoryStage::Iterations));
  return most >= 1.0 ? static_cast<std::uint64_t>(most) : 1;
}

void MemoryBudget::require(MemoryStage stage, double tetrahedra, double edgeLength, const char* what) const {
  const double need = peakBytes(stage, tetrahedra);
  if (limitBytes == 0 || need <= static_cast<double>(limitBytes)) return;
  char mesh[120] = "";
  if (tetrahedra > 0.0)
    std::snprintf(mesh, sizeof mesh, ", %.3g tetrahedra at edge length %.3g mm", tetrahedra, edgeLength);
  char text[400];
  std::snprintf(text, sizeof text,
                "%s would need about %.0f MB (%.3g voxels%s), more than the %.0f MB available to this run; %s",
                what, need / 1e6, static_cast<double>(voxels), mesh, static_cast<double>(limitBytes) / 1e6,
                tetrahedra > 0.0 ? "choose a larger edge length or a higher memory limit"
                                 : "crop or downsample the image, or raise the memory limit");
  throw ParameterError(text);
}

void MemoryBudget::refuseGrowth(double tetrahedra, double edgeLength, const char* what) const {
  char text[400];
  std::snprintf(text, sizeof text,
                "%s would need more than the %.0f MB available to this run: its refinement stopped at %.3g "
                "tetrahedra (edge length %.3g mm, %.3g voxels) with more to refine; choose a larger edge length or "
                "a higher memory limit",
                what, static_cast<double>(limitBytes) / 1e6, tetrahedra, edgeLength, static_cast<double>(voxels));
  throw ParameterError(text);
}

}  // namespace dsc
