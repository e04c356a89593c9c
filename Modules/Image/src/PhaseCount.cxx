#include "dsc/image/PhaseCount.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"

namespace dsc {

PhaseCountChoice choosePhaseCount(const IntensityHistogram& h, const PhaseCountParameters& p) {
  if (p.minPhases < 2 || p.maxPhases < p.minPhases) throw ParameterError("phase count: need 2 <= min <= max");
  const int n = h.binCount();
  if (n < 3) throw ParameterError("phase count: the histogram needs at least 3 bins");
  double total = 0.0;
  for (auto c : h.counts) total += static_cast<double>(c);
  if (total <= 0.0) throw InputError("phase count: empty histogram");

  // Smoothed counts (the kernel truncated at 3 sigma, renormalised at the ends).
  std::vector<double> s(static_cast<std::size_t>(n), 0.0);
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * p.smoothingBins)));
  for (int b = 0; b < n; ++b) {
    double sum = 0.0, weight = 0.0;
    for (int t = -radius; t <= radius; ++t) {
      const int q = b + t;
      if (q < 0 || q >= n) continue;
      const double w = std::exp(-0.5 * t * t / (p.smoothingBins * p.smoothingBins));
      sum += w * static_cast<double>(h.counts[static_cast<std::size_t>(q)]);
      weight += w;
    }
    s[static_cast<std::size_t>(b)] = sum / weight;
  }
  auto at = [&](int b) { return s[static_cast<std::size_t>(b)]; };

  PhaseCountChoice out;
  double highest = 0.0;
  for (int b = 0; b < n; ++b) {
    const bool left = b == 0 || at(b) > at(b - 1), right = b == n - 1 || at(b) >= at(b + 1);
    if (!left || !right || at(b) <= 0.0) continue;
    // The lowest point on each side before higher ground (or the end of the histogram,
    // which counts as ground at 0).
    double base = 0.0;
    for (int dir : {-1, 1}) {
      double low = at(b);
      int q = b + dir;
      while (q >= 0 && q < n && at(q) <= at(b)) {
        low = std::min(low, at(q));
        q += dir;
      }
      const bool higher = q >= 0 && q < n;
      base = std::max(base, higher ? low : 0.0);
    }
    HistogramMode m;
    m.position = h.binCentre(b);
    m.height = at(b);
    m.prominence = (at(b) - base) / at(b);
    out.modes.push_back(m);
    highest = std::max(highest, m.height);
  }
  // Modes below minHeight (noise in the empty tails) are dropped from the report too.
  out.modes.erase(std::remove_if(out.modes.begin(), out.modes.end(),
                                 [&](const HistogramMode& m) { return m.height < p.minHeight * highest; }),
                  out.modes.end());
  int counted = 0;
  for (HistogramMode& m : out.modes) {
    m.counted = m.prominence >= p.minProminence;
    counted += m.counted ? 1 : 0;
  }
  out.phases = std::clamp(counted, p.minPhases, p.maxPhases);
  return out;
}

}  // namespace dsc
