#include "dsc/orientation/OrientationMaps.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/SystemMemory.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/IntensityHistogram.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/image/PlanarGaussian.h"
#include "dsc/image/SeparableFilter.h"
#include "dsc/orientation/StructureTensor.h"

namespace dsc {

namespace {

using Dir = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr std::size_t kGrain = 1 << 16;
constexpr int kMaxClasses = kMaxOrientationClasses;
constexpr double kMaxScaleMm = 1e4;  // the averaging scales, as the command line's

double dot(const Dir& a, const Dir& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Dir& a) { return std::sqrt(dot(a, a)); }

Dir normalised(const Dir& a) {
  const double l = norm(a);
  return {a[0] / l, a[1] / l, a[2] / l};
}

// One sign per axis: the first clearly non-zero component positive.
Dir canonicalSign(Dir a) {
  for (const double c : a)
    if (std::abs(c) > 1e-9) {
      if (c < 0.0)
        for (double& x : a) x = -x;
      break;
    }
  return a;
}

// Image axes <-> LPS: the direction matrix is row-major with the axes as columns.
Dir axesToLps(const Dir& u, const std::array<double, 9>& d) {
  Dir out{};
  for (std::size_t r = 0; r < 3; ++r) out[r] = d[r * 3] * u[0] + d[r * 3 + 1] * u[1] + d[r * 3 + 2] * u[2];
  return out;
}
Dir lpsToAxes(const Dir& u, const std::array<double, 9>& d) {
  Dir out{};
  for (std::size_t c = 0; c < 3; ++c) out[c] = d[c] * u[0] + d[3 + c] * u[1] + d[6 + c] * u[2];
  return out;
}

double trace(const SymmetricTensor& s) { return static_cast<double>(s[0]) + s[1] + s[2]; }

Dir smallestEigenvector(const std::array<double, 6>& s) {
  SymmetricTensor f;
  for (std::size_t i = 0; i < 6; ++i) f[i] = static_cast<float>(s[i]);
  return tensorEigen(f).smallest;
}

// The histogram of fibre directions: the hemisphere z >= 0 in bins of 5 x 5 degrees
// (polar angle x azimuth).
constexpr int kPolarBins = 18, kAzimuthBins = 72, kBins = kPolarBins * kAzimuthBins;

int directionBin(Dir u) {
  if (u[2] < 0.0)
    for (double& x : u) x = -x;
  const double polar = std::acos(std::clamp(u[2], -1.0, 1.0)) / kDegree;          // [0, 90]
  const double azimuth = (std::atan2(u[1], u[0]) + kPi) / kDegree;                 // [0, 360]
  const int p = std::min(kPolarBins - 1, static_cast<int>(polar / 5.0));
  const int a = std::min(kAzimuthBins - 1, static_cast<int>(azimuth / 5.0));
  return p * kAzimuthBins + a;
}

Dir binCentre(int bin) {
  const double polar = (bin / kAzimuthBins + 0.5) * 5.0 * kDegree;
  const double azimuth = (bin % kAzimuthBins + 0.5) * 5.0 * kDegree - kPi;
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)};
}

