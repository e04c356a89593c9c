#include "dsc/segmentation/DataTerm.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

DataTerm DataTerm::intensity(ImageField image, int phases, std::vector<std::uint8_t> excluded,
                             double blurSigma) {
  if (phases < 2 || phases > 255) throw ParameterError("phases must be in 2..255");
  if (!(std::isfinite(blurSigma) && blurSigma >= 0.0)) throw ParameterError("blur sigma must be >= 0");
  DataTerm d;
  d.phases_ = phases;
  d.image_ = std::move(image);
  d.excluded_ = std::move(excluded);
  if (!d.excluded_.empty() && d.excluded_.size() != d.image_.voxels().size())
    throw InternalError("DataTerm: one exclusion flag per voxel expected");
  d.blurSigma_ = blurSigma;
  if (blurSigma > 0.0) {
    d.original_ = d.image_.voxels();
    d.blurTaps_ = gaussianTaps(blurSigma, d.image_.spacing());
  }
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

namespace {

// Per run, the sum of I over its voxels (excluded ones as 0) and the count of excluded
// voxels. The sums run along each column from k = 0 as a prefix table's would, so that
// each run's sum is the same double as the table's P[k1] - P[k0]; the sweep goes row of
// columns by row (one j) and k by k, reading the image in memory order. With
// squaresPerColumn, also each column's sum of I^2 in the same order.
void sumRuns(const ImageField& image, const std::vector<std::uint8_t>& excluded, const std::vector<VoxelRun>& runs,
             std::vector<double>& sums, std::vector<std::uint32_t>& excludedCounts,
             std::vector<double>* squaresPerColumn) {
  const auto& n = image.size();
  const std::size_t nx = static_cast<std::size_t>(n[0]), ny = static_cast<std::size_t>(n[1]);
  const std::size_t nz = static_cast<std::size_t>(n[2]), columns = nx * ny;
  const bool masked = !excluded.empty();
  // The runs of each row, checked to tile every column from k = 0 to nz in order.
  const auto tileError = [] { return InternalError("updateMeansAndEnergy: the voxel runs do not tile the image"); };
  const auto full = static_cast<std::int32_t>(nz);
  std::vector<std::size_t> rowStart(ny + 1, runs.size());
  std::size_t column = 0;
  std::int32_t expectK = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const VoxelRun& run = runs[r];
    if (r == 0 || static_cast<std::size_t>(run.column) != column) {  // a column's first run
      if (r > 0 && (static_cast<std::size_t>(run.column) != column + 1 || expectK != full)) throw tileError();
      column = static_cast<std::size_t>(run.column);
      expectK = 0;
      if (column % nx == 0) rowStart[column / nx] = r;
    }
    if (run.k0 != expectK || run.k1 < run.k0) throw tileError();
    expectK = run.k1;
  }
  if (runs.empty() || runs[0].column != 0 || column + 1 != columns || expectK != full) throw tileError();
  sums.assign(runs.size(), 0.0);
  excludedCounts.assign(masked ? runs.size() : 0, 0);
  if (squaresPerColumn) squaresPerColumn->assign(columns, 0.0);
  parallelFor(ny, 8, [&](std::size_t j0, std::size_t j1) {
    std::vector<double> s(nx), start(nx), s2(nx);
    std::vector<std::uint32_t> out(nx), outStart(nx);
    std::vector<std::size_t> cur(nx);
    for (std::size_t j = j0; j < j1; ++j) {
      for (std::size_t r = rowStart[j + 1]; r-- > rowStart[j];)  // each column's first run
        cur[static_cast<std::size_t>(runs[r].column) - j * nx] = r;
      std::fill(s.begin(), s.end(), 0.0);
      std::fill(start.begin(), start.end(), 0.0);
      std::fill(s2.begin(), s2.end(), 0.0);
      std::fill(out.begin(), out.end(), 0u);
      std::fill(outStart.begin(), outStart.end(), 0u);
      for (std::size_t k = 0; k < nz; ++k) {
        const std::size_t base = j * nx + columns * k;
        for (std::size_t i = 0; i < nx; ++i) {
          std::size_t r = cur[i];
          while (runs[r].k1 == runs[r].k0) ++r;  // an empty run sums to 0
          const bool skip = masked && excluded[base + i];
          const double value = skip ? 0.0 : image.voxel(base + i);
          s[i] += value;
          s2[i] += value * value;
          if (skip) ++out[i];
          if (runs[r].k1 == static_cast<std::int32_t>(k + 1)) {
            sums[r] = s[i] - start[i];
            start[i] = s[i];
            if (masked) {
              excludedCounts[r] = out[i] - outStart[i];
              outStart[i] = out[i];
            }
            ++r;
          }
          cur[i] = r;
        }
      }
      if (squaresPerColumn)
        for (std::size_t i = 0; i < nx; ++i) (*squaresPerColumn)[j * nx + i] = s2[i];
    }
  });
}

}  // namespace

