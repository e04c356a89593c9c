// The orientation filter: fibre directions recovered from synthetic fibres and from the
// laminate phantom, maps that partition 1, degenerate input and bad parameters refused,
// the same maps for any thread count.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/orientation/StructureTensor.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/phantom/LaminatePhantom.h"

namespace {

using dsc::FloatVolume;
using Dir = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

Dir unit(Dir d) {
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / l, d[1] / l, d[2] / l};
}

// Parallel straight fibres of radius 1.5 along `axis` on a square pattern of pitch 5,
// with a little noise: grey 0.8 in a fibre, 0.2 between.
FloatVolume straightFibres(int n, const Dir& axis, double noise = 0.02) {
  FloatVolume v;
  v.geometry.size = {n, n, n};
  v.voxels.resize(v.geometry.voxelCount());
  const Dir a = unit(axis);
  // Two directions across the fibres.
  Dir helper = std::abs(a[0]) < 0.9 ? Dir{1, 0, 0} : Dir{0, 1, 0};
  Dir u{a[1] * helper[2] - a[2] * helper[1], a[2] * helper[0] - a[0] * helper[2], a[0] * helper[1] - a[1] * helper[0]};
  u = unit(u);
  const Dir w{a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2], a[0] * u[1] - a[1] * u[0]};
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, noise);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double s = u[0] * i + u[1] * j + u[2] * k, t = w[0] * i + w[1] * j + w[2] * k;
        const double ds = s - 5.0 * std::round(s / 5.0), dt = t - 5.0 * std::round(t / 5.0);
        v.at(i, j, k) = static_cast<float>((ds * ds + dt * dt < 2.25 ? 0.8 : 0.2) + gauss(rng));
      }
  return v;
}

// DSCPhantom's laminate at noise variance 0.01.
dsc::PhantomVolumes laminate(const std::array<int, 3>& size) {
  dsc::PhantomParameters pp;
  pp.layout = dsc::PhantomLayout::Laminate;
  pp.phases = 5;
  pp.size = size;
  pp.noiseVariance = 0.01;
  return dsc::generatePhantom(pp);
}

double sumOfMapsDeviation(const dsc::OrientationMaps& m) {
  double worst = 0.0;
  for (std::size_t v = 0; v < m.maps[0].voxels.size(); ++v) {
    double s = 0.0;
    for (const FloatVolume& map : m.maps) {
      EXPECT_GE(map.voxels[v], 0.0f);
      EXPECT_LE(map.voxels[v], 1.0f);
      s += map.voxels[v];
    }
    worst = std::max(worst, std::abs(s - 1.0));
  }
  return worst;
}

}  // namespace

TEST(Orientation, StraightFibresDirectionWithinThreeDegrees) {
  for (const Dir& axis : {Dir{1, 0, 0}, Dir{0.5, 0.8, 0.3}, Dir{-0.2, 0.4, 1.0}}) {
    const FloatVolume v = straightFibres(40, axis);
    dsc::OrientationParameters p;
    p.classes = 1;
    const dsc::OrientationMaps m = dsc::orientationProbabilityMaps(v, p);
    ASSERT_EQ(m.directions.size(), 1u);
    EXPECT_LT(dsc::axialAngleDegrees(m.directions[0], axis), 3.0) << axis[0] << "," << axis[1] << "," << axis[2];
    // Per voxel, in the fibres' interior: the tensor's own direction.
    const dsc::StructureTensorField f = dsc::structureTensor(v, 1.0, 4.0);
    const dsc::TensorEigen e = dsc::tensorEigen(f.tensors[v.linearIndex(20, 20, 20)]);
    EXPECT_LT(dsc::axialAngleDegrees(e.smallest, axis), 3.0);
  }
}