// The K strongest peaks of the weighted histogram, measured as the weight within 12
// degrees of each bin (seam-free on the sphere of axes), at least 25 degrees apart.
std::vector<Dir> histogramPeaks(const std::vector<double>& histogram, int k, int& found) {
  std::vector<Dir> centres(kBins);
  for (int b = 0; b < kBins; ++b) centres[static_cast<std::size_t>(b)] = binCentre(b);
  const double near = std::cos(12.0 * kDegree), apart = std::cos(25.0 * kDegree);
  std::vector<double> density(kBins, 0.0);
  for (int b = 0; b < kBins; ++b)
    for (int c = 0; c < kBins; ++c)
      if (histogram[static_cast<std::size_t>(c)] > 0.0 &&
          std::abs(dot(centres[static_cast<std::size_t>(b)], centres[static_cast<std::size_t>(c)])) >= near)
        density[static_cast<std::size_t>(b)] += histogram[static_cast<std::size_t>(c)];
  std::vector<Dir> peaks;
  double first = 0.0;
  found = 0;
  for (int i = 0; i < k; ++i) {
    int best = -1;
    for (int b = 0; b < kBins; ++b) {
      bool free = true;
      for (const Dir& p : peaks) free = free && std::abs(dot(p, centres[static_cast<std::size_t>(b)])) < apart;
      if (free && (best < 0 || density[static_cast<std::size_t>(b)] > density[static_cast<std::size_t>(best)])) best = b;
    }
    if (best < 0) break;
    const double d = density[static_cast<std::size_t>(best)];
    if (i == 0) first = d;
    if (!(d > 0.05 * first) || !(d > 0.0)) break;  // a stray bin, not a population of fibres
    peaks.push_back(centres[static_cast<std::size_t>(best)]);
    ++found;
  }
  return peaks;
}

// The means of the two classes of a volume's grey values: Otsu's threshold, refined to
// the midpoint of the class means (Ridler-Calvard).
std::pair<double, double> twoClassMeans(const FloatVolume& volume) {
  const float lo = *std::min_element(volume.voxels.begin(), volume.voxels.end());
  const float hi = *std::max_element(volume.voxels.begin(), volume.voxels.end());
  const double range = hi > lo ? static_cast<double>(hi) - lo : 1.0;
  double t = otsuThresholds(computeHistogram(volume, 256, lo, lo + range), 2).at(0);
  double meanLo = t, meanHi = t;
  for (int round = 0; round < 50; ++round) {
    double sumLo = 0.0, sumHi = 0.0;
    std::size_t nLo = 0, nHi = 0;
    for (const float v : volume.voxels) {
      if (v <= t) {
        sumLo += v;
        ++nLo;
      } else {
        sumHi += v;
        ++nHi;
      }
    }
    meanLo = nLo ? sumLo / static_cast<double>(nLo) : t;
    meanHi = nHi ? sumHi / static_cast<double>(nHi) : t;
    const double next = 0.5 * (meanLo + meanHi);
    if (std::abs(next - t) < 1e-6 * range) break;
    t = next;
  }
  return {meanLo, meanHi};
}

std::string countText(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}


// Per voxel, what the directions are found and the memberships measured from: the fibre
// direction (the smallest eigenvector) and, last, the ratio of the two smallest
// eigenvalues (1 where there is no gradient: no preferred direction).
using VoxelDirection = std::array<float, 4>;
Dir directionOf(const VoxelDirection& d) { return {d[0], d[1], d[2]}; }
double anisotropyOf(const VoxelDirection& d) { return 1.0 - static_cast<double>(d[3]); }
double fibreWeightOf(const std::vector<float>& matrix, std::size_t v) {
  return matrix.empty() ? 1.0 : 1.0 - static_cast<double>(matrix[v]);
}

// The matrix probability per voxel (empty without a matrix phase); `range` is the image's,
// `scaleMm` the grey value's smoothing (OrientationScales::matrixMm).
std::vector<float> matrixProbability(const FloatVolume& image, double range, const std::vector<VoxelDirection>& own,
                                     const OrientationParameters& p, double scaleMm) {
  const std::size_t n = image.voxels.size();
  std::vector<float> matrix;
  if (p.matrix == MatrixPhase::Intensity) {
    const FloatVolume g = gaussianBlur(image, scaleMm);
    // The resin's grey level from the image itself (the darker of its two classes) and
    // the fibre-rich level from the smoothed image (the brighter of its two); the
    // threshold is their midpoint, where a blurred resin layer's edge lies. The smoothed
    // image's own darker class would put it too high: a thin resin layer never reaches
    // its level once blurred.
    const double meanLo = twoClassMeans(image).first;
    const double meanHi = std::max(twoClassMeans(g).second, meanLo);
    const double t = 0.5 * (meanLo + meanHi);
    const double w = std::max((meanHi - meanLo) / 8.0, 1e-9 * range);
    matrix.resize(n);
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) matrix[v] = static_cast<float>(1.0 / (1.0 + std::exp((g.voxels[v] - t) / w)));
    });
  } else if (p.matrix == MatrixPhase::Anisotropy) {
    matrix.resize(n);
    for (std::size_t v = 0; v < n; ++v) matrix[v] = own[v][3];
  }
  return matrix;
}

