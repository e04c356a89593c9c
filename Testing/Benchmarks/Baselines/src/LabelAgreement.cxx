#include "dsc/baselines/LabelAgreement.h"

#include "dsc/Error.h"

namespace dsc::baselines {

double correctVoxelFraction(const LabelVolume& result, const LabelVolume& truth) {
  if (!(result.geometry == truth.geometry)) {
    throw ParameterError("correctVoxelFraction: result and truth differ in geometry");
  }
  const std::size_t n = truth.geometry.voxelCount();
  if (n == 0) throw ParameterError("correctVoxelFraction: empty volumes");
  if (result.voxels.size() != n || truth.voxels.size() != n) {
    throw InputError("correctVoxelFraction: voxel array does not match the geometry");
  }
  std::size_t same = 0;
  for (std::size_t v = 0; v < n; ++v) same += result.voxels[v] == truth.voxels[v] ? 1 : 0;
  return static_cast<double>(same) / static_cast<double>(n);
}

}  // namespace dsc::baselines