TEST(Orientation, DirectionsFoundInTheLaminateAreItsPlies) {
  const dsc::PhantomVolumes ph = laminate({64, 64, 64});
  dsc::OrientationParameters p;
  p.classes = 4;
  p.matrix = dsc::MatrixPhase::Intensity;
  const dsc::OrientationMaps m = dsc::orientationProbabilityMaps(ph.image, p);
  ASSERT_EQ(m.maps.size(), 5u);
  EXPECT_EQ(m.matrixMap, 0);
  ASSERT_EQ(m.directions.size(), 4u);
  for (const double angle : dsc::kLaminatePlyAngles) {
    const Dir ply = dsc::inPlaneDirection(angle, ph.image.geometry);
    double nearest = 90.0;
    for (const Dir& d : m.directions) nearest = std::min(nearest, dsc::axialAngleDegrees(d, ply));
    EXPECT_LT(nearest, 3.0) << "ply at " << angle << " degrees";
  }
  EXPECT_LT(sumOfMapsDeviation(m), 1e-5);
  // The arg-max of the maps is mostly the right ply: the directions come sorted as the
  // plies are labelled, 0, 45, 90, -45.
  const int plyOfMap[5] = {0, 1, 2, 3, 4};
  long right = 0;
  for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < m.maps.size(); ++k)
      if (m.maps[k].voxels[v] > m.maps[best].voxels[v]) best = k;
    right += plyOfMap[best] == ph.labels.voxels[v];
  }
  EXPECT_GT(static_cast<double>(right) / static_cast<double>(ph.labels.voxels.size()), 0.85);
}

TEST(Orientation, MapsSumToOneWithEveryMatrixRule) {
  const FloatVolume v = straightFibres(24, {0, 1, 0}, 0.05);
  for (const dsc::MatrixPhase matrix : {dsc::MatrixPhase::None, dsc::MatrixPhase::Intensity, dsc::MatrixPhase::Anisotropy})
    for (const dsc::OrientationMembership membership :
         {dsc::OrientationMembership::Direction, dsc::OrientationMembership::Tensor}) {
      dsc::OrientationParameters p;
      p.directions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      p.matrix = matrix;
      p.membership = membership;
      const dsc::OrientationMaps m = dsc::orientationProbabilityMaps(v, p);
      EXPECT_EQ(m.maps.size(), matrix == dsc::MatrixPhase::None ? 3u : 4u);
      EXPECT_LT(sumOfMapsDeviation(m), 1e-5);
    }
}

TEST(Orientation, IsotropicNoiseSharesTheMembership) {
  FloatVolume v;
  v.geometry.size = {24, 24, 24};
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0.5, 0.1);
  for (std::size_t i = 0; i < v.geometry.voxelCount(); ++i) v.voxels.push_back(static_cast<float>(gauss(rng)));
  dsc::OrientationParameters p;
  p.directions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const dsc::OrientationMaps m = dsc::orientationProbabilityMaps(v, p);
  for (const FloatVolume& map : m.maps) {
    double mean = 0.0;
    for (const float x : map.voxels) mean += x;
    mean /= static_cast<double>(map.voxels.size());
    EXPECT_NEAR(mean, 1.0 / 3.0, 0.1);
  }
  // Noise is claimed by no direction with the confidence that fibres are.
  const auto meanLargest = [](const dsc::OrientationMaps& maps) {
    double sum = 0.0;
    for (std::size_t i = 0; i < maps.maps[0].voxels.size(); ++i)
      sum += std::max({maps.maps[0].voxels[i], maps.maps[1].voxels[i], maps.maps[2].voxels[i]});
    return sum / static_cast<double>(maps.maps[0].voxels.size());
  };
  const double noise = meanLargest(m);
  const double fibres = meanLargest(dsc::orientationProbabilityMaps(straightFibres(24, {0, 0, 1}), p));
  EXPECT_LT(noise, 0.8);
  EXPECT_GT(fibres, 0.95);
  EXPECT_GT(fibres - noise, 0.2);
}