// p.classes directions found from the data (OrientationParameters::classes), on the
// image's axes, in their stable order. InputError when the data hold fewer.
std::vector<Dir> findDirections(const std::vector<SymmetricTensor>& tensors, const std::vector<VoxelDirection>& own,
                                const std::vector<float>& matrix, double noGradient, const OrientationParameters& p) {
  const std::size_t n = tensors.size();
  const std::vector<std::vector<double>> partial =
      resultsInChunks<std::vector<double>>(n, kGrain, [&](std::size_t b, std::size_t e) {
        std::vector<double> h(kBins, 0.0);
        for (std::size_t v = b; v < e; ++v) {
          const double a = anisotropyOf(own[v]);  // > 0 only where there is a gradient
          if (!(a > 0.0)) continue;
          h[static_cast<std::size_t>(directionBin(directionOf(own[v])))] += a * fibreWeightOf(matrix, v);
        }
        return h;
      });
  std::vector<double> histogram(kBins, 0.0);
  for (const auto& h : partial)
    for (int b = 0; b < kBins; ++b) histogram[static_cast<std::size_t>(b)] += h[static_cast<std::size_t>(b)];
  int found = 0;
  std::vector<Dir> axes = histogramPeaks(histogram, p.classes, found);
  if (found < p.classes)
    throw InputError("orientation: the image holds " + countText(found, "distinct fibre direction", "distinct fibre directions") +
                     ", not the " + std::to_string(p.classes) + " asked for");
  // k-means on the tensors.
  const std::size_t k = axes.size();
  for (int round = 0; round < p.kmeansRounds; ++round) {
    const auto sums = resultsInChunks<std::vector<double>>(n, kGrain, [&](std::size_t b, std::size_t e) {
      std::vector<double> s(k * 7, 0.0);  // six entries and the weight per class
      for (std::size_t v = b; v < e; ++v) {
        const double tr = trace(tensors[v]);
        if (!(tr > noGradient)) continue;
        const double w = fibreWeightOf(matrix, v);
        if (!(w > 0.0)) continue;
        std::size_t best = 0;
        const Dir u = directionOf(own[v]);
        const auto costOf = [&](std::size_t c) {
          if (p.membership == OrientationMembership::Direction) {
            const double cosine = dot(u, axes[c]);
            return 1.0 - cosine * cosine;
          }
          return directionalEnergy(tensors[v], axes[c]);
        };
        double bestCost = costOf(0);
        for (std::size_t c = 1; c < k; ++c) {
          const double cost = costOf(c);
          if (cost < bestCost) {
            bestCost = cost;
            best = c;
          }
        }
        const double scale = w / tr;
        for (std::size_t i = 0; i < 6; ++i) s[best * 7 + i] += scale * tensors[v][i];
        s[best * 7 + 6] += w;
      }
      return s;
    });
    std::vector<double> total(k * 7, 0.0);
    for (const auto& s : sums)
      for (std::size_t i = 0; i < total.size(); ++i) total[i] += s[i];
    double change = 0.0;
    for (std::size_t c = 0; c < k; ++c) {
      if (!(total[c * 7 + 6] > 0.0)) continue;  // an empty class keeps its direction
      std::array<double, 6> m{};
      for (std::size_t i = 0; i < 6; ++i) m[i] = total[c * 7 + i];
      const Dir u = smallestEigenvector(m);
      change = std::max(change, axialAngleDegrees(u, axes[c]));
      axes[c] = u;
    }
    if (change < 1e-3) break;
  }
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (axialAngleDegrees(axes[a], axes[b]) < 10.0)
        throw InputError("orientation: the image holds fewer distinct fibre directions than the " +
                         std::to_string(p.classes) + " asked for (two found directions merged)");
  // A stable order: by the angle in the plane of the first two axes, counted from -22.5
  // degrees so that no usual lay-up angle sits on the seam (0, 45, 90, -45 in that
  // order), then by tilt.
  const auto key = [](const Dir& a) {
    double angle = std::atan2(a[1], a[0]) / kDegree;
    while (angle < -22.5) angle += 180.0;
    while (angle >= 157.5) angle -= 180.0;
    return angle;
  };
  for (Dir& u : axes) u = canonicalSign(u);
  std::sort(axes.begin(), axes.end(), [&](const Dir& a, const Dir& b) {
    const double ka = key(a), kb = key(b);
    if (std::abs(ka - kb) > 1e-9) return ka < kb;
    return std::abs(a[2]) < std::abs(b[2]);
  });
  return axes;
}

