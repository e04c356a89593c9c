#include "dsc/image/PlanarGaussian.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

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

// A normalised Gaussian of `variance` (steps^2). Below one step^2 a sampled Gaussian falls
// short of its variance; [v/2, 1 - v, v/2] has it exactly.
std::vector<double> gaussianOfVariance(double variance) {
  if (variance < 1.0) return {0.5 * variance, 1.0 - variance, 0.5 * variance};
  return gaussianKernel(std::sqrt(variance));
}

// The taps of a Gaussian of `variance` (in steps^2) along the lattice direction `step`:
// whole steps along the two axes other than `a`, and along `a` the fractional position
// shared by linear interpolation between its two neighbouring voxels (which adds at most
// a quarter voxel^2 of variance along `a`).
std::vector<Tap> lineTaps(double variance, const std::array<int, 3>& step, int a, double stepAlongA) {
  std::vector<Tap> taps;
  const std::vector<double> w = gaussianOfVariance(variance);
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
  const std::size_t rowLength = static_cast<std::size_t>(nx), plane = rowLength * static_cast<std::size_t>(ny);
  parallelFor(static_cast<std::size_t>(nz), 1, [&](std::size_t kBegin, std::size_t kEnd) {
    std::vector<double> acc(rowLength);
    for (std::size_t kk = kBegin; kk < kEnd; ++kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < ny; ++j) {
        std::fill(acc.begin(), acc.end(), 0.0);
        for (const Tap& tap : taps) {
          const int sj = std::clamp(j + tap.offset[1], 0, ny - 1), sk = std::clamp(k + tap.offset[2], 0, nz - 1);
          const float* src =
              in.data() + static_cast<std::size_t>(sk) * plane + static_cast<std::size_t>(sj) * rowLength;
          const int dx = tap.offset[0];
          const double w = tap.weight;
          const int first = std::clamp(-dx, 0, nx), last = std::clamp(nx - dx, first, nx);  // x + dx inside
          for (int i = 0; i < first; ++i) acc[static_cast<std::size_t>(i)] += w * src[0];
          for (int i = first; i < last; ++i) acc[static_cast<std::size_t>(i)] += w * src[i + dx];
          for (int i = last; i < nx; ++i) acc[static_cast<std::size_t>(i)] += w * src[nx - 1];
        }
        float* dst = out.data() + static_cast<std::size_t>(k) * plane + static_cast<std::size_t>(j) * rowLength;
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
  if (!(std::isfinite(length) && length > 0.0))
    throw ParameterError("planar Gaussian: the normal must be finite and not zero");
  for (std::size_t a = 0; a < 3; ++a)
    if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0) || size[a] < 1)
      throw ParameterError("planar Gaussian: the grid needs at least one voxel and a spacing > 0 along every axis");
  const std::size_t count =
      static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  if (in.size() != count)
    throw ParameterError("planar Gaussian: the input does not hold the grid's voxels");
  const double smallest = std::min({spacing[0], spacing[1], spacing[2]});
  if (!(std::isfinite(kernel.alongMm) && std::isfinite(kernel.acrossMm) && kernel.acrossMm > 0.0 &&
        kernel.alongMm >= kernel.acrossMm && kernel.alongMm <= widestGaussianScaleMm(spacing) &&
        kernel.acrossMm >= 1e-6 * smallest))
    throw ParameterError("planar Gaussian: the scales must be finite with 0 < across <= along <= " +
                         std::to_string(static_cast<int>(kMaxGaussianScaleVoxels)) + " voxel lengths");

  // Across: isotropic, separable.
  std::array<std::vector<double>, 3> across;
  for (std::size_t a = 0; a < 3; ++a) {
    const double voxels = kernel.acrossMm / spacing[a];
    across[a] = gaussianOfVariance(voxels * voxels);
  }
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
  // the plane: a step (p, q) along (b, c) moves by alpha p + beta q along a.
  std::size_t a = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(grid[i]) > std::abs(grid[a])) a = i;
  const std::size_t b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;
  const double alpha = -grid[b] / grid[a], beta = -grid[c] / grid[a];
  // The plane's covariance is fixed by its (b, c) block D, positive definite (the null
  // direction has a part along a). Selling's decomposition writes it as three lattice
  // directions with non-negative variances: for a superbase v0 + v1 + v2 = 0 of Z^2 with
  // v_i^T D v_j <= 0 (reached by Selling's reduction), D = sum over pairs i < j of
  // -(v_i^T D v_j) w w^T, w the third vector turned by 90 degrees.
  const double d00 = covariance(b, b), d11 = covariance(c, c), d01 = covariance(b, c);
  const auto form = [&](const std::array<int, 2>& u, const std::array<int, 2>& v) {
    return u[0] * (d00 * v[0] + d01 * v[1]) + u[1] * (d01 * v[0] + d11 * v[1]);
  };
  std::array<std::array<int, 2>, 3> base{{{1, 0}, {0, 1}, {-1, -1}}};
  for (int round = 0; round < 64; ++round) {  // each step lowers sum |v_i|_D^2; few are needed
    bool reduced = true;
    for (int i = 0; i < 3 && reduced; ++i)
      for (int j = i + 1; j < 3 && reduced; ++j)
        if (form(base[i], base[j]) > 1e-12 * (d00 + d11)) {
          const int k = 3 - i - j;
          base[k] = {base[i][0] - base[j][0], base[i][1] - base[j][1]};
          base[i] = {-base[i][0], -base[i][1]};
          reduced = false;
        }
    if (reduced) break;
  }
  constexpr double kNegligible = 1e-4;  // voxels^2: below, a line adds nothing
  resizeOnHugePages(tmp, in.size());  // the separable pass may have left it alone (a single voxel)
  std::vector<float>* src = &out;
  std::vector<float>* dst = &tmp;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const double variance = -form(base[i], base[j]);
      if (!(variance > kNegligible)) continue;
      const std::array<int, 2>& third = base[3 - i - j];
      const int p = -third[1], q = third[0];  // turned by 90 degrees
      std::array<int, 3> step{};
      step[b] = p;
      step[c] = q;
      convolveTaps(*src, *dst, size, lineTaps(variance, step, static_cast<int>(a), alpha * p + beta * q));
      std::swap(src, dst);
    }
  if (src != &out) out.swap(tmp);
}

}  // namespace dsc