// The averaging is a Gaussian smoothing of the costs (no matrix phase: every voxel has
// fibre weight 1). The memberships depend only on the costs' differences, which the
// smoothing carries over: for two directions d_1 - d_0 = T ln(P_0 / P_1) of the maps
// without averaging, smoothed, gives the averaged maps. Fibres along the first axis in
// one half of the volume, along the second in the other.
TEST(Orientation, AveragingSmoothsTheCostsDifferences) {
  constexpr int n = 40;
  const FloatVolume x = straightFibres(n, {1, 0, 0}), y = straightFibres(n, {0, 1, 0});
  FloatVolume v = x;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = n / 2; i < n; ++i) v.at(i, j, k) = y.at(i, j, k);
  dsc::OrientationParameters p;
  p.directions = {{1, 0, 0}, {0, 1, 0}};
  p.planeAlongMm = 0.0;  // the isotropic average (two directions share a plane)
  p.averagingMm = 0.0;
  const dsc::OrientationMaps own = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(own.averagingMm, 0.0);
  p.averagingMm = 3.0;
  const dsc::OrientationMaps averaged = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(averaged.averagingMm, 3.0);
  EXPECT_LT(sumOfMapsDeviation(averaged), 1e-5);

  FloatVolume difference = own.maps[0];
  for (std::size_t i = 0; i < difference.voxels.size(); ++i)
    difference.voxels[i] =
        static_cast<float>(p.temperature * std::log(static_cast<double>(own.maps[0].voxels[i]) / own.maps[1].voxels[i]));
  const FloatVolume smoothed = dsc::gaussianBlur(difference, 3.0);
  double worst = 0.0, changed = 0.0;
  for (std::size_t i = 0; i < smoothed.voxels.size(); ++i) {
    const double expected = 1.0 / (1.0 + std::exp(-smoothed.voxels[i] / p.temperature));
    worst = std::max(worst, std::abs(expected - averaged.maps[0].voxels[i]));
    changed = std::max(changed, std::abs(static_cast<double>(own.maps[0].voxels[i]) - averaged.maps[0].voxels[i]));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(changed, 0.1);  // the averaging did change the maps
  // Each half keeps its direction: the averaging reaches across the boundary by about
  // its scale only.
  EXPECT_GT(averaged.maps[0].at(5, 20, 20), 0.9f);
  EXPECT_GT(averaged.maps[1].at(34, 20, 20), 0.9f);

  // With a matrix phase the fibre weight f = 1 - M weights the average: the matrix between
  // the fibres does not vote. The differences' average is G * (f (d_1 - d_0)) / G * f.
  p.matrix = dsc::MatrixPhase::Intensity;
  p.averagingMm = 0.0;
  const dsc::OrientationMaps ownM = dsc::orientationProbabilityMaps(v, p);
  p.averagingMm = 3.0;
  const dsc::OrientationMaps averagedM = dsc::orientationProbabilityMaps(v, p);
  ASSERT_EQ(averagedM.matrixMap, 0);
  FloatVolume weight = ownM.maps[0], weighted = ownM.maps[0];
  for (std::size_t i = 0; i < weight.voxels.size(); ++i) {
    const double f = 1.0 - static_cast<double>(ownM.maps[0].voxels[i]);
    weight.voxels[i] = static_cast<float>(f);
    const double p0 = ownM.maps[1].voxels[i], p1 = ownM.maps[2].voxels[i];
    weighted.voxels[i] = f > 1e-6 ? static_cast<float>(f * p.temperature * std::log(p0 / p1)) : 0.0f;
  }
  const FloatVolume num = dsc::gaussianBlur(weighted, 3.0), den = dsc::gaussianBlur(weight, 3.0);
  double worstM = 0.0;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < num.voxels.size(); ++i) {
    const double f = weight.voxels[i];
    if (!(den.voxels[i] > 1e-2 && f > 1e-2)) continue;  // the matrix: its fibre maps are near 0
    const double expected = f / (1.0 + std::exp(-(num.voxels[i] / den.voxels[i]) / p.temperature));
    worstM = std::max(worstM, std::abs(expected - averagedM.maps[1].voxels[i]) / f);
    ++compared;
  }
  EXPECT_GT(compared, num.voxels.size() / 4);
  EXPECT_LT(worstM, 2e-3);
}