// The normal of the plane the directions (unit, on the image's axes) lie in: the axis of
// their least spread, when every direction is within 20 degrees of the plane and two of
// them are at least 20 degrees apart (nearer ones leave the plane to the noise); else zero.
Dir sharedPlaneNormal(const std::vector<Dir>& axes) {
  double widest = 0.0;
  for (std::size_t i = 0; i < axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) widest = std::max(widest, axialAngleDegrees(axes[i], axes[j]));
  if (widest < 20.0) return {0.0, 0.0, 0.0};
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Dir& u : axes) {
    const Eigen::Vector3d e(u[0], u[1], u[2]);
    spread += e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spread);
  const Eigen::Vector3d n = eig.eigenvectors().col(0);
  const Dir normal{n[0], n[1], n[2]};
  for (const Dir& u : axes)
    if (std::abs(dot(u, normal)) > std::sin(20.0 * kDegree)) return {0.0, 0.0, 0.0};
  return canonicalSign(normal);
}

// The costs averaged over a Gaussian neighbourhood (isotropic of `scaleMm`, or flattened to
// a plane), weighted by each voxel's fibre weight f: d_k <- G * (f d_k) / G * f (a
// normalised convolution). Where the voxel's own tensor is weak its cost is small for
// every direction, so its neighbours of clear orientation decide; the matrix does not
// vote. Where the neighbourhood holds almost no fibre the voxel keeps its own costs.
// Three arrays of scratch.
void averageCosts(OrientationMaps& out, std::size_t offset, const std::vector<float>& matrix, double scaleMm,
                  const PlanarKernel* plane) {
  const ImageGeometry& geometry = out.maps[offset].geometry;
  const std::size_t n = geometry.voxelCount();
  const std::array<int, 3> size = geometry.size;
  std::array<std::vector<double>, 3> taps;
  if (!plane)
    for (std::size_t a = 0; a < 3; ++a) taps[a] = gaussianKernel(scaleMm / geometry.spacing[a]);
  const auto smooth = [&](const std::vector<float>& in, std::vector<float>& result, std::vector<float>& scratch) {
    if (plane)
      convolvePlanarGaussian(in, result, scratch, size, geometry.spacing, *plane);
    else
      convolveSeparable(in, result, scratch, size, taps);
  };
  std::vector<float> smoothed(n), fibre, tmp;
  parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t v = b; v < e; ++v) smoothed[v] = static_cast<float>(fibreWeightOf(matrix, v));
  });
  smooth(smoothed, fibre, tmp);
  // Below this share of a fibre voxel the neighbourhood is matrix: the quotient would be noise.
  constexpr float kNoFibre = 1e-3f;
  for (std::size_t c = offset; c < out.maps.size(); ++c) {
    std::vector<float>& cost = out.maps[c].voxels;  // f d_k while it is smoothed
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) cost[v] *= static_cast<float>(fibreWeightOf(matrix, v));
    });
    smooth(cost, smoothed, tmp);
    parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t v = b; v < e; ++v) {
        const double f = fibreWeightOf(matrix, v);
        if (fibre[v] > kNoFibre)
          cost[v] = smoothed[v] / fibre[v];
        else
          cost[v] = f > 0.0 ? static_cast<float>(cost[v] / f) : 0.0f;
      }
    });
  }
}
}  // namespace

