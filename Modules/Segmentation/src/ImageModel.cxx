#include "dsc/segmentation/ImageModel.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"

namespace dsc {
namespace {

constexpr std::int64_t kMinTransitionVoxels = 1000;

struct Moments {
  double n = 0.0, sum = 0.0, sumSq = 0.0;
  void add(double v) {
    n += 1.0;
    sum += v;
    sumSq += v * v;
  }
  void add(const Moments& o) {
    n += o.n;
    sum += o.sum;
    sumSq += o.sumSq;
  }
  double mean() const { return sum / n; }
  double meanSq() const { return sumSq / n; }
};

}  // namespace

ImageModelEstimate estimateImageModel(const FloatVolume& image, const std::vector<std::uint8_t>& classes,
                                      int classCount) {
  if (classCount < 1 || classCount > 255) throw ParameterError("class count must be in 1..255");
  if (classes.size() != image.voxels.size()) throw ParameterError("one class per voxel expected");
  const auto& size = image.geometry.size;
  const std::size_t nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]),
                    nz = static_cast<std::size_t>(size[2]);
  const std::size_t stride[3] = {1, nx, nx * ny};
  const std::size_t K = static_cast<std::size_t>(classCount);

  // One pass: the voxels inside one class (the voxel and its 6 neighbours agree, border
  // voxels left out), and the voxels between two classes along an axis, per unordered
  // class pair. On all threads, a few slices at a time, the sums joined in slice order:
  // the chunks depend on the image, not on the thread count.
  struct Sums {
    std::vector<Moments> inside, between;
  };
  const std::size_t n[3] = {nx, ny, nz};
  const std::size_t slicesPerChunk = std::max<std::size_t>(1, (std::size_t{1} << 18) / std::max<std::size_t>(1, nx * ny));
  const std::vector<Sums> parts = resultsInChunks<Sums>(nz, slicesPerChunk, [&](std::size_t k0, std::size_t k1) {
    Sums q;
    q.inside.assign(K, Moments{});
    q.between.assign(K * K, Moments{});
    for (std::size_t k = k0; k < k1; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t v = i + nx * (j + ny * k);
          const std::uint8_t c = classes[v];
          if (i > 0 && j > 0 && k > 0 && i + 1 < nx && j + 1 < ny && k + 1 < nz) {
            bool uniform = true;
            for (std::size_t s : stride) uniform = uniform && classes[v - s] == c && classes[v + s] == c;
            if (uniform && c < K) q.inside[c].add(image.voxels[v]);
          }
          const std::size_t at[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            if (at[a] < 2 || at[a] + 2 >= n[a]) continue;
            const std::size_t d = stride[a];
            const std::uint8_t lo = classes[v - d], hi = classes[v + d];
            // The voxel itself classed as one of the two (a third class between them is a
            // thin layer of another phase), and two voxels of each class on either side: a
            // layer one voxel thick, or a class boundary next to a step between two other
            // phases, puts values of a third phase among the transition's and pulls the
            // mixedness below what the image's sharpness gives.
            if (lo == hi || lo >= K || hi >= K || (c != lo && c != hi)) continue;
            if (classes[v - 2 * d] != lo || classes[v + 2 * d] != hi) continue;
            q.between[std::min(lo, hi) * K + std::max(lo, hi)].add(image.voxels[v]);
          }
        }
    return q;
  });
  std::vector<Moments> inside(K), between(K * K);
  for (const Sums& q : parts) {
    for (std::size_t c = 0; c < K; ++c) inside[c].add(q.inside[c]);
    for (std::size_t c = 0; c < K * K; ++c) between[c].add(q.between[c]);
  }

  ImageModelEstimate e;
  double pooled = 0.0, count = 0.0;
  std::vector<int> present;
  for (std::size_t c = 0; c < K; ++c) {
    if (inside[c].n < 2.0) continue;
    present.push_back(static_cast<int>(c));
    const double var = inside[c].meanSq() - inside[c].mean() * inside[c].mean();
    pooled += inside[c].n * std::max(var, 0.0);
    count += inside[c].n;
  }
  if (count > 0.0) e.noiseSigma = std::sqrt(pooled / count);
  for (std::size_t q = 1; q < present.size(); ++q) {
    const double gap = std::abs(inside[present[q]].mean() - inside[present[q - 1]].mean());
    e.minContrast = q == 1 ? gap : std::min(e.minContrast, gap);
  }

  double shortfall = 0.0, spread = 0.0;
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t b = a + 1; b < K; ++b) {
      const Moments& t = between[a * K + b];
      if (t.n < 1.0 || inside[a].n < 2.0 || inside[b].n < 2.0) continue;
      const double ma = inside[a].mean(), mb = inside[b].mean();
      // Classes closer than twice the noise may be one phase split by a threshold, whose
      // "transitions" are voxels near the threshold (a spread narrower than sharp), or
      // two phases too noisy to tell where their voxels belong.
      if (!(std::abs(ma - mb) > 0.0 && std::abs(ma - mb) >= 2.0 * e.noiseSigma)) continue;
      // A sharp image: each voxel is of a (with probability p) or of b, so its values
      // have the mean p ma + (1-p) mb and the second moment p E_a[v^2] + (1-p) E_b[v^2].
      const double p = std::clamp((t.mean() - mb) / (ma - mb), 0.0, 1.0);
      // Pairs whose voxels are almost all of one class (or outside the two means) measure
      // nothing: the two-point spread vanishes while the others' noise does not.
      if (p * (1.0 - p) < 0.05) continue;
      const double sharp = p * inside[a].meanSq() + (1.0 - p) * inside[b].meanSq();
      shortfall += t.n * (sharp - t.meanSq());
      spread += t.n * p * (1.0 - p) * (ma - mb) * (ma - mb);
      e.transitionVoxels += static_cast<std::int64_t>(t.n);
    }
  // A few hundred voxels measure noise (the five-phase phantom at variance 0.05: 3 of them,
  // at -0.18); a small image measures nothing.
  if (spread > 0.0 && e.transitionVoxels >= kMinTransitionVoxels) e.mixedness = shortfall / spread;
  return e;
}

}  // namespace dsc
