// Multi-level Otsu thresholds: the N-1 intensities that split a histogram into N
// classes of maximal between-class variance. They initialise the segmentation.
#pragma once

#include <vector>

#include "dsc/image/IntensityHistogram.h"
#include "dsc/image/Volume.h"

namespace dsc {

enum class OtsuSearch {
  Automatic,   // Exhaustive for classes <= 4, DynamicProgramming above
  Exhaustive,  // every ordered choice of thresholds: O(bins^(classes-1))
  DynamicProgramming,  // exact optimum via the additive form sum_k S_k^2 / W_k: O(classes * bins^2)
};

// Class k (0-based) holds bins (t[k-1], t[k]]; the returned threshold indices t are
// strictly increasing and t[k] < bins-1. Class means use bin centres, as
// itk::OtsuMultipleThresholdsCalculator does; ties keep the first (lowest) optimum in
// the search order. Throws ParameterError if classes < 2 or classes > bins, and
// InputError if the histogram is empty.
std::vector<int> otsuThresholdBins(const IntensityHistogram& histogram, int classes,
                                   OtsuSearch search = OtsuSearch::Automatic);

// Threshold values: the upper edge of each threshold bin (ITK's GetBinMax convention),
// so a voxel v belongs to class k when threshold[k-1] < v <= threshold[k] (up to binning).
std::vector<double> otsuThresholds(const IntensityHistogram& histogram, int classes,
                                   OtsuSearch search = OtsuSearch::Automatic);

// Convenience: histogram of a [0,1]-rescaled image with `bins` bins, then thresholds.
std::vector<double> otsuThresholds(const FloatVolume& rescaled, int classes, int bins = 256,
                                   OtsuSearch search = OtsuSearch::Automatic);

}  // namespace dsc
