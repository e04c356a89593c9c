#include "dsc/phantom/LaminatePhantom.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "dsc/Parallel.h"

namespace dsc {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kLayoutSeed = 20261220;
constexpr double kPitch = 4.0, kRadius = 1.5, kGap = 3.0;  // voxel lengths
constexpr int kPockets = 6;

// A jitter in [-1, 1) per fibre, from its indices: a hash, so no table is needed.
double jitter(long m, long n, int ply, int axis) {
  std::uint64_t h = static_cast<std::uint64_t>(m) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(n) * 0xC2B2AE3D27D4EB4Full ^
                    static_cast<std::uint64_t>(ply * 2 + axis) * 0x165667B19E3779F9ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

struct Pocket {
  double centre[3], radius[3];
};

struct Layout {
  double voxel = 1.0, ply = 0.0, height = 0.0;
  std::vector<Pocket> pockets;

  // The ply at height z (mm), -1 in a resin layer.
  int plyAt(double z) const {
    for (int k = 0; k < 4; ++k) {
      const double bottom = k * (ply + kGap * voxel);
      if (z >= bottom && z < bottom + ply) return k;
    }
    return -1;
  }
  bool inPocket(const double q[3]) const {
    for (const Pocket& p : pockets) {
      double r = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = (q[a] - p.centre[a]) / p.radius[a];
        r += d * d;
      }
      if (r < 1.0) return true;
    }
    return false;
  }
  // Whether q lies in a fibre of ply k.
  bool inFibre(const double q[3], int k) const {
    const double angle = kLaminatePlyAngles[k] * kPi / 180.0;
    const double pitch = kPitch * voxel, radius = kRadius * voxel;
    const double s = -std::sin(angle) * q[0] + std::cos(angle) * q[1];  // across the fibres, in the ply
    const double t = q[2] - k * (ply + kGap * voxel);                    // up from the ply's bottom
    // Rows from face to face of the ply: the first and the last touch its faces, so a
    // ply's extent is the envelope of its fibres.
    const long rows = std::max(2L, std::lround((ply - 2.0 * radius) / (pitch * std::sqrt(3.0) / 2.0)) + 1);
    const double rowPitch = (ply - 2.0 * radius) / static_cast<double>(rows - 1);
    const long row = static_cast<long>(std::floor((t - radius) / rowPitch + 0.5));
    for (long n = std::max(0L, row - 1); n <= std::min(rows - 1, row + 1); ++n) {
      const double shift = (n % 2 != 0) ? 0.5 * pitch : 0.0;
      const long col = static_cast<long>(std::floor((s - shift) / pitch));
      const bool face = n == 0 || n == rows - 1;  // no vertical jitter: the rows stay inside
      for (long m = col - 1; m <= col + 1; ++m) {
        const double cs = (static_cast<double>(m) + 0.5) * pitch + shift + 0.12 * pitch * jitter(m, n, k, 0);
        const double ct = radius + static_cast<double>(n) * rowPitch + (face ? 0.0 : 0.12 * pitch * jitter(m, n, k, 1));
        if ((s - cs) * (s - cs) + (t - ct) * (t - ct) < radius * radius) return true;
      }
    }
    return false;
  }
};

Layout makeLayout(const PhantomParameters& p) {
  Layout l;
  l.voxel = std::min({p.spacing[0], p.spacing[1], p.spacing[2]});
  double extent[3];
  for (int a = 0; a < 3; ++a) extent[a] = p.size[a] * p.spacing[a];
  // Voxel centres lie at index * spacing; the box spans half a voxel beyond them.
  l.height = extent[2];
  l.ply = (extent[2] - 3.0 * kGap * l.voxel) / 4.0;
  std::mt19937_64 engine(kLayoutSeed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int i = 0; i < kPockets; ++i) {
    Pocket q;
    const int k = i % 4;
    const double bottom = k * (l.ply + kGap * l.voxel);
    for (int a = 0; a < 2; ++a) q.centre[a] = uniform(0.15, 0.85) * extent[a];
    q.centre[2] = bottom + uniform(0.3, 0.7) * l.ply;
    for (int a = 0; a < 2; ++a) q.radius[a] = uniform(5.0, 9.0) * l.voxel;
    q.radius[2] = std::min(uniform(4.0, 7.0) * l.voxel, 0.3 * l.ply);
    l.pockets.push_back(q);
  }
  return l;
}

}  // namespace

PhantomVolumes rasterizeLaminate(const PhantomParameters& p) {
  validate(p);
  const Layout layout = makeLayout(p);
  const std::vector<double> grey = phaseIntensities(p);  // resin, fibre
  PhantomVolumes out;
  out.image.geometry = out.labels.geometry = phantomGeometry(p);
  const std::size_t n = out.image.geometry.voxelCount();
  out.image.voxels.resize(n);
  out.labels.voxels.resize(n);
  const int s = p.supersampling;
  const auto& size = p.size;
  // Slices of k in parallel, each writing its own voxels.
  parallelFor(static_cast<std::size_t>(size[2]), 1, [&](std::size_t kBegin, std::size_t kEnd) {
    for (std::size_t kk = kBegin; kk < kEnd; ++kk)
      for (int j = 0; j < size[1]; ++j)
        for (int i = 0; i < size[0]; ++i) {
          const int idx[3] = {i, j, static_cast<int>(kk)};
          double centre[3];
          for (int a = 0; a < 3; ++a) centre[a] = (idx[a] + 0.5) * p.spacing[a];  // from the box's corner
          const int ply = layout.plyAt(centre[2]);
          const std::size_t v = out.labels.linearIndex(i, j, static_cast<int>(kk));
          out.labels.voxels[v] = static_cast<std::uint8_t>(ply < 0 || layout.inPocket(centre) ? 0 : ply + 1);
          double sum = 0.0;
          for (int a = 0; a < s; ++a)
            for (int b = 0; b < s; ++b)
              for (int c = 0; c < s; ++c) {
                const double q[3] = {(idx[0] + (a + 0.5) / s) * p.spacing[0], (idx[1] + (b + 0.5) / s) * p.spacing[1],
                                     (idx[2] + (c + 0.5) / s) * p.spacing[2]};
                const int k = layout.plyAt(q[2]);
                const bool fibre = k >= 0 && !layout.inPocket(q) && layout.inFibre(q, k);
                sum += fibre ? grey[1] : grey[0];
              }
          out.image.voxels[v] = static_cast<float>(sum / (s * s * s));
        }
  });
  return out;
}

}  // namespace dsc
