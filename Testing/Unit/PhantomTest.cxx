// Phantom geometry, ground truth and noise model.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "dsc/Error.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/GaussianNoise.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/phantom/LayersPhantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rotation about z by 30 degrees, then about x by 20 degrees (row-major).
std::array<double, 9> rotation() {
  const double a = kPi / 6, b = kPi / 9;
  const double rz[9] = {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
  const double rx[9] = {1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b)};
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i * 3 + j] += rx[i * 3 + k] * rz[k * 3 + j];
  return r;
}

dsc::Point3 voxelCentre(const dsc::ImageGeometry& g, int i, int j, int k) {
  const double l[3] = {i * g.spacing[0], j * g.spacing[1], k * g.spacing[2]};
  dsc::Point3 p{};
  for (int r = 0; r < 3; ++r) p[r] = g.origin[r] + g.direction[r * 3] * l[0] + g.direction[r * 3 + 1] * l[1] + g.direction[r * 3 + 2] * l[2];
  return p;
}

double labelVolume(const dsc::LabelVolume& labels, int label) {
  std::size_t n = 0;
  for (const auto v : labels.voxels) n += v == label;
  const auto& s = labels.geometry.spacing;
  return static_cast<double>(n) * s[0] * s[1] * s[2];
}

}  // namespace