// Layers of fibres along x and along y stacked along z, 8 voxels thick: the averaging
// flattened to their plane (normal z) reaches far along a layer and little into the next,
// so it gives more voxels their layer's direction than an isotropic one of the same
// reach, and it is reported. Directions that share no plane are averaged isotropically.
TEST(Orientation, PlaneAveragingKeepsStackedLayersApart) {
  constexpr int n = 48, layer = 8;
  const FloatVolume x = straightFibres(n, {1, 0, 0}, 0.2), y = straightFibres(n, {0, 1, 0}, 0.2);
  FloatVolume v = x;
  for (int k = 0; k < n; ++k)
    if ((k / layer) % 2 == 1)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) v.at(i, j, k) = y.at(i, j, k);
  const auto rightShare = [&](const dsc::OrientationMaps& m) {
    std::size_t right = 0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const bool alongY = m.maps[1].at(i, j, k) > m.maps[0].at(i, j, k);
          right += alongY == ((k / layer) % 2 == 1);
        }
    return static_cast<double>(right) / static_cast<double>(v.voxels.size());
  };
  dsc::OrientationParameters p;
  p.directions = {{1, 0, 0}, {0, 1, 0}};
  p.averagingMm = 6.0;
  p.planeAlongMm = 0.0;
  const dsc::OrientationMaps isotropic = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(isotropic.planeAlongMm, 0.0);
  EXPECT_EQ(isotropic.planeNormal, (Dir{0, 0, 0}));
  p.planeAlongMm = 6.0;
  p.planeAcrossMm = 1.5;
  const dsc::OrientationMaps planar = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(planar.planeAlongMm, 6.0);
  EXPECT_EQ(planar.planeAcrossMm, 1.5);
  EXPECT_NEAR(std::abs(planar.planeNormal[2]), 1.0, 1e-9);
  EXPECT_LT(sumOfMapsDeviation(planar), 1e-5);
  const double isotropicRight = rightShare(isotropic), planarRight = rightShare(planar);
  EXPECT_GT(planarRight, isotropicRight + 0.03) << isotropicRight << " " << planarRight;
  EXPECT_GT(planarRight, 0.9);

  // The same voxels with axes turned in LPS (the first along y, the second along z, the
  // third along x): the same maps, and the normal reported in LPS, along x.
  FloatVolume turned = v;
  turned.geometry.direction = {0, 0, 1, 1, 0, 0, 0, 1, 0};
  dsc::OrientationParameters q = p;
  q.directions = {{0, 1, 0}, {0, 0, 1}};
  const dsc::OrientationMaps turnedMaps = dsc::orientationProbabilityMaps(turned, q);
  EXPECT_NEAR(std::abs(turnedMaps.planeNormal[0]), 1.0, 1e-9);
  EXPECT_EQ(turnedMaps.maps[0].voxels, planar.maps[0].voxels);

  // The defaults: 12 and 2 voxel lengths in the plane of the two directions.
  p.planeAlongMm = dsc::kDefaultAveraging;
  p.planeAcrossMm = dsc::kDefaultAveraging;
  const dsc::OrientationMaps byDefault = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(byDefault.planeAlongMm, 12.0);
  EXPECT_EQ(byDefault.planeAcrossMm, 2.0);

  // Three orthogonal directions lie in no plane: the isotropic average, unreported.
  p.directions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const dsc::OrientationMaps spread = dsc::orientationProbabilityMaps(v, p);
  EXPECT_EQ(spread.planeAlongMm, 0.0);
  EXPECT_EQ(spread.planeNormal, (Dir{0, 0, 0}));
  // Averaging off: no plane either.
  p.directions = {{1, 0, 0}, {0, 1, 0}};
  p.averagingMm = 0.0;
  EXPECT_EQ(dsc::orientationProbabilityMaps(v, p).planeAlongMm, 0.0);

  // An across scale above the along one, once the defaults are resolved, is refused.
  p.averagingMm = dsc::kDefaultAveraging;
  p.planeAlongMm = 1.0;  // the across default, 2 voxel lengths, is wider
  try {
    dsc::orientationProbabilityMaps(v, p);
    ADD_FAILURE() << "not refused";
  } catch (const dsc::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("across scale (2 mm) must not exceed its along scale (1 mm)"), std::string::npos)
        << e.what();
  }
}

