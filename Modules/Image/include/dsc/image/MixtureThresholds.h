// Thresholds from a Gaussian mixture fitted to the histogram (EM, one shared variance).
// Unlike Otsu, whose objective (the within-class variance) prefers splitting a large
// noisy phase over keeping a small distinct one, a mixture keeps small phases whose
// mode stands apart: the initialisation to use when phase volumes are unbalanced.
#pragma once

#include <vector>

#include "dsc/image/IntensityHistogram.h"

namespace dsc {

struct MixtureFit {
  std::vector<double> means, weights;  // per class, means increasing
  double sigma = 0.0;                  // the shared standard deviation
  std::vector<double> thresholds;      // N-1 posterior decision boundaries
  int iterations = 0;
};

// Means start evenly spaced between the 0.1th and 99.9th percentiles of the histogram; EM
// runs until the means move less than 1e-6 of the range or maxIterations. Thresholds
// lie where the most probable class changes from k to k+1 (bin upper edges).
// Throws ParameterError for classes < 2 or > bins, InputError for an empty histogram.
MixtureFit fitMixtureThresholds(const IntensityHistogram& histogram, int classes,
                                int maxIterations = 500);

}  // namespace dsc
