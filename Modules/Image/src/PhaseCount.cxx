#include "dsc/image/PhaseCount.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/MixtureThresholds.h"
#include "dsc/image/ThresholdClasses.h"

namespace dsc {

namespace {

constexpr int kMaxClasses = 255;

// The voxel grid as the passes walk it: slabs of whole slices, one chunk each.
struct Grid {
  int nx = 0, ny = 0, nz = 0;
  std::size_t slice = 0;
  double faceArea[3] = {0.0, 0.0, 0.0};  // voxel areas, times 2/3 for the staircase
  std::size_t slabGrain = 1;             // slices per chunk

  explicit Grid(const ImageGeometry& g) : nx(g.size[0]), ny(g.size[1]), nz(g.size[2]) {
    slice = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    const double voxelArea = std::pow(g.spacing[0] * g.spacing[1] * g.spacing[2], 2.0 / 3.0);
    faceArea[0] = 2.0 / 3.0 * g.spacing[1] * g.spacing[2] / voxelArea;
    faceArea[1] = 2.0 / 3.0 * g.spacing[0] * g.spacing[2] / voxelArea;
    faceArea[2] = 2.0 / 3.0 * g.spacing[0] * g.spacing[1] / voxelArea;
    slabGrain = std::max<std::size_t>(1, (std::size_t{1} << 16) / std::max<std::size_t>(1, slice));
  }
  std::size_t index(int x, int y, std::size_t z) const {
    return static_cast<std::size_t>(x) + static_cast<std::size_t>(nx) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(ny) * z);
  }
};

struct ClassSums {
  std::vector<double> count, sum, squares;  // per class
  double faces = 0.0;                       // area of the faces between classes
};

// Per-class sums and the interface area, chunk by chunk and combined in chunk order.
ClassSums sumClasses(const FloatVolume& image, const std::vector<std::uint8_t>& cls,
                     const std::vector<std::uint8_t>& excluded, int k, const Grid& grid) {
  const bool masked = !excluded.empty();
  std::vector<ClassSums> chunks(chunkCount(static_cast<std::size_t>(grid.nz), grid.slabGrain));
  parallelChunks(static_cast<std::size_t>(grid.nz), grid.slabGrain, [&](std::size_t chunk, std::size_t z0, std::size_t z1) {
    ClassSums& s = chunks[chunk];
    s.count.assign(static_cast<std::size_t>(k), 0.0);
    s.sum.assign(static_cast<std::size_t>(k), 0.0);
    s.squares.assign(static_cast<std::size_t>(k), 0.0);
    for (std::size_t z = z0; z < z1; ++z)
      for (int y = 0; y < grid.ny; ++y)
        for (int x = 0; x < grid.nx; ++x) {
          const std::size_t i = grid.index(x, y, z);
          if (masked && excluded[i]) continue;
          const std::uint8_t c = cls[i];
          const double v = image.voxels[i];
          s.count[c] += 1.0;
          s.sum[c] += v;
          s.squares[c] += v * v;
          const bool inside[3] = {x + 1 < grid.nx, y + 1 < grid.ny, z + 1 < static_cast<std::size_t>(grid.nz)};
          const std::size_t step[3] = {1, static_cast<std::size_t>(grid.nx), grid.slice};
          for (int a = 0; a < 3; ++a) {
            if (!inside[a]) continue;
            const std::size_t j = i + step[a];
            if (!(masked && excluded[j]) && cls[j] != c) s.faces += grid.faceArea[a];
          }
        }
  });
  ClassSums total;
  total.count.assign(static_cast<std::size_t>(k), 0.0);
  total.sum = total.count;
  total.squares = total.count;
  for (const ClassSums& s : chunks) {
    for (std::size_t c = 0; c < static_cast<std::size_t>(k); ++c) {
      total.count[c] += s.count[c];
      total.sum[c] += s.sum[c];
      total.squares[c] += s.squares[c];
    }
    total.faces += s.faces;
  }
  return total;
}

// One sweep of iterated conditional modes on the energy: every voxel takes the class of
// lowest (I - c)^2 + alpha * (area of its faces to other classes), the voxels of one
// parity (x + y + z) at a time, so that none reads a neighbour changed in the same pass.
void sweepClasses(const FloatVolume& image, std::vector<std::uint8_t>& cls, const std::vector<std::uint8_t>& excluded,
                  const std::vector<double>& means, double alpha, const Grid& grid) {
  const bool masked = !excluded.empty();
  const int k = static_cast<int>(means.size());
  for (int parity = 0; parity < 2; ++parity)
    parallelFor(static_cast<std::size_t>(grid.nz), grid.slabGrain, [&](std::size_t z0, std::size_t z1) {
      double agree[kMaxClasses];
      for (std::size_t z = z0; z < z1; ++z)
        for (int y = 0; y < grid.ny; ++y)
          for (int x = static_cast<int>((z + static_cast<std::size_t>(y) + static_cast<std::size_t>(parity)) % 2);
               x < grid.nx; x += 2) {
            const std::size_t i = grid.index(x, y, z);
            if (masked && excluded[i]) continue;
            std::fill(agree, agree + k, 0.0);
            double around = 0.0;
            auto neighbour = [&](std::size_t j, double area) {
              if (masked && excluded[j]) return;
              agree[cls[j]] += area;
              around += area;
            };
            if (x > 0) neighbour(i - 1, grid.faceArea[0]);
            if (x + 1 < grid.nx) neighbour(i + 1, grid.faceArea[0]);
            if (y > 0) neighbour(i - static_cast<std::size_t>(grid.nx), grid.faceArea[1]);
            if (y + 1 < grid.ny) neighbour(i + static_cast<std::size_t>(grid.nx), grid.faceArea[1]);
            if (z > 0) neighbour(i - grid.slice, grid.faceArea[2]);
            if (z + 1 < static_cast<std::size_t>(grid.nz)) neighbour(i + grid.slice, grid.faceArea[2]);
            const double v = image.voxels[i];
            auto cost = [&](int c) {
              const double d = v - means[static_cast<std::size_t>(c)];
              return d * d + alpha * (around - agree[c]);
            };
            int best = cls[i];  // kept on a tie
            double bestCost = cost(best);
            for (int c = 0; c < k; ++c) {
              const double e = cost(c);
              if (e < bestCost) {
                best = c;
                bestCost = e;
              }
            }
            cls[i] = static_cast<std::uint8_t>(best);
          }
    });
}

std::vector<double> classMeans(const ClassSums& s) {
  std::vector<double> means(s.count.size(), 0.0);
  for (std::size_t c = 0; c < means.size(); ++c) means[c] = s.count[c] > 0.0 ? s.sum[c] / s.count[c] : 0.0;
  return means;
}

PhaseCountCandidate scoreCount(const FloatVolume& image, const FloatVolume& smoothed, const std::vector<double>& thresholds,
                               const std::vector<std::uint8_t>& excluded, const PhaseCountParameters& p,
                               const Grid& grid, std::vector<std::uint8_t>& cls,
                               const std::function<void()>& passDone) {
  const int k = static_cast<int>(thresholds.size()) + 1;
  thresholdClasses(smoothed, thresholds, cls);
  ClassSums s = sumClasses(image, cls, excluded, k, grid);
  if (passDone) passDone();
  for (int sweep = 0; sweep < p.sweeps; ++sweep) {
    sweepClasses(image, cls, excluded, classMeans(s), p.alpha, grid);
    s = sumClasses(image, cls, excluded, k, grid);
    if (passDone) passDone();
  }
  PhaseCountCandidate out;
  out.phases = k;
  out.interfaceArea = s.faces;
  double voxels = 0.0;
  for (double n : s.count) voxels += n;
  for (std::size_t c = 0; c < s.count.size(); ++c) {
    const double n = s.count[c];
    if (n < p.minClassFraction * voxels || n <= 0.0) out.counted = false;
    const double mean = n > 0.0 ? s.sum[c] / n : 0.0;
    out.means.push_back(mean);
    out.dataTerm += std::max(0.0, s.squares[c] - mean * s.sum[c]);
  }
  std::sort(out.means.begin(), out.means.end());
  out.energy = out.dataTerm + p.alpha * out.interfaceArea;
  return out;
}

}  // namespace

