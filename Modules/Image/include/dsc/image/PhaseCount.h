// How many phases an image holds: the distinct modes of its histogram after an
// edge-preserving smoothing (EdgePreservingDiffusion.h), which narrows every phase's
// peak and leaves the voxels between phases as low plateaus. A Gaussian mixture's
// information criterion (BIC) was the obvious alternative, but on millions of voxels any
// misfit of the model (partial-volume plateaus, clipped noise) is significant and it
// always asks for the largest count tried.
#pragma once

#include <vector>

#include "dsc/image/IntensityHistogram.h"

namespace dsc {

// A phase count of 0 asks for the count to be chosen (SegmentationParameters::phases).
constexpr int kAutoPhases = 0;

struct PhaseCountParameters {
  int minPhases = 2;
  int maxPhases = 6;
  // The histogram is smoothed by a Gaussian of this many bins before its modes are found.
  double smoothingBins = 1.5;
  // A mode counts when its topographic prominence (its height above the higher of the
  // two lowest points that separate it from higher ground) is at least this fraction of
  // its height, and its height at least minHeight of the highest mode's.
  double minProminence = 0.1;
  double minHeight = 1e-3;
};

struct HistogramMode {
  double position = 0.0;    // bin centre
  double height = 0.0;      // smoothed count
  double prominence = 0.0;  // as a fraction of the height
  bool counted = false;
};

struct PhaseCountChoice {
  int phases = 2;                    // the counted modes, clamped to [minPhases, maxPhases]
  std::vector<HistogramMode> modes;  // the local maxima above minHeight, increasing position
};

// Throws ParameterError for minPhases < 2, maxPhases < minPhases or fewer than 3 bins,
// InputError for an empty histogram.
PhaseCountChoice choosePhaseCount(const IntensityHistogram& h, const PhaseCountParameters& p = {});

}  // namespace dsc