MatrixPhase matrixPhaseNamed(const std::string& name) {
  if (name == "none") return MatrixPhase::None;
  if (name == "intensity") return MatrixPhase::Intensity;
  if (name == "anisotropy") return MatrixPhase::Anisotropy;
  throw ParameterError("none, intensity or anisotropy, got " + name);
}

void validate(const OrientationParameters& p) {
  if (p.directions.empty()) {
    if (p.classes < 1 || p.classes > kMaxClasses)
      throw ParameterError("orientation: give the fibre directions, or a number of directions to find in 1.." +
                           std::to_string(kMaxClasses) + " (got " + std::to_string(p.classes) + ")");
  } else {
    if (p.directions.size() > static_cast<std::size_t>(kMaxClasses))
      throw ParameterError("orientation: at most " + std::to_string(kMaxClasses) + " directions");
    for (std::size_t i = 0; i < p.directions.size(); ++i) {
      const Dir& d = p.directions[i];
      if (!(std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2])) || !(norm(d) > 1e-12))
        throw ParameterError("orientation: direction " + std::to_string(i + 1) + " is zero or not finite");
      for (std::size_t j = 0; j < i; ++j)
        if (axialAngleDegrees(d, p.directions[j]) < 1.0)
          throw ParameterError("orientation: directions " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                               " are less than 1 degree apart");
    }
  }
  if (!(std::isfinite(p.sigmaMm) && p.sigmaMm >= 0.0)) throw ParameterError("orientation: sigma must be > 0 mm (0: one voxel)");
  if (!(std::isfinite(p.rhoMm) && p.rhoMm >= 0.0)) throw ParameterError("orientation: rho must be > 0 mm (0: three voxels)");
  if (!(std::isfinite(p.temperature) && p.temperature > 0.0 && p.temperature <= 10.0))
    throw ParameterError("orientation: the temperature must be in (0, 10]");
  if (p.kmeansRounds < 0 || p.kmeansRounds > 100) throw ParameterError("orientation: k-means rounds must be 0..100");
  const auto scale = [](double mm, bool zero) {
    return std::isfinite(mm) && ((zero ? mm >= 0.0 : mm > 0.0) || mm == kDefaultAveraging) && mm < kMaxScaleMm;
  };
  if (!scale(p.averagingMm, true))
    throw ParameterError("orientation: the averaging scale must be >= 0 mm (0: off) and below 10^4 mm");
  if (!scale(p.planeAlongMm, true))
    throw ParameterError("orientation: the plane's along scale must be >= 0 mm (0: no plane) and below 10^4 mm");
  if (p.planeAlongMm != 0.0 && !scale(p.planeAcrossMm, false))
    throw ParameterError("orientation: the plane's across scale must be > 0 mm and below 10^4 mm");
  if (p.planeAlongMm > 0.0 && p.planeAcrossMm > p.planeAlongMm)
    throw ParameterError("orientation: the plane's across scale must not exceed its along scale");
  if (!(std::isfinite(p.matrixScaleMm) && p.matrixScaleMm >= 0.0))
    throw ParameterError("orientation: the matrix scale must be >= 0 mm");
  if (!(std::isfinite(p.memoryLimitMB) && p.memoryLimitMB >= 0.0))
    throw ParameterError("orientation: the memory limit must be >= 0 MB (0: what is available)");
}

