#include "dsc/orientation/StructureTensor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Eigenvalues>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

namespace {

constexpr std::size_t kGrain = 1 << 15;

}  // namespace

StructureTensorField structureTensor(const FloatVolume& image, double sigmaMm, double rhoMm,
                                     const std::function<void(double)>& progress) {
  if (!(std::isfinite(sigmaMm) && sigmaMm > 0.0)) throw ParameterError("the gradient scale sigma must be > 0 mm");
  if (!(std::isfinite(rhoMm) && rhoMm > 0.0)) throw ParameterError("the integration scale rho must be > 0 mm");
  const std::size_t n = image.geometry.voxelCount();
  if (n == 0 || image.voxels.size() != n) throw InputError("the image is empty");
  const auto& size = image.geometry.size;
  const auto& spacing = image.geometry.spacing;

  // A convolution's cost is that of its kernels' taps: the fraction done is counted in them.
  std::array<std::array<std::vector<double>, 3>, 3> derivativeTaps;
  std::array<std::vector<double>, 3> smooth;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double s = sigmaMm / spacing[static_cast<std::size_t>(b)];
      derivativeTaps[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
          a == b ? gaussianDerivativeKernel(s) : gaussianKernel(s);
    }
  for (int b = 0; b < 3; ++b) smooth[static_cast<std::size_t>(b)] = gaussianKernel(rhoMm / spacing[static_cast<std::size_t>(b)]);
  auto tapsOf = [](const std::array<std::vector<double>, 3>& taps) {
    return static_cast<double>(taps[0].size() + taps[1].size() + taps[2].size());
  };
  double total = 6.0 * tapsOf(smooth), done = 0.0;
  for (const auto& taps : derivativeTaps) total += tapsOf(taps);
  auto advance = [&](const std::array<std::vector<double>, 3>& taps) {
    done += tapsOf(taps);
    if (progress) progress(std::min(1.0, done / total));
  };

  std::array<std::vector<float>, 3> gradient;
  std::vector<float> tmp(n);
  for (int a = 0; a < 3; ++a) {
    const auto& taps = derivativeTaps[static_cast<std::size_t>(a)];
    auto& g = gradient[static_cast<std::size_t>(a)];
    g.resize(n);
    if (size[static_cast<std::size_t>(a)] < 2) {  // no derivative along a flat axis
      std::fill(g.begin(), g.end(), 0.0f);
      advance(taps);
      continue;
    }
    convolveSeparable(image.voxels, g, tmp, size, taps);
    const float perMm = static_cast<float>(1.0 / spacing[static_cast<std::size_t>(a)]);
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) g[v] *= perMm;
    });
    advance(taps);
  }

  StructureTensorField out;
  out.geometry = image.geometry;
  out.tensors.resize(n);
  constexpr int kPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  std::vector<float> product(n), smoothed(n);
  for (int c = 0; c < 6; ++c) {
    const auto& ga = gradient[static_cast<std::size_t>(kPairs[c][0])];
    const auto& gb = gradient[static_cast<std::size_t>(kPairs[c][1])];
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) product[v] = ga[v] * gb[v];
    });
    convolveSeparable(product, smoothed, tmp, size, smooth);
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) out.tensors[v][static_cast<std::size_t>(c)] = smoothed[v];
    });
    advance(smooth);
  }
  return out;
}

TensorEigen tensorEigen(const SymmetricTensor& s) {
  Eigen::Matrix3d m;
  m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(m);
  TensorEigen out;
  for (int i = 0; i < 3; ++i) out.values[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);
  const Eigen::Vector3d u = solver.eigenvectors().col(0);
  const double norm = u.norm();
  if (norm > 0.0 && std::isfinite(norm))
    for (int i = 0; i < 3; ++i) out.smallest[static_cast<std::size_t>(i)] = u(i) / norm;
  return out;
}

}  // namespace dsc
