#include "dsc/image/MixtureThresholds.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"

namespace dsc {

namespace {

double percentile(const IntensityHistogram& h, double fraction, double total) {
  double acc = 0.0;
  for (int b = 0; b < h.binCount(); ++b) {
    acc += static_cast<double>(h.counts[b]);
    if (acc >= fraction * total) return h.binCentre(b);
  }
  return h.binCentre(h.binCount() - 1);
}

}  // namespace

MixtureFit fitMixtureThresholds(const IntensityHistogram& h, int classes, int maxIterations) {
  const int bins = h.binCount();
  if (classes < 2 || classes > bins) throw ParameterError("mixture: classes must be in 2..bins");
  double total = 0.0;
  for (auto c : h.counts) total += static_cast<double>(c);
  if (total <= 0.0) throw InputError("mixture: empty histogram");

  MixtureFit fit;
  const double lo = percentile(h, 0.001, total), hi = percentile(h, 0.999, total);
  const double range = std::max(hi - lo, h.binWidth());
  fit.means.resize(classes);
  fit.weights.assign(classes, 1.0 / classes);
  for (int k = 0; k < classes; ++k) fit.means[k] = lo + range * k / (classes - 1);
  fit.sigma = std::max(range / (2.0 * classes), h.binWidth());

  std::vector<double> post(classes), sumW(classes), sumX(classes);
  const double minSigma = 0.5 * h.binWidth();
  for (fit.iterations = 0; fit.iterations < maxIterations; ++fit.iterations) {
    std::fill(sumW.begin(), sumW.end(), 0.0);
    std::fill(sumX.begin(), sumX.end(), 0.0);
    double sumSq = 0.0;
    for (int b = 0; b < bins; ++b) {
      if (h.counts[b] == 0) continue;
      const double x = h.binCentre(b), n = static_cast<double>(h.counts[b]);
      double z = 0.0, best = -1e300;
      for (int k = 0; k < classes; ++k) {  // log-domain for small tails
        const double d = (x - fit.means[k]) / fit.sigma;
        post[k] = std::log(std::max(fit.weights[k], 1e-300)) - 0.5 * d * d;
        best = std::max(best, post[k]);
      }
      for (int k = 0; k < classes; ++k) z += post[k] = std::exp(post[k] - best);
      for (int k = 0; k < classes; ++k) {
        const double r = n * post[k] / z;
        sumW[k] += r;
        sumX[k] += r * x;
      }
    }
    double moved = 0.0;
    for (int k = 0; k < classes; ++k) {
      if (sumW[k] <= 1e-12 * total) continue;  // an empty class keeps its mean
      const double m = sumX[k] / sumW[k];
      moved = std::max(moved, std::abs(m - fit.means[k]));
      fit.means[k] = m;
      fit.weights[k] = sumW[k] / total;
    }
    for (int b = 0; b < bins; ++b) {
      if (h.counts[b] == 0) continue;
      const double x = h.binCentre(b), n = static_cast<double>(h.counts[b]);
      // Shared variance: each bin against its most probable class (hard assignment keeps
      // the update cheap and is what the thresholds use).
      int arg = 0;
      double best = -1e300;
      for (int k = 0; k < classes; ++k) {
        const double d = (x - fit.means[k]) / fit.sigma;
        const double s = std::log(std::max(fit.weights[k], 1e-300)) - 0.5 * d * d;
        if (s > best) { best = s; arg = k; }
      }
      sumSq += n * (x - fit.means[arg]) * (x - fit.means[arg]);
    }
    fit.sigma = std::max(std::sqrt(sumSq / total), minSigma);
    if (moved < 1e-6 * range) break;
  }
  // Keep classes ordered by mean.
  std::vector<int> order(classes);
  for (int k = 0; k < classes; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return fit.means[a] < fit.means[b]; });
  std::vector<double> m(classes), w(classes);
  for (int k = 0; k < classes; ++k) {
    m[k] = fit.means[order[k]];
    w[k] = fit.weights[order[k]];
  }
  fit.means = m;
  fit.weights = w;
  // Decision boundaries between neighbours: where w_k N(mu_k) = w_{k+1} N(mu_{k+1}).
  for (int k = 0; k + 1 < classes; ++k) {
    const double a = fit.means[k], b = fit.means[k + 1];
    double t = 0.5 * (a + b);
    if (b - a > 1e-12)
      t += fit.sigma * fit.sigma * std::log(std::max(fit.weights[k], 1e-300) /
                                            std::max(fit.weights[k + 1], 1e-300)) / (b - a);
    fit.thresholds.push_back(std::clamp(t, a, b));
  }
  return fit;
}

}  // namespace dsc
