#include "dsc/image/OtsuThresholds.h"

#include <limits>
#include <sstream>

#include "dsc/Error.h"

namespace dsc {
namespace {

// Prefix sums over bins so that a class (a, b] costs O(1): W = count, S = sum of centres.
struct PrefixSums {
  std::vector<double> w{0.0};
  std::vector<double> s{0.0};
  explicit PrefixSums(const IntensityHistogram& h) {
    for (int b = 0; b < h.binCount(); ++b) {
      const double c = static_cast<double>(h.counts[static_cast<std::size_t>(b)]);
      w.push_back(w.back() + c);
      s.push_back(s.back() + c * h.binCentre(b));
    }
  }
  // Contribution S^2/W of the class holding bins first..last (inclusive); empty -> 0.
  double term(int first, int last) const {
    const double cw = w[static_cast<std::size_t>(last) + 1] - w[static_cast<std::size_t>(first)];
    if (cw <= 0.0) return 0.0;
    const double cs = s[static_cast<std::size_t>(last) + 1] - s[static_cast<std::size_t>(first)];
    return cs * cs / cw;
  }
};

// Lexicographic enumeration of t[0] < ... < t[m-1] <= bins-2, first maximum kept.
void exhaustive(const PrefixSums& p, int bins, int m, int j, std::vector<int>& t, double partial,
                double& best, std::vector<int>& bestT) {
  const int first = j == 0 ? 0 : t[static_cast<std::size_t>(j) - 1] + 1;
  const int lastAllowed = bins - 2 - (m - 1 - j);
  for (int v = first; v <= lastAllowed; ++v) {
    t[static_cast<std::size_t>(j)] = v;
    const double value = partial + p.term(first, v);
    if (j + 1 == m) {
      const double total = value + p.term(v + 1, bins - 1);
      if (total > best) {
        best = total;
        bestT = t;
      }
    } else {
      exhaustive(p, bins, m, j + 1, t, value, best, bestT);
    }
  }
}

std::vector<int> dynamicProgramming(const PrefixSums& p, int bins, int classes) {
  const double none = -std::numeric_limits<double>::infinity();
  const auto B = static_cast<std::size_t>(bins);
  // f[k][t]: best sum for bins 0..t split into k+1 classes; arg[k][t] the last threshold.
  std::vector<std::vector<double>> f(static_cast<std::size_t>(classes), std::vector<double>(B, none));
  std::vector<std::vector<int>> arg(static_cast<std::size_t>(classes), std::vector<int>(B, -1));
  for (int t = 0; t < bins; ++t) f[0][static_cast<std::size_t>(t)] = p.term(0, t);
  for (int k = 1; k < classes; ++k) {
    for (int t = k; t < bins; ++t) {
      double best = none;
      int bestS = -1;
      for (int s = k - 1; s < t; ++s) {
        const double prev = f[static_cast<std::size_t>(k) - 1][static_cast<std::size_t>(s)];
        if (prev == none) continue;
        const double value = prev + p.term(s + 1, t);
        if (value > best) {
          best = value;
          bestS = s;
        }
      }
      f[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)] = best;
      arg[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)] = bestS;
    }
  }
  std::vector<int> t(static_cast<std::size_t>(classes) - 1);
  int end = bins - 1;
  for (int k = classes - 1; k >= 1; --k) {
    end = arg[static_cast<std::size_t>(k)][static_cast<std::size_t>(end)];
    t[static_cast<std::size_t>(k) - 1] = end;
  }
  return t;
}

}  // namespace

std::vector<int> otsuThresholdBins(const IntensityHistogram& histogram, int classes, OtsuSearch search) {
  const int bins = histogram.binCount();
  if (classes < 2 || classes > bins) {
    std::ostringstream msg;
    msg << "Otsu needs 2 <= classes <= bins (got " << classes << " classes, " << bins << " bins)";
    throw ParameterError(msg.str());
  }
  const PrefixSums p(histogram);
  if (p.w.back() <= 0.0) throw InputError("Otsu thresholds of an empty histogram");
  if (search == OtsuSearch::Automatic) {
    search = classes <= 4 ? OtsuSearch::Exhaustive : OtsuSearch::DynamicProgramming;
  }
  if (search == OtsuSearch::DynamicProgramming) return dynamicProgramming(p, bins, classes);
  const int m = classes - 1;
  std::vector<int> t(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) t[static_cast<std::size_t>(j)] = j;
  std::vector<int> bestT = t;
  double best = -std::numeric_limits<double>::infinity();
  exhaustive(p, bins, m, 0, t, 0.0, best, bestT);
  return bestT;
}

std::vector<double> otsuThresholds(const IntensityHistogram& histogram, int classes, OtsuSearch search) {
  std::vector<double> values;
  for (const int b : otsuThresholdBins(histogram, classes, search)) values.push_back(histogram.binUpperEdge(b));
  return values;
}

std::vector<double> otsuThresholds(const FloatVolume& rescaled, int classes, int bins, OtsuSearch search) {
  return otsuThresholds(computeHistogram(rescaled, bins, 0.0, 1.0), classes, search);
}

}  // namespace dsc
