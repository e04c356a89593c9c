// The Gaussian flattened onto a plane: it keeps a constant, its second moments are the
// plane's covariance for tilted normals and anisotropic voxels, it is the separable
// Gaussian when the normal is an axis, bad kernels are refused, and the result does not
// depend on the thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/PlanarGaussian.h"
#include "dsc/image/SeparableFilter.h"

namespace {

using Vec = std::array<double, 3>;

std::size_t indexOf(const std::array<int, 3>& size, int i, int j, int k) {
  return (static_cast<std::size_t>(k) * static_cast<std::size_t>(size[1]) + static_cast<std::size_t>(j)) *
             static_cast<std::size_t>(size[0]) +
         static_cast<std::size_t>(i);
}

Vec unit(const Vec& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

// The response to a unit impulse at the grid's centre: its mean (mm from the centre) and
// covariance (mm^2).
struct Moments {
  Vec mean{};
  std::array<std::array<double, 3>, 3> covariance{};
  double mass = 0.0;
};

Moments impulseMoments(const std::array<int, 3>& size, const Vec& spacing, const dsc::PlanarKernel& kernel) {
  std::vector<float> in(static_cast<std::size_t>(size[0]) * size[1] * size[2], 0.0f), out, tmp;
  const int c[3] = {size[0] / 2, size[1] / 2, size[2] / 2};
  in[indexOf(size, c[0], c[1], c[2])] = 1.0f;
  dsc::convolvePlanarGaussian(in, out, tmp, size, spacing, kernel);
  Moments m;
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < size[2]; ++k)
      for (int j = 0; j < size[1]; ++j)
        for (int i = 0; i < size[0]; ++i) {
          const double w = out[indexOf(size, i, j, k)];
          const Vec x{(i - c[0]) * spacing[0], (j - c[1]) * spacing[1], (k - c[2]) * spacing[2]};
          if (pass == 0) {
            m.mass += w;
            for (int a = 0; a < 3; ++a) m.mean[a] += w * x[a];
          } else {
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) m.covariance[a][b] += w * (x[a] - m.mean[a]) * (x[b] - m.mean[b]);
          }
          if (pass == 0 && i == size[0] - 1 && j == size[1] - 1 && k == size[2] - 1)
            for (double& x0 : m.mean) x0 /= m.mass;
        }
  return m;
}

double quadratic(const Moments& m, const Vec& u) {
  double q = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) q += u[a] * m.covariance[a][b] * u[b];
  return q;
}

}  // namespace

TEST(PlanarGaussian, KeepsAConstant) {
  const std::array<int, 3> size{20, 17, 23};
  const std::vector<float> in(static_cast<std::size_t>(20 * 17 * 23), 0.75f);
  std::vector<float> out, tmp;
  dsc::convolvePlanarGaussian(in, out, tmp, size, {1.0, 0.7, 1.3}, {{0.3, -0.95, 0.05}, 6.0, 1.5});
  ASSERT_EQ(out.size(), in.size());
  for (const float v : out) ASSERT_NEAR(v, 0.75f, 1e-5f);
}

// The impulse response's covariance is across^2 n n^T + along^2 (I - n n^T), within 3 % and
// the interpolation's share: at most 3/4 voxel^2 along the axis most aligned with the normal.
TEST(PlanarGaussian, MomentsAreThePlanesCovariance) {
  const double along = 5.0, across = 1.5;
  // Strongly anisotropic voxels too, where the lattice directions of the plane are not the
  // axes' (Selling's reduction has work to do).
  for (const Vec& spacing : {Vec{1.0, 1.0, 1.0}, Vec{0.8, 1.0, 1.25}, Vec{1.0, 1.0, 3.0}, Vec{1.0, 1.0, 0.3}})
    for (const Vec& normal : {Vec{0, 0, 1}, Vec{0.3, -0.95, 0.05}, Vec{1, 1, 1}, Vec{-0.5, 0.2, 0.9}, Vec{1, 0.5, 0.4}}) {
      SCOPED_TRACE(::testing::Message() << "normal " << normal[0] << "," << normal[1] << "," << normal[2] << " spacing "
                                        << spacing[0] << "," << spacing[1] << "," << spacing[2]);
      std::array<int, 3> size{};  // five standard deviations each side
      for (std::size_t a = 0; a < 3; ++a) size[a] = 2 * static_cast<int>(std::ceil(5.0 * along / spacing[a])) + 1;
      const Moments m = impulseMoments(size, spacing, {normal, along, across});
      EXPECT_NEAR(m.mass, 1.0, 1e-5);
      for (const double x : m.mean) EXPECT_NEAR(x, 0.0, 1e-3);
      const Vec n = unit(normal);
      // Two unit directions in the plane and one between them.
      const Vec helper = std::abs(n[0]) < 0.8 ? Vec{1, 0, 0} : Vec{0, 1, 0};
      const Vec e1 = unit({n[1] * helper[2] - n[2] * helper[1], n[2] * helper[0] - n[0] * helper[2],
                           n[0] * helper[1] - n[1] * helper[0]});
      const Vec e2{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
      const Vec diagonal = unit({e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2]});
      // The interpolation's extra variance along the followed axis a, in mm^2 (an upper bound).
      std::size_t a = 0;
      for (std::size_t i = 1; i < 3; ++i)
        if (std::abs(spacing[i] * n[i]) > std::abs(spacing[a] * n[a])) a = i;
      const auto extra = [&](const Vec& e) { return 0.75 * spacing[a] * spacing[a] * e[a] * e[a]; };
      for (const Vec& e : {e1, e2, diagonal}) {
        EXPECT_GE(std::sqrt(quadratic(m, e)), 0.97 * along);
        EXPECT_LE(std::sqrt(quadratic(m, e)), 1.03 * std::sqrt(along * along + extra(e)));
      }
      EXPECT_GE(std::sqrt(quadratic(m, n)), 0.97 * across);
      EXPECT_LE(std::sqrt(quadratic(m, n)), 1.03 * std::sqrt(across * across + extra(n)));
    }
}