double orientationMemoryBytes(std::size_t voxels, int maps, OrientationMembership membership) {
  // Tensor field 24 + gradients 12 + a product, its smoothing and scratch 12; then the
  // directions 16, the matrix and its smoothed grey value 8 and the maps, beside the
  // tensors when the membership reads them. The costs' averaging comes after the
  // directions and the tensors are freed: its three arrays fit in their place.
  const double building = 48.0;
  const double mapping = 16.0 + 8.0 + 4.0 * maps + (membership == OrientationMembership::Tensor ? 24.0 : 0.0);
  return 40e6 + static_cast<double>(voxels) * std::max(building, mapping);
}

OrientationScales orientationScales(const OrientationParameters& p, const ImageGeometry& geometry) {
  const double voxel = std::min({geometry.spacing[0], geometry.spacing[1], geometry.spacing[2]});
  OrientationScales s;
  s.sigmaMm = p.sigmaMm > 0.0 ? p.sigmaMm : voxel;
  s.rhoMm = p.rhoMm > 0.0 ? p.rhoMm : 3.0 * voxel;
  s.averagingMm = p.averagingMm == kDefaultAveraging ? 4.0 * voxel : p.averagingMm;
  s.planeAlongMm = p.planeAlongMm == kDefaultAveraging ? 12.0 * voxel : p.planeAlongMm;
  s.planeAcrossMm = p.planeAcrossMm == kDefaultAveraging ? 2.0 * voxel : p.planeAcrossMm;
  s.matrixMm = p.matrixScaleMm > 0.0 ? p.matrixScaleMm : 0.5 * s.rhoMm;
  return s;
}

Dir inPlaneDirection(double degrees, const ImageGeometry& geometry) {
  const double a = degrees * kDegree;
  return axesToLps({std::cos(a), std::sin(a), 0.0}, geometry.direction);
}

double axialAngleDegrees(const Dir& a, const Dir& b) {
  const double c = std::abs(dot(a, b)) / (norm(a) * norm(b));
  return std::acos(std::clamp(c, 0.0, 1.0)) / kDegree;
}

std::string describeDirection(const Dir& lps, const ImageGeometry& geometry) {
  const Dir u = normalised(lpsToAxes(lps, geometry.direction));
  char text[96];
  if (std::abs(u[2]) < std::sin(1.0 * kDegree)) {
    double angle = std::atan2(u[1], u[0]) / kDegree;
    if (angle <= -90.0) angle += 180.0;
    if (angle > 90.0) angle -= 180.0;
    std::snprintf(text, sizeof text, "%.1f deg in the i-j plane", angle);
  } else {
    const Dir v = canonicalSign(normalised(lps));
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f) LPS", v[0], v[1], v[2]);
  }
  return text;
}

