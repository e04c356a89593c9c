#include "dsc/segmentation/DataTerm.h"

#include "dsc/Error.h"

namespace dsc {

DataTerm DataTerm::intensity(ImageField image, int phases, std::vector<std::uint8_t> excluded) {
  if (phases < 2 || phases > 255) throw ParameterError("phases must be in 2..255");
  DataTerm d;
  d.phases_ = phases;
  d.image_ = std::move(image);
  d.excluded_ = std::move(excluded);
  if (!d.excluded_.empty() && d.excluded_.size() != d.image_.voxels().size())
    throw InternalError("DataTerm: one exclusion flag per voxel expected");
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
    if (isExcluded(p)) {
      for (int k = 0; k < phases_; ++k) cost[k] = 0.0;
      return;
    }
    const double i = image_.sample(p);
    for (int k = 0; k < phases_; ++k) cost[k] = (i - means_[k]) * (i - means_[k]);
    return;
  }
  for (int k = 0; k < phases_; ++k) {
    const double d = 1.0 - maps_[k].sample(p);
    cost[k] = d * d;
  }
}

void DataTerm::buildColumnSums() {
  const bool masked = !excluded_.empty();
  const auto& n = image_.size();
  const std::size_t columns = static_cast<std::size_t>(n[0]) * n[1], nz = n[2];
  prefix1_.assign(columns * (nz + 1), 0.0);
  if (masked) prefixExcluded_.assign(columns * (nz + 1), 0);
  sumSquares_ = 0.0;
  for (std::size_t col = 0; col < columns; ++col) {
    double s1 = 0.0, s2 = 0.0;
    std::uint32_t out = 0;
    for (std::size_t k = 0; k < nz; ++k) {
      const std::size_t v = col + columns * k;
      const bool skip = masked && excluded_[v];
      const double value = skip ? 0.0 : image_.voxel(v);
      s1 += value;
      s2 += value * value;
      prefix1_[col * (nz + 1) + k + 1] = s1;
      if (masked) prefixExcluded_[col * (nz + 1) + k + 1] = out += skip ? 1u : 0u;
    }
    sumSquares_ += s2;
  }
}

double DataTerm::updateMeansAndEnergy(const VoxelLabelling& labelling) {
  if (!isProbability() && !labelling.runs.empty()) {
    if (prefix1_.empty()) buildColumnSums();
    // Sums per phase from the runs: S1 and counts, then c = S1 / n and, the runs tiling
    // the image, sum (I - c)^2 = sum I^2 + sum_k (n_k c_k^2 - 2 c_k S1_k).
    const std::size_t stride = static_cast<std::size_t>(image_.size()[2]) + 1;
    std::vector<double> s1(phases_, 0.0), count(phases_, 0.0);
    double covered = 0.0;
    for (const VoxelRun& r : labelling.runs) {
      const std::size_t base = static_cast<std::size_t>(r.column) * stride;
      s1[r.label] += prefix1_[base + r.k1] - prefix1_[base + r.k0];
      count[r.label] += r.k1 - r.k0;
      if (!prefixExcluded_.empty())
        count[r.label] -= static_cast<double>(prefixExcluded_[base + r.k1] - prefixExcluded_[base + r.k0]);
      covered += r.k1 - r.k0;
    }
    if (covered != static_cast<double>(image_.voxels().size()))
      throw InternalError("updateMeansAndEnergy: the voxel runs do not tile the image");
    double energy = sumSquares_;
    for (int k = 0; k < phases_; ++k) {
      if (count[k] > 0) means_[k] = s1[k] / count[k];
      energy += count[k] * means_[k] * means_[k] - 2.0 * means_[k] * s1[k];
    }
    return std::max(energy, 0.0);
  }
  const std::size_t n = labelling.labels.size();
  if (n == 0) throw InternalError("updateMeansAndEnergy: no voxel labels");
  if (!isProbability()) {
    std::vector<double> sum(phases_, 0.0);
    std::vector<long> count(phases_, 0);
    for (std::size_t v = 0; v < n; ++v) {
      if (!excluded_.empty() && excluded_[v]) continue;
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
