// Nonlinear diffusion: noise averaged away in flat regions, steps and thin layers kept
// where a Gaussian of one voxel halves them; deterministic for any thread count.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/EdgePreservingDiffusion.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/phantom/GaussianNoise.h"

namespace {

// A 2-voxel bright layer (x = 15, 16) of 0.8 in a 0.5 background, with noise.
dsc::FloatVolume layerVolume(double variance) {
  dsc::FloatVolume v;
  v.geometry.size = {32, 24, 24};
  v.voxels.assign(v.geometry.voxelCount(), 0.5f);
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 15; i <= 16; ++i) v.voxels[v.linearIndex(i, j, k)] = 0.8f;
  dsc::addGaussianNoise(v, variance, 7);
  return v;
}

double meanOverX(const dsc::FloatVolume& v, int i) {
  double s = 0.0;
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j) s += v.voxels[v.linearIndex(i, j, k)];
  return s / (24.0 * 24.0);
}

double stdOverX(const dsc::FloatVolume& v, int i) {
  const double m = meanOverX(v, i);
  double s = 0.0;
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j) s += std::pow(v.voxels[v.linearIndex(i, j, k)] - m, 2);
  return std::sqrt(s / (24.0 * 24.0));
}

// One explicit step of the scheme, voxel by voxel, every neighbour tested against the
// border: the definition the filter's faster loops must reproduce bit for bit.
std::vector<float> referenceStep(const dsc::FloatVolume& v, double invK2, double dt) {
  const auto& n = v.geometry.size;
  const auto& h = v.geometry.spacing;
  std::vector<float> out(v.voxels.size());
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double c = v.voxels[v.linearIndex(i, j, k)];
        double flux = 0.0;
        for (int a = 0; a < 3; ++a)
          for (int side : {-1, 1}) {
            int q[3] = {i, j, k};
            q[a] += side;
            if (q[a] < 0 || q[a] >= n[a]) continue;
            const double d = v.voxels[v.linearIndex(q[0], q[1], q[2])] - c, g = d / h[a];
            flux += 1.0 / (h[a] * h[a]) * d / (1.0 + g * g * invK2);
          }
        out[v.linearIndex(i, j, k)] = static_cast<float>(c + dt * flux);
      }
  return out;
}

// K as the filter defines it: the conductance times the mean absolute difference between
// neighbours along each axis, per mm, summed per z slice and then over the slices.
double referenceK(const dsc::FloatVolume& v, double conductance) {
  const auto& n = v.geometry.size;
  const auto& h = v.geometry.spacing;
  double sum = 0.0, count = 0.0;
  for (int k = 0; k < n[2]; ++k) {
    double s = 0.0, c = 0.0;
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int a = 0; a < 3; ++a) {
          int q[3] = {i, j, k};
          if (++q[a] >= n[a]) continue;
          s += std::abs(v.voxels[v.linearIndex(q[0], q[1], q[2])] - v.voxels[v.linearIndex(i, j, k)]) / h[a];
          c += 1.0;
        }
    sum += s;
    count += c;
  }
  return conductance * sum / count;
}

}  // namespace

TEST(EdgePreservingDiffusion, EqualsTheVoxelByVoxelSchemeOnAnyShape) {
  // Axes of 1, 2 and 3 voxels (all border), anisotropic voxels, and a volume with an
  // interior: each step equals the reference bit for bit.
  const std::array<std::array<int, 3>, 5> shapes = {{{1, 5, 4}, {2, 3, 7}, {3, 3, 3}, {9, 1, 6}, {13, 11, 10}}};
  for (const auto& size : shapes) {
    dsc::FloatVolume v;
    v.geometry.size = size;
    v.geometry.spacing = {0.7, 1.3, 2.1};
    v.voxels.assign(v.geometry.voxelCount(), 0.5f);
    dsc::addGaussianNoise(v, 0.02, 11);
    dsc::DiffusionParameters p;
    p.iterations = 3;
    const dsc::FloatVolume d = dsc::edgePreservingDiffusion(v, p);
    const double K = referenceK(v, p.conductance);
    const double hMin = 0.7;
    dsc::FloatVolume r = v;
    for (int it = 0; it < p.iterations; ++it) r.voxels = referenceStep(r, 1.0 / (K * K), p.timeStep * hMin * hMin);
    EXPECT_EQ(d.voxels, r.voxels) << size[0] << "x" << size[1] << "x" << size[2];
  }
}

TEST(EdgePreservingDiffusion, KeepsAThinLayerAndRemovesNoise) {
  const dsc::FloatVolume noisy = layerVolume(0.01);  // sigma 0.1, the layer 3 sigmas up
  const dsc::FloatVolume d = dsc::edgePreservingDiffusion(noisy);
  const dsc::FloatVolume g = dsc::gaussianBlur(noisy, 1.0);
  const double contrastD = meanOverX(d, 15) - meanOverX(d, 5);
  const double contrastG = meanOverX(g, 15) - meanOverX(g, 5);
  EXPECT_GT(contrastD, 0.2);   // of 0.3
  EXPECT_LT(contrastG, 0.2);   // the Gaussian spreads the layer
  EXPECT_LT(stdOverX(d, 5), 0.5 * stdOverX(noisy, 5));  // flat region: noise at least halved
}

TEST(EdgePreservingDiffusion, ConstantImageAndZeroIterationsAreCopies) {
  dsc::FloatVolume c;
  c.geometry.size = {8, 8, 8};
  c.voxels.assign(512, 0.25f);
  EXPECT_EQ(dsc::edgePreservingDiffusion(c).voxels, c.voxels);
  const dsc::FloatVolume noisy = layerVolume(0.01);
  dsc::DiffusionParameters p;
  p.iterations = 0;
  EXPECT_EQ(dsc::edgePreservingDiffusion(noisy, p).voxels, noisy.voxels);
}

TEST(EdgePreservingDiffusion, TheSameForAnyThreadCount) {
  const dsc::FloatVolume noisy = layerVolume(0.03);
  dsc::FloatVolume one, two, four;
  dsc::withThreads(1, [&] { one = dsc::edgePreservingDiffusion(noisy); });
  dsc::withThreads(2, [&] { two = dsc::edgePreservingDiffusion(noisy); });
  dsc::withThreads(4, [&] { four = dsc::edgePreservingDiffusion(noisy); });
  EXPECT_EQ(one.voxels, two.voxels);
  EXPECT_EQ(one.voxels, four.voxels);
}

// afterStep comes once per step and changes nothing.
TEST(EdgePreservingDiffusion, CallsAfterStepOncePerStep) {
  const dsc::FloatVolume noisy = layerVolume(0.03);
  dsc::DiffusionParameters p;
  int steps = 0;
  p.afterStep = [&] { ++steps; };
  EXPECT_EQ(dsc::edgePreservingDiffusion(noisy, p).voxels, dsc::edgePreservingDiffusion(noisy).voxels);
  EXPECT_EQ(steps, p.iterations);
}

TEST(EdgePreservingDiffusion, RefusesUnstableOrAbsurdParameters) {
  const dsc::FloatVolume v = layerVolume(0.0);
  dsc::DiffusionParameters p;
  p.timeStep = 0.2;  // above 1/6
  EXPECT_THROW(dsc::edgePreservingDiffusion(v, p), dsc::ParameterError);
  p = {};
  p.conductance = 0.0;
  EXPECT_THROW(dsc::edgePreservingDiffusion(v, p), dsc::ParameterError);
  p = {};
  p.iterations = -1;
  EXPECT_THROW(dsc::edgePreservingDiffusion(v, p), dsc::ParameterError);
}
