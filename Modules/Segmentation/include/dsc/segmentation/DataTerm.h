// The external (data) energy of the piecewise-constant model: what each phase costs at a
// point. Intensity model (paper Eq. 1): cost_k = (I - c_k)^2 with c_k the phase means.
// Probability model (Eq. 8): cost_k = (1 - P_k)^2 from one probability map per phase.
//
// The intensity model with the scanner's blur: the image is compared with the
// segmentation u (each voxel its phase's mean) blurred by a Gaussian point-spread
// function G, energy sum_voxels (I - G*u)^2. The model works on I' = I + u - G*u,
// recomputed from the labels at every mean update, for which (I' - u)^2 = (I - G*u)^2 at
// every voxel: the forces and the relabelling use I' as they use I. A phase thinner
// than the blur is dimmed by it in I but not in I', so it keeps its own mean.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/segmentation/ImageField.h"
#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc {

class DataTerm {
 public:
  // An intensity image rescaled to [0, 1], segmented into `phases` phases. excluded:
  // empty, or one byte per voxel, nonzero for voxels outside the model (the padding
  // around a CT's reconstruction circle): every phase costs 0 there, and they are left
  // out of the means and the energy.
  // blurSigma: the point-spread function's standard deviation in mm (0: no blur).
  static DataTerm intensity(ImageField image, int phases, std::vector<std::uint8_t> excluded = {},
                            double blurSigma = 0.0);
  // One map per phase, values in [0, 1], all of one grid.
  static DataTerm probability(std::vector<ImageField> maps);

  int phases() const { return phases_; }
  bool isProbability() const { return !maps_.empty(); }
  double blurSigma() const { return blurSigma_; }
  // Whether updateMeansAndEnergy needs the labelling's voxel labels filled.
  bool needsVoxelLabels() const { return isProbability() || blurSigma_ > 0.0; }
  const ImageField& grid() const { return isProbability() ? maps_[0] : image_; }
  // Probability model: the map of phase k.
  const ImageField& map(int k) const { return maps_[static_cast<std::size_t>(k)]; }
  const std::vector<double>& means() const { return means_; }
  void setMeans(std::vector<double> means) { means_ = std::move(means); }

  // cost_a - cost_b at an engine point: the density of the energy change when the face
  // between a and b moves into b. One image sample (intensity) or two (probability).
  double costDifference(int a, int b, const Vec3& p) const {
    if (!isProbability()) {
      if (isExcluded(p)) return 0.0;
      const double i = image_.sample(p);
      return (means_[b] - means_[a]) * (2.0 * i - means_[a] - means_[b]);
    }
    const double pa = maps_[a].sample(p), pb = maps_[b].sample(p);
    return (pb - pa) * (2.0 - pa - pb);
  }
  // Whether the voxel nearest to p is outside the model.
  bool isExcluded(const Vec3& p) const { return !excluded_.empty() && excluded_[image_.nearestVoxel(p)] != 0; }
  // Every phase's cost at p, into cost[0..phases).
  void costs(const Vec3& p, double* cost) const;
  // The cost of label k at voxel `linear`.
  double voxelCost(int k, std::size_t linear) const {
    if (!isProbability()) {
      if (!excluded_.empty() && excluded_[linear]) return 0.0;
      const double d = image_.voxel(linear) - means_[k];
      return d * d;
    }
    const double d = 1.0 - maps_[k].voxel(linear);
    return d * d;
  }

  // Intensity model: the exact voxel means of each phase (Eq. 3) under the labelling; a
  // phase without voxels keeps its mean. Returns the data energy sum_voxels cost. The
  // intensity model works on the runs: one pass over the image, in memory order, sums
  // each run (the paper's "sum table" without its 8 bytes per voxel); the probability
  // model and the blur need the voxel labels filled. With a blur the means are those of
  // I' (the fixed point of the updates is the blur model's), the energy is
  // sum (I - G*u)^2 under the new means, and I' is recomputed for the next iteration.
  double updateMeansAndEnergy(const VoxelLabelling& labelling);

 private:
  int phases_ = 0;
  ImageField image_;
  std::vector<ImageField> maps_;
  std::vector<double> means_;
  // The sum of I^2 over the image (excluded voxels left out): with the runs tiling the
  // image it does not depend on the labelling. Computed at the first mean update.
  double sumSquares_ = 0.0;
  bool sumSquaresKnown_ = false;
  std::vector<std::uint8_t> excluded_;
  // The blur model: sigma in mm, the Gaussian's taps per axis, the image as read (image_
  // holds I'), and the segmentation's image, its blurred copy and the blur's scratch,
  // kept from one update to the next.
  double blurSigma_ = 0.0;
  std::array<std::vector<double>, 3> blurTaps_;
  std::vector<float> original_, segmentation_, blurred_, blurScratch_;
  double compensateBlur(const std::vector<std::uint8_t>& labels);
  // Scratch of the mean update, one entry per run: its sum of I and its excluded voxels.
  std::vector<double> runSums_;
  std::vector<std::uint32_t> runExcluded_;
};

}  // namespace dsc