// Layers stacked along a tilted normal, fibres along two directions of their plane: the
// flattened average finds that plane, and beats the isotropic one there too.
TEST(Orientation, PlaneAveragingFollowsATiltedPlane) {
  constexpr int n = 48;
  const Dir normal = unit({0.0, 0.35, 1.0}), first{1, 0, 0};
  const Dir second{normal[1] * first[2] - normal[2] * first[1], normal[2] * first[0] - normal[0] * first[2],
                   normal[0] * first[1] - normal[1] * first[0]};
  const FloatVolume a = straightFibres(n, first, 0.2), b = straightFibres(n, second, 0.2);
  FloatVolume v = a;
  std::vector<char> inSecond(v.voxels.size());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double height = normal[0] * i + normal[1] * j + normal[2] * k;
        const bool s = static_cast<int>(std::floor(height / 8.0)) % 2 == 1;
        inSecond[static_cast<std::size_t>((k * n + j) * n + i)] = s;
        if (s) v.at(i, j, k) = b.at(i, j, k);
      }
  const auto rightShare = [&](const dsc::OrientationMaps& m) {
    std::size_t right = 0;
    for (std::size_t x = 0; x < v.voxels.size(); ++x)
      right += (m.maps[1].voxels[x] > m.maps[0].voxels[x]) == (inSecond[x] != 0);
    return static_cast<double>(right) / static_cast<double>(v.voxels.size());
  };
  dsc::OrientationParameters p;
  p.directions = {first, second};
  p.averagingMm = 6.0;
  p.planeAlongMm = 0.0;
  const double isotropic = rightShare(dsc::orientationProbabilityMaps(v, p));
  p.planeAlongMm = 6.0;
  p.planeAcrossMm = 1.5;
  const dsc::OrientationMaps planar = dsc::orientationProbabilityMaps(v, p);
  EXPECT_LT(dsc::axialAngleDegrees(planar.planeNormal, normal), 1e-6);
  EXPECT_GT(rightShare(planar), isotropic + 0.03) << isotropic << " " << rightShare(planar);
}

TEST(Orientation, DegenerateInputGetsAClearError) {
  FloatVolume constant;
  constant.geometry.size = {10, 10, 10};
  constant.voxels.assign(1000, 0.5f);
  dsc::OrientationParameters p;
  p.classes = 2;
  try {
    dsc::orientationProbabilityMaps(constant, p);
    FAIL() << "a constant image was accepted";
  } catch (const dsc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("constant"), std::string::npos) << e.what();
  }
  FloatVolume empty;
  EXPECT_THROW(dsc::orientationProbabilityMaps(empty, p), dsc::InputError);
  FloatVolume slice = straightFibres(24, {1, 0, 0});
  slice.geometry.size = {24, 24 * 24, 1};  // the same voxels as one slice
  try {
    dsc::orientationProbabilityMaps(slice, p);
    FAIL() << "a slice was accepted";
  } catch (const dsc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("along axis 3"), std::string::npos) << e.what();
  }
  FloatVolume nan = straightFibres(12, {1, 0, 0});
  nan.voxels[5] = std::nanf("");
  EXPECT_THROW(dsc::orientationProbabilityMaps(nan, p), dsc::InputError);
  // One fibre direction present, three asked for.
  const FloatVolume one = straightFibres(32, {1, 0, 0});
  p.classes = 3;
  try {
    dsc::orientationProbabilityMaps(one, p);
    FAIL() << "three directions found in fibres of one";
  } catch (const dsc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("distinct fibre direction"), std::string::npos) << e.what();
  }
}

TEST(Orientation, MapsThatWouldNotFitAreRefusedAtOnce) {
  const FloatVolume v = straightFibres(24, {1, 0, 0});
  dsc::OrientationParameters p;
  p.classes = 1;
  p.memoryLimitMB = 0.1;  // less than the 40 MB the estimate starts from
  try {
    dsc::orientationProbabilityMaps(v, p);
    FAIL() << "maps over the memory limit were made";
  } catch (const dsc::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("memory limit"), std::string::npos) << e.what();
  }
  p.memoryLimitMB = 1000;
  EXPECT_NO_THROW(dsc::orientationProbabilityMaps(v, p));
  EXPECT_GE(dsc::orientationMemoryBytes(512ull * 512 * 512, 5, dsc::OrientationMembership::Direction), 6.0e9);
}

