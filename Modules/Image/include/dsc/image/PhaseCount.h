// How many phases an image holds, as the segmentation's own energy sees it. Each
// candidate count k is scored by the piecewise-constant Mumford-Shah energy the
// deformable model minimises (voxel units),
//   E_k = sum over voxels (I - c_class)^2  +  alpha * interface area,
// on a k-class labelling of the voxels: the mixture thresholds on the smoothed image
// (the segmentation's own start), then a few sweeps of iterated conditional modes on that
// same energy, which clear the speckle a threshold leaves in noise so that the area
// measures the interfaces rather than the noise. The area is the count of voxel faces
// between classes times 2/3 (a staircase overstates a smooth surface by 3/2 on average over
// orientations). The lowest E_k wins: a class that only splits one material's noise pays
// for its interfaces and gains little data term; two materials merged pay their contrast.
// A smaller alpha therefore supports more phases, as it does in the segmentation.
//
// The histogram's modes, the obvious alternative, count every material that has a peak
// (a head CT's cushion, two bone densities), and a Gaussian mixture's information
// criterion (BIC) asks for the largest count tried: on millions of voxels every misfit of
// the model (partial-volume plateaus, clipped noise) is significant.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "dsc/image/IntensityHistogram.h"
#include "dsc/image/Volume.h"

namespace dsc {

// A phase count of 0 asks for the count to be chosen (SegmentationParameters::phases).
constexpr int kAutoPhases = 0;

struct PhaseCountParameters {
  int minPhases = 2;
  int maxPhases = 6;
  double alpha = 0.1;  // the interface weight, in voxel units, as the segmentation's
  // Sweeps of iterated conditional modes after the thresholds (red-black, so that the
  // result does not depend on the thread count).
  int sweeps = 5;
  // A candidate whose labelling leaves a class with fewer voxels than this fraction is
  // not a count of its own (its energy is the count below's).
  double minClassFraction = 1e-3;
};

struct PhaseCountCandidate {
  int phases = 0;
  double dataTerm = 0.0;       // squared intensity x voxels
  double interfaceArea = 0.0;  // voxel areas
  double energy = 0.0;         // dataTerm + alpha * interfaceArea
  std::vector<double> means;   // per class, on the unsmoothed image, increasing
  bool counted = true;         // false: a class holds fewer than minClassFraction
};

struct PhaseCountChoice {
  int phases = 2;                               // the counted candidate of lowest energy
  std::vector<PhaseCountCandidate> candidates;  // minPhases..maxPhases, in order
};

// `image` is the data term's image and `smoothed` the one the thresholds are applied to
// (same size), `histogram` the histogram of `smoothed` they are fitted to, `excluded`
// empty or one flag per voxel (flagged voxels count for nothing). Deterministic for any
// thread count; memory: one byte per voxel. Throws ParameterError for a bad range, alpha,
// sweeps or class fraction, or mismatched sizes; InputError for an image with no voxel
// in the model or an empty histogram. `passDone`, if set, is called after every pass over
// the volume (a second or so each at 512^3), so that the caller can show signs of life.
PhaseCountChoice choosePhaseCount(const FloatVolume& image, const FloatVolume& smoothed,
                                  const IntensityHistogram& histogram, const std::vector<std::uint8_t>& excluded,
                                  const PhaseCountParameters& p = {}, const std::function<void()>& passDone = {});

}  // namespace dsc