PhaseCountChoice choosePhaseCount(const FloatVolume& image, const FloatVolume& smoothed,
                                  const IntensityHistogram& histogram, const std::vector<std::uint8_t>& excluded,
                                  const PhaseCountParameters& p, const std::function<void()>& passDone) {
  if (p.minPhases < 2 || p.maxPhases < p.minPhases || p.maxPhases > kMaxClasses)
    throw ParameterError("phase count: need 2 <= min <= max <= 255");
  if (!(p.alpha >= 0.0 && p.alpha < 1e6)) throw ParameterError("phase count: alpha must be in [0, 1e6)");
  if (p.sweeps < 0 || p.sweeps > 1000) throw ParameterError("phase count: sweeps must be in [0, 1000]");
  if (!(p.minClassFraction >= 0.0 && p.minClassFraction < 1.0))
    throw ParameterError("phase count: the class fraction must be in [0, 1)");
  if (image.voxels.size() != image.geometry.voxelCount() || !(smoothed.geometry.size == image.geometry.size) ||
      smoothed.voxels.size() != image.voxels.size())
    throw ParameterError("phase count: the image and its smoothed copy must have the same size");
  if (!excluded.empty() && excluded.size() != image.voxels.size())
    throw ParameterError("phase count: the mask must have one value per voxel");
  if (image.voxels.empty() ||
      (!excluded.empty() && std::count(excluded.begin(), excluded.end(), std::uint8_t{0}) == 0))
    throw InputError("phase count: no voxel in the model");

  const Grid grid(image.geometry);
  std::vector<std::uint8_t> cls(image.voxels.size(), 0);
  PhaseCountChoice out;
  const PhaseCountCandidate* best = nullptr;
  const int maxPhases = std::min(p.maxPhases, histogram.binCount());
  for (int k = p.minPhases; k <= maxPhases; ++k)
    out.candidates.push_back(scoreCount(image, smoothed, fitMixtureThresholds(histogram, k).thresholds, excluded, p, grid, cls,
                                        passDone));
  for (const PhaseCountCandidate& c : out.candidates)
    if (c.counted && (!best || c.energy < best->energy)) best = &c;
  out.phases = best ? best->phases : p.minPhases;
  return out;
}

}  // namespace dsc
