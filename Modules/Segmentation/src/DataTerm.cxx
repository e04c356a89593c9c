#include "dsc/segmentation/DataTerm.h"

#include "dsc/Error.h"

namespace dsc {

DataTerm DataTerm::intensity(ImageField image, int phases) {
  if (phases < 2 || phases > 255) throw ParameterError("phases must be in 2..255");
  DataTerm d;
  d.phases_ = phases;
  d.image_ = std::move(image);
  d.means_.resize(phases);
  for (int k = 0; k < phases; ++k) d.means_[k] = static_cast<double>(k) / (phases - 1);
  return d;
}

DataTerm DataTerm::probability(std::vector<ImageField> maps) {
  if (maps.size() < 2 || maps.size() > 255)
    throw ParameterError("probability model needs 2..255 maps");
  for (const auto& m : maps)
    if (m.size() != maps[0].size() || m.spacing() != maps[0].spacing())
      throw InputError("probability maps must share one grid");
  DataTerm d;
  d.phases_ = static_cast<int>(maps.size());
  d.maps_ = std::move(maps);
  return d;
}

void DataTerm::costs(const Vec3& p, double* cost) const {
  if (!isProbability()) {
    const double i = image_.sample(p);
    for (int k = 0; k < phases_; ++k) cost[k] = (i - means_[k]) * (i - means_[k]);
    return;
  }
  for (int k = 0; k < phases_; ++k) {
    const double d = 1.0 - maps_[k].sample(p);
    cost[k] = d * d;
  }
}

double DataTerm::updateMeansAndEnergy(const VoxelLabelling& labelling) {
  const std::size_t n = labelling.labels.size();
  if (!isProbability()) {
    std::vector<double> sum(phases_, 0.0);
    std::vector<long> count(phases_, 0);
    for (std::size_t v = 0; v < n; ++v) {
      const int l = labelling.labels[v];
      sum[l] += image_.voxel(v);
      ++count[l];
    }
    for (int k = 0; k < phases_; ++k)
      if (count[k] > 0) means_[k] = sum[k] / count[k];
  }
  double energy = 0.0;
  for (std::size_t v = 0; v < n; ++v) energy += voxelCost(labelling.labels[v], v);
  return energy;
}

}  // namespace dsc