// A scale wider than the filter's kernels take is refused before any work, named and in
// mm of the image; at the limit the maps are made.
TEST(Orientation, ScalesWiderThanTheKernelsAreRefusedAtOnce) {
  FloatVolume v = straightFibres(24, {1, 0, 0});
  v.geometry.spacing = {0.5, 0.5, 0.25};  // 64 voxel lengths are 16 mm
  const auto refusal = [&](const dsc::OrientationParameters& p) -> std::string {
    try {
      dsc::orientationProbabilityMaps(v, p);
    } catch (const dsc::ParameterError& e) {
      return e.what();
    }
    return "made";
  };
  dsc::OrientationParameters p;
  p.classes = 1;
  p.rhoMm = 16.5;
  EXPECT_EQ(refusal(p), "orientation: rho (16.5 mm) is wider than 64 voxel lengths (16 mm on this image)");
  p.rhoMm = 0.75;
  p.sigmaMm = 17;
  EXPECT_NE(refusal(p).find("sigma (17 mm)"), std::string::npos);
  p.sigmaMm = 0.25;
  p.averagingMm = 20;
  EXPECT_NE(refusal(p).find("the averaging scale (20 mm)"), std::string::npos);
  p.averagingMm = dsc::kDefaultAveraging;
  p.planeAlongMm = 20;
  p.planeAcrossMm = 1;
  EXPECT_NE(refusal(p).find("the plane's along scale (20 mm)"), std::string::npos);
  p.planeAlongMm = dsc::kDefaultAveraging;
  p.planeAcrossMm = dsc::kDefaultAveraging;
  p.matrix = dsc::MatrixPhase::Intensity;
  p.matrixScaleMm = 17;
  EXPECT_NE(refusal(p).find("the matrix scale (17 mm)"), std::string::npos);
  p.matrixScaleMm = 16;
  p.rhoMm = 16;
  p.averagingMm = 16;
  EXPECT_EQ(refusal(p), "made");
}

TEST(Orientation, BadParametersAreRefused) {
  const auto refused = [](const dsc::OrientationParameters& p) {
    EXPECT_THROW(dsc::validate(p), dsc::ParameterError);
  };
  dsc::OrientationParameters p;
  refused(p);  // neither directions nor classes
  p.classes = 10;
  refused(p);
  p.classes = 2;
  dsc::validate(p);
  p.sigmaMm = -1;
  refused(p);
  p.sigmaMm = 0;
  p.rhoMm = std::nan("");
  refused(p);
  p.rhoMm = 0;
  p.temperature = 0;
  refused(p);
  p.temperature = 0.05;
  p.kmeansRounds = 101;
  refused(p);
  p.kmeansRounds = 10;
  p.averagingMm = -0.5;  // neither off, a scale, nor the default
  refused(p);
  p.averagingMm = std::nan("");
  refused(p);
  p.averagingMm = 0;  // off
  dsc::validate(p);
  p.averagingMm = dsc::kDefaultAveraging;
  p.planeAlongMm = -2;
  refused(p);
  p.planeAlongMm = std::nan("");
  refused(p);
  p.planeAlongMm = 5;
  p.planeAcrossMm = 0;
  refused(p);
  p.planeAcrossMm = std::nan("");
  refused(p);
  p.planeAlongMm = 0;  // no plane: the across scale is not read
  dsc::validate(p);
  p.planeAlongMm = 3;
  p.planeAcrossMm = 4;  // wider across than along
  refused(p);
  p.planeAlongMm = 2e4;  // beyond 10^4 mm
  p.planeAcrossMm = 2;
  refused(p);
  p.planeAlongMm = dsc::kDefaultAveraging;
  p.averagingMm = 2e4;
  refused(p);
  p.averagingMm = dsc::kDefaultAveraging;
  p.planeAlongMm = dsc::kDefaultAveraging;
  p.planeAcrossMm = dsc::kDefaultAveraging;
  p.memoryLimitMB = -1;
  refused(p);
  p.memoryLimitMB = 0;
  p.directions = {{0, 0, 0}};
  refused(p);
  p.directions = {{1, 0, 0}, {-1, 0.001, 0}};  // the same axis
  refused(p);
  p.directions = {{1, 0, 0}, {0, 1, 0}};
  dsc::validate(p);
}

