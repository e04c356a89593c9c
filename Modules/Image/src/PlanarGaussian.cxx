#include "dsc/image/PlanarGaussian.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "dsc/Error.h"
#include "dsc/HugePages.h"
#include "dsc/Parallel.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

namespace {

// One weighted offset of a sparse kernel, in voxels.
struct Tap {
  std::array<int, 3> offset;
  double weight;
};

// The taps of a Gaussian of `variance` (in steps^2) along the lattice direction `step`:
// whole steps along the two axes other than `a`, and along `a` the fractional position
// shared by linear interpolation between its two neighbouring voxels.
std::vector<Tap> lineTaps(double variance, const std::array<int, 3>& step, int a, double stepAlongA) {
  std::vector<Tap> taps;
  const std::vector<double> w = gaussianKernel(std::sqrt(variance));
  const int radius = static_cast<int>(w.size() / 2);
  for (int t = -radius; t <= radius; ++t) {
    const double position = t * stepAlongA;
    const double below = std::floor(position);
    const double f = position - below;
    std::array<int, 3> o{t * step[0], t * step[1], t * step[2]};
    o[static_cast<std::size_t>(a)] = static_cast<int>(below);
    const double wt = w[static_cast<std::size_t>(t + radius)];
    if (1.0 - f > 0.0) taps.push_back({o, wt * (1.0 - f)});
    if (f > 0.0) {
      ++o[static_cast<std::size_t>(a)];
      taps.push_back({o, wt * f});
    }
  }
  return taps;
}

// out[v] = sum of w in[v + offset] over the taps, each coordinate clamped into the grid,
// accumulated in tap order: a row of x at a time, split where the clamping along x applies.
void convolveTaps(const std::vector<float>& in, std::vector<float>& out, const std::array<int, 3>& size,
                  const std::vector<Tap>& taps) {
  const int nx = size[0], ny = size[1], nz = size[2];
  const std::size_t plane = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  parallelFor(static_cast<std::size_t>(nz), 1, [&](std::size_t kBegin, std::size_t kEnd) {
    std::vector<double> acc(static_cast<std::size_t>(nx));
    for (std::size_t kk = kBegin; kk < kEnd; ++kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < ny; ++j) {
        std::fill(acc.begin(), acc.end(), 0.0);
        for (const Tap& tap : taps) {
          const int sj = std::clamp(j + tap.offset[1], 0, ny - 1), sk = std::clamp(k + tap.offset[2], 0, nz - 1);
          const float* src = in.data() + static_cast<std::size_t>(sk) * plane + static_cast<std::size_t>(sj) * nx;
          const int dx = tap.offset[0];
          const double w = tap.weight;
          const int first = std::clamp(-dx, 0, nx), last = std::clamp(nx - dx, first, nx);  // x + dx inside
          for (int i = 0; i < first; ++i) acc[static_cast<std::size_t>(i)] += w * src[0];
          for (int i = first; i < last; ++i) acc[static_cast<std::size_t>(i)] += w * src[i + dx];
          for (int i = last; i < nx; ++i) acc[static_cast<std::size_t>(i)] += w * src[nx - 1];
        }
        float* dst = out.data() + static_cast<std::size_t>(k) * plane + static_cast<std::size_t>(j) * nx;
        for (int i = 0; i < nx; ++i) dst[i] = static_cast<float>(acc[static_cast<std::size_t>(i)]);
      }
    }
  });
}

}  // namespace

void convolvePlanarGaussian(const std::vector<float>& in, std::vector<float>& out, std::vector<float>& tmp,
                            const std::array<int, 3>& size, const std::array<double, 3>& spacing,
                            const PlanarKernel& kernel) {
  const auto& n = kernel.normal;
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(std::isfinite(length) && length > 0.0)) throw ParameterError("planar Gaussian: the normal must be finite and not zero");
  if (!(std::isfinite(kernel.alongMm) && std::isfinite(kernel.acrossMm) && kernel.acrossMm > 0.0 &&
        kernel.alongMm >= kernel.acrossMm))
    throw ParameterError("planar Gaussian: the scales must be finite with 0 < across <= along");

  // Across: isotropic, separable.
  std::array<std::vector<double>, 3> across;
  for (std::size_t a = 0; a < 3; ++a) across[a] = gaussianKernel(kernel.acrossMm / spacing[a]);
  convolveSeparable(in, out, tmp, size, across);
  const double rest = kernel.alongMm * kernel.alongMm - kernel.acrossMm * kernel.acrossMm;
  if (!(rest > 0.0)) return;

  // The in-plane rest in voxel units: C = rest S^-1 (I - m m^T) S^-1 (S the spacing, m the
  // unit normal); its null direction, the normal on the voxel grid, is S m.
  std::array<double, 3> m{n[0] / length, n[1] / length, n[2] / length}, grid{};
  for (std::size_t i = 0; i < 3; ++i) grid[i] = spacing[i] * m[i];
  const auto covariance = [&](std::size_t i, std::size_t j) {
    return rest * ((i == j ? 1.0 : 0.0) - m[i] * m[j]) / (spacing[i] * spacing[j]);
  };
  // Whole steps along the two axes b, c least aligned with the normal; the third, a, follows
  // the plane: moving by one along b moves by alpha along a.
  std::size_t a = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(grid[i]) > std::abs(grid[a])) a = i;
  const std::size_t b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;
  const double alpha = -grid[b] / grid[a], beta = -grid[c] / grid[a];
  // The plane's covariance is fixed by its (b, c) block: variances g1, g2 along the
  // steps e_b and e_c and g3 along e_b + s e_c, with s the sign of the block's coupling.
  const double cbb = covariance(b, b), ccc = covariance(c, c), cbc = covariance(b, c);
  const int s = cbc < 0.0 ? -1 : 1;
  const double g3 = std::abs(cbc), g1 = std::max(0.0, cbb - g3), g2 = std::max(0.0, ccc - g3);
  struct Line {
    double variance;
    std::array<int, 3> step;
    double alongA;
  };
  std::array<int, 3> eb{}, ec{}, ebc{};
  eb[b] = 1;
  ec[c] = 1;
  ebc[b] = 1;
  ebc[c] = s;
  const Line lines[3] = {{g1, eb, alpha}, {g2, ec, beta}, {g3, ebc, alpha + s * beta}};
  constexpr double kNegligible = 1e-4;  // voxels^2: below, a line adds nothing
  std::vector<float>* src = &out;
  std::vector<float>* dst = &tmp;
  for (const Line& line : lines) {
    if (!(line.variance > kNegligible)) continue;
    resizeOnHugePages(*dst, in.size());
    convolveTaps(*src, *dst, size, lineTaps(line.variance, line.step, static_cast<int>(a), line.alongA));
    std::swap(src, dst);
  }
  if (src != &out) out.swap(tmp);
}

}  // namespace dsc