double DataTerm::updateMeansAndEnergy(const VoxelLabelling& labelling) {
  if (!isProbability() && !labelling.runs.empty()) {
    // With a blur the image changes at every update, and the energy is the blur model's.
    const bool blur = blurSigma_ > 0.0;
    std::vector<double> squares;
    sumRuns(image_, excluded_, labelling.runs, runSums_, runExcluded_,
            sumSquaresKnown_ || blur ? nullptr : &squares);
    if (!sumSquaresKnown_ && !blur) {
      sumSquares_ = 0.0;
      for (const double c : squares) sumSquares_ += c;
      sumSquaresKnown_ = true;
    }
    // Sums per phase from the runs: S1 and counts, then c = S1 / n and, the runs tiling
    // the image, sum (I - c)^2 = sum I^2 + sum_k (n_k c_k^2 - 2 c_k S1_k).
    std::vector<double> s1(phases_, 0.0), count(phases_, 0.0);
    for (std::size_t i = 0; i < labelling.runs.size(); ++i) {
      const VoxelRun& r = labelling.runs[i];
      s1[r.label] += runSums_[i];
      count[r.label] += r.k1 - r.k0;
      if (!runExcluded_.empty()) count[r.label] -= static_cast<double>(runExcluded_[i]);
    }
    double energy = sumSquares_;
    for (int k = 0; k < phases_; ++k) {
      if (count[k] > 0) means_[k] = s1[k] / count[k];
      energy += count[k] * means_[k] * means_[k] - 2.0 * means_[k] * s1[k];
    }
    if (blur) return compensateBlur(labelling.labels);  // InternalError without the voxel labels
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
    if (blurSigma_ > 0.0) return compensateBlur(labelling.labels);
  }
  double energy = 0.0;
  for (std::size_t v = 0; v < n; ++v) energy += voxelCost(labelling.labels[v], v);
  return energy;
}

double DataTerm::compensateBlur(const std::vector<std::uint8_t>& labels) {
  const std::size_t n = original_.size();
  if (labels.size() != n) throw InternalError("compensateBlur: one label per voxel expected");
  const bool masked = !excluded_.empty();
  // u: each voxel its phase's mean; an excluded voxel its own value, so that the padding
  // outside a CT's circle neither blurs into the model nor leaves a residual.
  segmentation_.resize(n);
  constexpr std::size_t kGrain = std::size_t{1} << 16;
  parallelFor(n, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
      segmentation_[v] = masked && excluded_[v] ? original_[v] : static_cast<float>(means_[labels[v]]);
  });
  convolveSeparable(segmentation_, blurred_, blurScratch_, image_.size(), blurTaps_);
  // I' = I + u - G*u, and sum (I - G*u)^2 over the model's voxels, summed per chunk of
  // fixed size in chunk order: the same double for any thread count.
  std::vector<float>& image = image_.data_;
  const std::vector<double> partial = resultsInChunks<double>(n, kGrain, [&](std::size_t begin, std::size_t end) {
    double e = 0.0;
    for (std::size_t v = begin; v < end; ++v) {
      if (masked && excluded_[v]) continue;
      const double residual = static_cast<double>(original_[v]) - blurred_[v];
      e += residual * residual;
      image[v] = static_cast<float>(residual + segmentation_[v]);
    }
    return e;
  });
  double energy = 0.0;
  for (const double e : partial) energy += e;
  return energy;
}

}  // namespace dsc