TEST(PlanarGaussian, AnAxisNormalIsTheSeparableGaussian) {
  const std::array<int, 3> size{30, 28, 26};
  std::vector<float> in(static_cast<std::size_t>(30 * 28 * 26)), out, tmp, reference, tmp2;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (float& v : in) v = uniform(rng);
  dsc::convolvePlanarGaussian(in, out, tmp, size, {1.0, 1.0, 1.0}, {{0, 1, 0}, 3.0, 1.0});
  // The across scale on every axis, then the rest, sqrt(3^2 - 1^2), along the two in-plane axes.
  std::array<std::vector<double>, 3> across{dsc::gaussianKernel(1.0), dsc::gaussianKernel(1.0), dsc::gaussianKernel(1.0)};
  std::vector<float> first;
  dsc::convolveSeparable(in, first, tmp2, size, across);
  std::array<std::vector<double>, 3> rest{dsc::gaussianKernel(std::sqrt(8.0)), {}, dsc::gaussianKernel(std::sqrt(8.0))};
  dsc::convolveSeparable(first, reference, tmp2, size, rest);
  double worst = 0.0;
  for (std::size_t v = 0; v < out.size(); ++v) worst = std::max(worst, static_cast<double>(std::abs(out[v] - reference[v])));
  EXPECT_LT(worst, 1e-5);
}

TEST(PlanarGaussian, BadKernelsAreRefused) {
  const std::array<int, 3> size{5, 5, 5};
  const std::vector<float> in(125, 1.0f);
  std::vector<float> out, tmp;
  const auto refused = [&](const dsc::PlanarKernel& k) {
    EXPECT_THROW(dsc::convolvePlanarGaussian(in, out, tmp, size, {1, 1, 1}, k), dsc::ParameterError);
  };
  refused({{0, 0, 0}, 3.0, 1.0});
  refused({{std::nan(""), 0, 1}, 3.0, 1.0});
  refused({{0, 0, 1}, 3.0, 0.0});
  refused({{0, 0, 1}, 1.0, 2.0});  // across wider than along
  refused({{0, 0, 1}, std::numeric_limits<double>::infinity(), 1.0});
  refused({{0, 0, 1}, std::nan(""), 1.0});
  refused({{0, 0, 1}, 64.5, 1.0});  // wider than kMaxGaussianScaleVoxels
  EXPECT_THROW(dsc::convolvePlanarGaussian(in, out, tmp, size, {1, 0, 1}, {{0, 0, 1}, 3.0, 1.0}), dsc::ParameterError);
  EXPECT_THROW(dsc::convolvePlanarGaussian(in, out, tmp, {5, 5, 4}, {1, 1, 1}, {{0, 0, 1}, 3.0, 1.0}),
               dsc::ParameterError);  // in does not fill the grid
  dsc::convolvePlanarGaussian(in, out, tmp, size, {1, 1, 1}, {{0, 0, 1}, dsc::kMaxGaussianScaleVoxels, 1.0});
  // A single voxel, and along = across (the separable part alone), are fine.
  const std::vector<float> one{2.0f};
  dsc::convolvePlanarGaussian(one, out, tmp, {1, 1, 1}, {1, 1, 1}, {{0.2, 0.3, 1}, 3.0, 1.0});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out[0], 2.0f);
  dsc::convolvePlanarGaussian(in, out, tmp, size, {1, 1, 1}, {{0.2, 0.3, 1}, 2.0, 2.0});
  EXPECT_NEAR(out[62], 1.0f, 1e-6f);
}

TEST(PlanarGaussian, IdenticalForAnyThreadCount) {
  const std::array<int, 3> size{33, 29, 31};
  std::vector<float> in(static_cast<std::size_t>(33 * 29 * 31));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (float& v : in) v = uniform(rng);
  std::vector<std::vector<float>> results;
  for (const int threads : {1, 2, 4})
    dsc::withThreads(threads, [&] {
      std::vector<float> out, tmp;
      dsc::convolvePlanarGaussian(in, out, tmp, size, {1.0, 0.9, 1.1}, {{0.4, 0.3, -0.87}, 7.0, 2.0});
      results.push_back(out);
    });
  EXPECT_EQ(results[1], results[0]);
  EXPECT_EQ(results[2], results[0]);
}
