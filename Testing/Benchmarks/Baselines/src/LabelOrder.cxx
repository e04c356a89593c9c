#include "dsc/baselines/LabelOrder.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "dsc/Error.h"

namespace dsc::baselines {

std::vector<int> relabelByMean(const LabelVolume& labels, const FloatVolume& image, int phases) {
  if (phases < 1 || phases > 256) throw ParameterError("phases must be in [1, 256], got " + std::to_string(phases));
  if (!(labels.geometry == image.geometry)) throw ParameterError("relabelByMean: labels and image differ in geometry");
  if (labels.voxels.size() != image.voxels.size()) throw InputError("relabelByMean: voxel arrays differ in size");
  const auto n = static_cast<std::size_t>(phases);
  std::vector<double> sum(n, 0.0);
  std::vector<std::size_t> count(n, 0);
  for (std::size_t v = 0; v < labels.voxels.size(); ++v) {
    const unsigned label = labels.voxels[v];
    if (label >= n) {
      throw InputError("relabelByMean: label " + std::to_string(label) + " >= phases " + std::to_string(phases));
    }
    sum[label] += image.voxels[v];
    ++count[label];
  }
  std::vector<int> byMean(n);
  std::iota(byMean.begin(), byMean.end(), 0);
  // Stable, so equal means (and all empty labels, which go last) keep their old order.
  std::stable_sort(byMean.begin(), byMean.end(), [&](int a, int b) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if ((count[ua] == 0) != (count[ub] == 0)) return count[ub] == 0;
    if (count[ua] == 0) return false;
    return sum[ua] / static_cast<double>(count[ua]) < sum[ub] / static_cast<double>(count[ub]);
  });
  std::vector<int> map(n);
  for (std::size_t rank = 0; rank < n; ++rank) map[static_cast<std::size_t>(byMean[rank])] = static_cast<int>(rank);
  return map;
}

void applyLabelMap(LabelVolume& labels, const std::vector<int>& map) {
  for (const int m : map) {
    if (m < 0 || m > 255) throw ParameterError("applyLabelMap: map value " + std::to_string(m) + " is not a label");
  }
  for (unsigned char& label : labels.voxels) {
    if (label >= map.size()) {
      throw InputError("applyLabelMap: label " + std::to_string(label) + " has no entry in the map");
    }
    label = static_cast<unsigned char>(map[label]);
  }
}

}  // namespace dsc::baselines