TEST(Shapes, SignedDistancesAreExact) {
  const dsc::Ball ball{{1, 2, 3}, 2.0};
  EXPECT_DOUBLE_EQ(dsc::signedDistance(ball, {1, 2, 3}), -2.0);
  EXPECT_DOUBLE_EQ(dsc::signedDistance(ball, {4, 2, 3}), 1.0);
  const dsc::Cuboid box{{0, 0, 0}, {1, 2, 3}};
  EXPECT_DOUBLE_EQ(dsc::signedDistance(box, {0, 0, 0}), -1.0);
  EXPECT_DOUBLE_EQ(dsc::signedDistance(box, {2, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(dsc::signedDistance(box, {4, 6, 0}), 5.0);  // corner region: (3,4) -> 5
  const dsc::Torus torus{{0, 0, 0}, {0, 0, 1}, 3.0, 1.0};
  EXPECT_DOUBLE_EQ(dsc::signedDistance(torus, {3, 0, 0}), -1.0);
  EXPECT_DOUBLE_EQ(dsc::signedDistance(torus, {0, 0, 0}), 2.0);  // centre of the hole
  EXPECT_DOUBLE_EQ(dsc::signedDistance(torus, {0, 3, 2}), 1.0);
  EXPECT_NEAR(dsc::shapeVolume(torus), 2 * kPi * kPi * 3.0, 1e-12);
}

TEST(Phantom, BallVolumeMatchesAnalyticVolume) {
  dsc::ImageGeometry g;
  g.size = {64, 64, 64};
  const dsc::Point3 centre{31.7, 32.2, 31.9};
  dsc::Phantom phantom(g.origin, g.direction, 2);
  phantom.addShape(dsc::Ball{centre, 20.0}, 1);
  const auto v = dsc::rasterizePhantom(phantom, g, {0.0, 1.0});
  const double exact = 4.0 / 3.0 * kPi * 20.0 * 20.0 * 20.0;
  EXPECT_NEAR(labelVolume(v.labels, 1), exact, 0.01 * exact);
  EXPECT_NEAR(labelVolume(v.labels, 0), 64.0 * 64 * 64 - exact, 0.01 * exact);
}

TEST(Phantom, BallVolumeInRotatedAnisotropicVolume) {
  dsc::ImageGeometry g;
  g.size = {60, 50, 40};
  g.spacing = {0.8, 1.0, 1.25};
  g.origin = {-12.5, 40.0, 7.0};
  g.direction = rotation();
  dsc::Phantom phantom(g.origin, g.direction, 3);
  phantom.addShape(dsc::Ball{{24.0, 25.0, 24.0}, 15.0}, 2);
  const auto v = dsc::rasterizePhantom(phantom, g, {0.0, 0.5, 1.0});
  const double exact = 4.0 / 3.0 * kPi * 15.0 * 15.0 * 15.0;
  EXPECT_NEAR(labelVolume(v.labels, 2), exact, 0.01 * exact);
  // The labels answer "label at a physical point" at each voxel centre.
  for (int k = 0; k < 40; k += 3)
    for (int j = 0; j < 50; j += 3)
      for (int i = 0; i < 60; i += 3) {
        ASSERT_EQ(v.labels.at(i, j, k), phantom.labelAt(voxelCentre(g, i, j, k)));
      }
}

TEST(Phantom, SupersamplingGivesPartialVolumes) {
  dsc::ImageGeometry g;
  g.size = {40, 40, 40};
  dsc::Phantom phantom(g.origin, g.direction, 2);
  phantom.addShape(dsc::Ball{{19.5, 19.5, 19.5}, 12.3}, 1);
  const auto v = dsc::rasterizePhantom(phantom, g, {0.0, 1.0}, 4);
  double sum = 0.0;
  bool mixed = false;
  for (const float x : v.image.voxels) {
    sum += x;
    mixed = mixed || (x > 0.0f && x < 1.0f);
  }
  EXPECT_TRUE(mixed);
  const double exact = 4.0 / 3.0 * kPi * 12.3 * 12.3 * 12.3;
  EXPECT_NEAR(sum, exact, 0.005 * exact);
}

TEST(Phantom, SignedDistanceAgreesWithLabels) {
  dsc::PhantomParameters p;
  p.phases = 5;
  p.spacing = {1.0, 0.9, 1.2};
  p.direction = rotation();
  const dsc::Phantom phantom = dsc::makeDefaultPhantom(p);
  const auto g = dsc::phantomGeometry(p);
  int checked = 0;
  for (int k = 1; k < 100; k += 7)
    for (int j = 2; j < 100; j += 7)
      for (int i = 3; i < 100; i += 7) {
        const auto x = voxelCentre(g, i, j, k);
        const int label = phantom.labelAt(x);
        for (int phase = 0; phase < p.phases; ++phase) {
          const double d = phantom.signedDistance(x, phase);
          if (std::abs(d) < 1e-9) continue;
          ASSERT_EQ(d < 0.0, phase == label) << i << "," << j << "," << k << " phase " << phase;
        }
        ++checked;
      }
  EXPECT_GT(checked, 1000);
}

TEST(Phantom, EveryPhaseOccursForTwoToEightPhases) {
  for (int n = 2; n <= 8; ++n) {
    dsc::PhantomParameters p;
    p.size = {64, 64, 64};
    p.phases = n;
    const auto v = dsc::generatePhantom(p);
    std::set<int> labels(v.labels.voxels.begin(), v.labels.voxels.end());
    EXPECT_EQ(static_cast<int>(labels.size()), n) << "N = " << n;
    EXPECT_EQ(*labels.rbegin(), n - 1);
    for (std::size_t i = 0; i < v.image.voxels.size(); i += 97) {
      ASSERT_FLOAT_EQ(v.image.voxels[i], static_cast<float>(v.labels.voxels[i]) / (n - 1));
    }
  }
}

TEST(Phantom, DefaultIsOneHundredCubedWithThreePhases) {
  const auto v = dsc::generatePhantom({});
  EXPECT_EQ(v.image.geometry.size, (std::array<int, 3>{100, 100, 100}));
  EXPECT_TRUE(v.image.geometry == v.labels.geometry);
  std::set<int> labels(v.labels.voxels.begin(), v.labels.voxels.end());
  EXPECT_EQ(labels, (std::set<int>{0, 1, 2}));
}

TEST(Phantom, NoiseVarianceIsMeasuredBack) {
  dsc::PhantomParameters p;
  p.phases = 3;  // phase 1 has intensity 0.5: clipping at 0 and 1 is 5 sigma away
  p.noiseVariance = 0.01;
  p.seed = 7;
  const auto v = dsc::generatePhantom(p);
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < v.image.voxels.size(); ++i) {
    if (v.labels.voxels[i] != 1) continue;
    const double x = v.image.voxels[i];
    sum += x;
    sum2 += x * x;
    ++n;
  }
  ASSERT_GT(n, 10000u);
  const double mean = sum / n;
  const double variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(variance, 0.01, 0.05 * 0.01);
  for (const float x : v.image.voxels) ASSERT_TRUE(x >= 0.0f && x <= 1.0f);
}

TEST(Phantom, SameSeedSameVolumeOtherSeedOtherVolume) {
  dsc::PhantomParameters p;
  p.size = {32, 32, 32};
  p.noiseVariance = 0.005;
  p.blurSigma = 0.8;
  const auto a = dsc::generatePhantom(p);
  const auto b = dsc::generatePhantom(p);
  EXPECT_EQ(a.image.voxels, b.image.voxels);
  p.seed = 2;
  const auto c = dsc::generatePhantom(p);
  EXPECT_NE(a.image.voxels, c.image.voxels);
  EXPECT_EQ(a.labels.voxels, c.labels.voxels);
}

TEST(Phantom, GaussianSourceIsStandardNormal) {
  dsc::GaussianSource source(42);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = source.next();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(Phantom, BlurKeepsTheMeanAndSmoothsEdges) {
  dsc::PhantomParameters p;
  p.size = {48, 48, 48};
  p.spacing = {1.0, 1.0, 2.0};
  const auto sharp = dsc::generatePhantom(p);
  const auto soft = dsc::gaussianBlur(sharp.image, 1.5);
  double a = 0.0, b = 0.0;
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < sharp.image.voxels.size(); ++i) {
    a += sharp.image.voxels[i];
    b += soft.voxels[i];
    const float x = soft.voxels[i];
    distinct += x > 0.01f && x < 0.49f;
  }
  EXPECT_NEAR(a, b, 0.01 * a);  // edge replication keeps the mass up to border effects
  EXPECT_GT(distinct, 1000u);
}

TEST(Phantom, InvalidParametersAreRefused) {
  dsc::PhantomParameters p;
  p.phases = 1;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p.phases = 9;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p = {};
  p.direction = {1, 0, 0, 0, 2, 0, 0, 0, 1};
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p = {};
  p.intensities = {0.0, 0.8, 0.5};
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p = {};
  p.noiseVariance = -1.0;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p = {};
  p.spacing = {0.5, 1.0, 1.0};
  p.blurSigma = 33.0;  // wider than 64 of the smallest voxel lengths
  EXPECT_THROW(dsc::validate(p), dsc::ParameterError);
  p.blurSigma = 32.0;
  dsc::validate(p);
}

// The electrode layout: the volume shares of its description, a network that is thin
// (most of its voxels touch another phase), the same layout for any noise seed.
TEST(Phantom, ElectrodeHasThinNetworkAndItsVolumeShares) {
  dsc::PhantomParameters p;
  p.layout = dsc::PhantomLayout::Electrode;
  p.size = {64, 64, 64};
  const dsc::PhantomVolumes v = dsc::generatePhantom(p);
  std::array<double, 3> count{};
  for (auto l : v.labels.voxels) count[l] += 1.0;
  const double n = static_cast<double>(v.labels.voxels.size());
  EXPECT_NEAR(count[0] / n, 0.45, 0.07);
  EXPECT_NEAR(count[1] / n, 0.40, 0.07);
  EXPECT_NEAR(count[2] / n, 0.15, 0.07);
  long network = 0, touching = 0;
  for (int k = 1; k < 63; ++k)
    for (int j = 1; j < 63; ++j)
      for (int i = 1; i < 63; ++i) {
        if (v.labels.voxels[v.labels.linearIndex(i, j, k)] != 2) continue;
        ++network;
        bool other = false;
        for (int d = -1; d <= 1; d += 2)
          other = other || v.labels.voxels[v.labels.linearIndex(i + d, j, k)] != 2 ||
                  v.labels.voxels[v.labels.linearIndex(i, j + d, k)] != 2 ||
                  v.labels.voxels[v.labels.linearIndex(i, j, k + d)] != 2;
        touching += other;
      }
  EXPECT_GT(static_cast<double>(touching) / network, 0.8);
  EXPECT_FLOAT_EQ(v.image.voxels[v.image.linearIndex(32, 32, 32)],
                  static_cast<float>(dsc::phaseIntensities(p)[v.labels.voxels[v.labels.linearIndex(32, 32, 32)]]));
  p.seed = 5;
  p.noiseVariance = 0.03;
  EXPECT_EQ(dsc::generatePhantom(p).labels.voxels, v.labels.voxels);
  p.phases = 4;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
}

// The layers layout: along a row through the box centre, slabs of phases 0 and 2 in turn
// with a layer of phase 1 between each two, as thick as the description says (times the
// row's slant to the layers' normal, within a voxel); 3 phases only.
TEST(Phantom, LayersAreAsThickAsTheirDescription) {
  dsc::PhantomParameters p;
  p.layout = dsc::PhantomLayout::Layers;
  p.size = {64, 64, 64};
  const dsc::PhantomVolumes v = dsc::generatePhantom(p);
  std::vector<int> classes, lengths;
  for (int i = 0; i < 64; ++i) {
    const int l = v.labels.voxels[v.labels.linearIndex(i, 32, 32)];
    if (classes.empty() || classes.back() != l) {
      classes.push_back(l);
      lengths.push_back(0);
    }
    ++lengths.back();
  }
  ASSERT_EQ(classes, (std::vector<int>{0, 1, 2, 1, 0, 1, 2, 1, 0}));
  const double slant = std::sqrt(1.0 + 0.3 * 0.3 + 0.2 * 0.2);  // the row is along the normal's x
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(lengths[static_cast<std::size_t>(2 * k + 1)], dsc::kLayerThickness[k] * slant, 1.0) << k;
  p.phases = 4;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
}

// The laminate: four plies of about a quarter each, thin resin layers and pockets, fibres
// of one grey value filling about half of a ply, resin of another; the same layout for
// any noise seed; 5 phases and two intensities only.
TEST(Phantom, LaminateHasFourPliesOfFibresInResin) {
  dsc::PhantomParameters p;
  p.layout = dsc::PhantomLayout::Laminate;
  p.phases = 5;
  p.size = {64, 64, 64};
  const dsc::PhantomVolumes v = dsc::generatePhantom(p);
  std::array<double, 5> count{};
  double fibre = 0.0, inPly = 0.0;
  for (std::size_t i = 0; i < v.labels.voxels.size(); ++i) {
    const auto l = v.labels.voxels[i];
    count[l] += 1.0;
    const float g = v.image.voxels[i];
    EXPECT_TRUE(g == 0.3f || g == 0.7f) << g;
    if (l == 0) {
      EXPECT_EQ(g, 0.3f);
    } else {
      inPly += 1.0;
      fibre += g == 0.7f;
    }
  }
  const double n = static_cast<double>(v.labels.voxels.size());
  EXPECT_GT(count[0] / n, 0.1);  // three layers of 3 voxels in 64, and the pockets
  EXPECT_LT(count[0] / n, 0.25);
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(count[static_cast<std::size_t>(k)] / n, 0.21, 0.04) << "ply " << k;
  EXPECT_NEAR(fibre / inPly, 0.5, 0.08);
  // Along a 0-degree ply's fibres (the first axis) the grey value does not change.
  int changes = 0;
  for (int i = 1; i < 64; ++i) changes += v.image.at(i, 20, 4) != v.image.at(i - 1, 20, 4);
  EXPECT_EQ(v.labels.at(10, 20, 4), 1);
  EXPECT_EQ(changes, 0);
  p.seed = 3;
  p.noiseVariance = 0.01;
  EXPECT_EQ(dsc::generatePhantom(p).labels.voxels, v.labels.voxels);
  p.phases = 4;
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p.phases = 5;
  p.intensities = {0.1, 0.5, 0.9};
  EXPECT_THROW(dsc::generatePhantom(p), dsc::ParameterError);
  p.intensities = {0.1, 0.9};
  EXPECT_NO_THROW(dsc::generatePhantom(p));
  EXPECT_THROW(dsc::makePhantom(p), dsc::ParameterError);
}