OrientationMaps orientationProbabilityMaps(const FloatVolume& image, const OrientationParameters& p,
                                           const std::function<void(double)>& progress) {
  validate(p);
  const ImageGeometry& geometry = image.geometry;
  const std::size_t n = geometry.voxelCount();
  if (n == 0 || image.voxels.size() != n) throw InputError("orientation: the image is empty");
  for (int a = 0; a < 3; ++a)  // a slice has no gradient across it: every voxel would point that way
    if (geometry.size[static_cast<std::size_t>(a)] < 4)
      throw InputError("orientation: the image has " + std::to_string(geometry.size[static_cast<std::size_t>(a)]) +
                       " voxel(s) along axis " + std::to_string(a + 1) +
                       "; the structure tensor needs a volume, at least 4 voxels along every axis");
  float lo = image.voxels[0], hi = image.voxels[0];
  for (const float v : image.voxels) {
    if (!std::isfinite(v)) throw InputError("orientation: the image has a non-finite voxel");
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi > lo)) throw InputError("orientation: the image is constant: there is no orientation to find");

  {  // refused at once, not by the kernel half-way
    const int maps = static_cast<int>(p.directions.empty() ? static_cast<std::size_t>(p.classes) : p.directions.size()) +
                     (p.matrix == MatrixPhase::None ? 0 : 1);
    const double need = orientationMemoryBytes(n, maps, p.membership);
    const double limit = p.memoryLimitMB > 0.0 ? p.memoryLimitMB * 1e6 : static_cast<double>(availableMemoryBytes());
    if (limit > 0.0 && need > limit) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "orientation: the maps of %zu voxels would need about %.1f GB, more than the %.1f GB %s", n,
                    need / 1e9, limit / 1e9, p.memoryLimitMB > 0.0 ? "of the memory limit" : "available");
      throw ParameterError(text);
    }
  }
  const OrientationScales scales = orientationScales(p, geometry);
  if (scales.averagingMm > 0.0 && scales.planeAlongMm > 0.0 && scales.planeAcrossMm > scales.planeAlongMm) {
    char text[160];
    std::snprintf(text, sizeof text, "orientation: the plane's across scale (%g mm) must not exceed its along scale (%g mm)",
                  scales.planeAcrossMm, scales.planeAlongMm);
    throw ParameterError(text);
  }
  {  // each scale a neighbourhood of the image, not a sweep over it (and its cost bounded)
    const double widest = widestGaussianScaleMm(geometry.spacing);
    const std::pair<const char*, double> named[] = {
        {"sigma", scales.sigmaMm},
        {"rho", scales.rhoMm},
        {"the averaging scale", scales.averagingMm},
        {"the plane's along scale", scales.averagingMm > 0.0 ? scales.planeAlongMm : 0.0},
        {"the matrix scale", p.matrix == MatrixPhase::Intensity ? scales.matrixMm : 0.0}};
    for (const auto& [name, mm] : named)
      if (mm > widest) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "orientation: %s (%g mm) is wider than %g voxel lengths (%g mm on this image)", name, mm,
                      kMaxGaussianScaleVoxels, widest);
        throw ParameterError(text);
      }
  }
  OrientationMaps out;
  out.sigmaMm = scales.sigmaMm;
  out.rhoMm = scales.rhoMm;
  out.averagingMm = scales.averagingMm;
  // Shares of the run's time, as measured at the defaults: the tensor's convolutions most.
  constexpr double kTensorDone = 0.75, kEigenDone = 0.82, kMatrixDone = 0.86, kDirectionsDone = 0.93;
  auto report = [&](double fraction) {
    if (progress) progress(fraction);
  };
  StructureTensorField field =
      structureTensor(image, out.sigmaMm, out.rhoMm, [&](double f) { report(kTensorDone * f); });
  const auto& tensors = field.tensors;

  double maxTrace = 0.0;
  for (const SymmetricTensor& s : tensors) maxTrace = std::max(maxTrace, trace(s));
  const double noGradient = 1e-12 * maxTrace;
  if (!(maxTrace > 0.0)) throw InputError("orientation: the image has no gradient: there is no orientation to find");

  // Each voxel's direction, once (VoxelDirection).
  std::vector<VoxelDirection> own(n);
  parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t v = b; v < e; ++v) {
      const TensorEigen eig = tensorEigen(tensors[v]);
      const double l1 = std::max(0.0, eig.values[0]), l2 = eig.values[1];
      const double ratio = l2 > noGradient ? std::clamp(l1 / l2, 0.0, 1.0) : 1.0;
      own[v] = {static_cast<float>(eig.smallest[0]), static_cast<float>(eig.smallest[1]),
                static_cast<float>(eig.smallest[2]), static_cast<float>(ratio)};
    }
  });

  report(kEigenDone);
  const std::vector<float> matrix = matrixProbability(image, static_cast<double>(hi) - lo, own, p, scales.matrixMm);
  report(kMatrixDone);

  // The directions on the image's axes.
  std::vector<Dir> axes;
  if (p.directions.empty()) {
    axes = findDirections(tensors, own, matrix, noGradient, p);
  } else {
    for (const Dir& d : p.directions) axes.push_back(normalised(lpsToAxes(normalised(d), geometry.direction)));
  }

  report(kDirectionsDone);
  // The maps. The direction membership needs only each voxel's direction from here on.
  if (p.membership == OrientationMembership::Direction) field = StructureTensorField{};
  const std::size_t k = axes.size();
  const std::size_t offset = matrix.empty() ? 0 : 1;
  out.matrixMap = matrix.empty() ? -1 : 0;
  out.maps.resize(k + offset);
  for (FloatVolume& m : out.maps) {
    m.geometry = geometry;
    m.voxels.resize(n);
  }
  // Each voxel's cost d_k per direction, held in its map's array until the memberships
  // replace it; equal costs where there is no gradient.
  parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t v = b; v < e; ++v) {
      if (p.membership == OrientationMembership::Direction) {  // no gradient: a = 0, all equal
        const Dir u = directionOf(own[v]);
        const double a = anisotropyOf(own[v]);
        for (std::size_t c = 0; c < k; ++c) {
          const double cosine = dot(u, axes[c]);
          out.maps[c + offset].voxels[v] = static_cast<float>(a * (1.0 - cosine * cosine));
        }
      } else {
        const double tr = trace(tensors[v]);
        for (std::size_t c = 0; c < k; ++c)
          out.maps[c + offset].voxels[v] =
              tr > noGradient ? static_cast<float>(directionalEnergy(tensors[v], axes[c]) / tr) : 0.0f;
      }
    }
  });
  std::vector<VoxelDirection>().swap(own);  // the costs hold what the rest needs
  field = StructureTensorField{};
  if (out.averagingMm > 0.0) {
    const Dir normal = scales.planeAlongMm > 0.0 ? sharedPlaneNormal(axes) : Dir{0.0, 0.0, 0.0};
    if (norm(normal) > 0.0) {
      const PlanarKernel plane{normal, scales.planeAlongMm, scales.planeAcrossMm};
      averageCosts(out, offset, matrix, out.averagingMm, &plane);
      out.planeNormal = canonicalSign(axesToLps(normal, geometry.direction));
      out.planeAlongMm = scales.planeAlongMm;
      out.planeAcrossMm = scales.planeAcrossMm;
    } else {
      averageCosts(out, offset, matrix, out.averagingMm, nullptr);
    }
  }
  const double temperature = p.temperature;
  parallelFor(n, kGrain, [&](std::size_t b, std::size_t e) {
    std::array<double, kMaxClasses> cost{}, weight{};
    for (std::size_t v = b; v < e; ++v) {
      const double fibre = fibreWeightOf(matrix, v);
      double least = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < k; ++c) {
        cost[c] = out.maps[c + offset].voxels[v];
        least = std::min(least, cost[c]);
      }
      double sum = 0.0;
      for (std::size_t c = 0; c < k; ++c) sum += weight[c] = std::exp(-(cost[c] - least) / temperature);
      for (std::size_t c = 0; c < k; ++c)
        out.maps[c + offset].voxels[v] = static_cast<float>(fibre * weight[c] / sum);
      if (offset) out.maps[0].voxels[v] = matrix[v];
    }
  });
  for (const Dir& u : axes) out.directions.push_back(canonicalSign(normalised(axesToLps(u, geometry.direction))));

  std::vector<std::size_t> count(out.maps.size(), 0);
  for (std::size_t v = 0; v < n; ++v) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < out.maps.size(); ++c)
      if (out.maps[c].voxels[v] > out.maps[best].voxels[v]) best = c;
    ++count[best];
  }
  for (const std::size_t c : count) out.fractions.push_back(static_cast<double>(c) / static_cast<double>(n));
  report(1.0);
  return out;
}

}  // namespace dsc