TEST(Orientation, IdenticalForAnyThreadCount) {
  const FloatVolume v = laminate({48, 40, 48}).image;
  dsc::OrientationParameters p;
  p.classes = 4;
  p.matrix = dsc::MatrixPhase::Intensity;
  std::vector<dsc::OrientationMaps> runs;
  for (const int threads : {1, 2, 4})
    dsc::withThreads(threads, [&] { runs.push_back(dsc::orientationProbabilityMaps(v, p)); });
  for (std::size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].maps.size(), runs[0].maps.size());
    for (std::size_t k = 0; k < runs[0].maps.size(); ++k) EXPECT_EQ(runs[r].maps[k].voxels, runs[0].maps[k].voxels);
    EXPECT_EQ(runs[r].directions, runs[0].directions);
  }
}

TEST(Orientation, ProgressRisesToOneAndCanStopTheWork) {
  const FloatVolume v = straightFibres(24, {1, 0, 0});
  dsc::OrientationParameters p;
  p.classes = 1;
  std::vector<double> seen;
  const dsc::OrientationMaps m = dsc::orientationProbabilityMaps(v, p, [&](double f) { seen.push_back(f); });
  ASSERT_GE(seen.size(), 10u);  // the nine convolutions and the steps after them
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_EQ(m.maps.size(), 1u);

  struct Stop {};
  int calls = 0;
  EXPECT_THROW(dsc::orientationProbabilityMaps(v, p,
                                               [&](double) {
                                                 if (++calls == 3) throw Stop{};
                                               }),
               Stop);
  EXPECT_EQ(calls, 3);
}

TEST(Orientation, InPlaneAnglesFollowTheImageAxes) {
  dsc::ImageGeometry g;
  g.direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};  // the first axis along LPS y, the second along -x
  const Dir zero = dsc::inPlaneDirection(0.0, g), ninety = dsc::inPlaneDirection(90.0, g);
  EXPECT_NEAR(zero[1], 1.0, 1e-12);
  EXPECT_NEAR(ninety[0], -1.0, 1e-12);
  EXPECT_EQ(dsc::describeDirection(dsc::inPlaneDirection(45.0, g), g), "45.0 deg in the i-j plane");
}

// The scales used: the given ones, or 1, 3 and 4 lengths of the smallest voxel side (12
// and 2 in a plane).
TEST(Orientation, ScalesDefaultToVoxelLengths) {
  dsc::ImageGeometry g;
  g.size = {8, 8, 8};
  g.spacing = {0.5, 0.7, 2.0};
  dsc::OrientationParameters p;
  dsc::OrientationScales s = dsc::orientationScales(p, g);
  EXPECT_DOUBLE_EQ(s.sigmaMm, 0.5);
  EXPECT_DOUBLE_EQ(s.rhoMm, 1.5);
  EXPECT_DOUBLE_EQ(s.averagingMm, 2.0);
  EXPECT_DOUBLE_EQ(s.planeAlongMm, 6.0);
  EXPECT_DOUBLE_EQ(s.planeAcrossMm, 1.0);
  p.sigmaMm = 0.8;
  p.rhoMm = 2.5;
  p.averagingMm = 0.0;  // off stays off
  p.planeAlongMm = 0.0;
  s = dsc::orientationScales(p, g);
  EXPECT_DOUBLE_EQ(s.planeAlongMm, 0.0);
  EXPECT_DOUBLE_EQ(s.sigmaMm, 0.8);
  EXPECT_DOUBLE_EQ(s.rhoMm, 2.5);
  EXPECT_DOUBLE_EQ(s.averagingMm, 0.0);
}
