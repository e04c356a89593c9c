#include "dsc/image/EdgePreservingDiffusion.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/HugePages.h"
#include "dsc/Parallel.h"

namespace dsc {

void checkDiffusionParameters(const DiffusionParameters& p) {
  if (p.iterations < 0 || p.iterations > 1000) throw ParameterError("diffusion iterations must be in 0..1000");
  if (!(p.timeStep > 0.0 && p.timeStep <= 1.0 / 6.0)) throw ParameterError("diffusion time step must be in (0, 1/6]");
  if (!(std::isfinite(p.conductance) && p.conductance > 0.0))
    throw ParameterError("diffusion conductance must be positive");
}

FloatVolume edgePreservingDiffusion(const FloatVolume& volume, const DiffusionParameters& p) {
  checkDiffusionParameters(p);
  FloatVolume out;
  out.geometry = volume.geometry;
  resizeOnHugePages(out.voxels, volume.voxels.size());
  std::copy(volume.voxels.begin(), volume.voxels.end(), out.voxels.begin());
  if (p.iterations == 0 || volume.voxels.empty()) return out;
  const auto& size = volume.geometry.size;
  const auto& h = volume.geometry.spacing;
  const std::size_t nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]),
                    nz = static_cast<std::size_t>(size[2]);
  const std::size_t stride[3] = {1, nx, nx * ny};
  const std::size_t extent[3] = {nx, ny, nz};
  const double hMin = std::min({h[0], h[1], h[2]});

  // K from the mean absolute difference between neighbours along each axis (per mm),
  // summed per z slice and then in slice order: the same for any thread count.
  std::vector<double> sliceSum(nz, 0.0), sliceCount(nz, 0.0);
  parallelFor(nz, 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      double sum = 0.0, count = 0.0;  // in registers: the sums of the slice, in its order
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t v = i + nx * (j + ny * k);
          const std::size_t at[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            if (at[a] + 1 >= extent[a]) continue;
            sum += std::abs(volume.voxels[v + stride[a]] - volume.voxels[v]) / h[a];
            count += 1.0;
          }
        }
      sliceSum[k] = sum;
      sliceCount[k] = count;
    }
  });
  double sum = 0.0, count = 0.0;
  for (std::size_t k = 0; k < nz; ++k) {
    sum += sliceSum[k];
    count += sliceCount[k];
  }
  if (!(count > 0.0 && sum > 0.0)) return out;  // constant image
  const double K = p.conductance * sum / count;
  const double invK2 = 1.0 / (K * K);
  const double dt = p.timeStep * hMin * hMin;

  const double w[3] = {1.0 / (h[0] * h[0]), 1.0 / (h[1] * h[1]), 1.0 / (h[2] * h[2])};
  // The flux from a neighbour that differs by d along axis a.
  auto flux = [&](double d, int a) {
    const double g = d / h[a];
    return w[a] * d / (1.0 + g * g * invK2);
  };
  std::vector<float> next;
  resizeOnHugePages(next, out.voxels.size());
  for (int it = 0; it < p.iterations; ++it) {
    const float* u = out.voxels.data();
    float* un = next.data();
    // The flux between two neighbours is computed once: the back flux of a voxel is
    // minus the forward flux of the neighbour behind it (exactly, in floating point),
    // kept from the previous voxel, row or slice of the chunk where that was an interior
    // one. The sums are the same, in the same order. Chunks of a few slices, so that
    // most slices find the one behind them in their chunk.
    constexpr std::size_t kSlicesPerChunk = 4;
    parallelFor(nz, kSlicesPerChunk, [&](std::size_t k0, std::size_t k1) {
      std::vector<double> forwardX(nx), forwardY(nx), forwardZ(nx), previousY(nx), previousZ(nx * ny);
      for (std::size_t k = k0; k < k1; ++k) {
        // Slice k - 1's forward fluxes along z are in previousZ when it was this chunk's
        // and an interior slice.
        const bool haveZ = k > k0 && k > 1;
        for (std::size_t j = 0; j < ny; ++j) {
          const std::size_t row = nx * (j + ny * k);
          // Zero flux across the border (the edge voxel mirrored).
          auto atBorder = [&](std::size_t i) {
            const std::size_t v = row + i;
            const std::size_t at[3] = {i, j, k};
            const double c = u[v];
            double f = 0.0;
            for (int a = 0; a < 3; ++a) {
              if (at[a] > 0) f += flux(u[v - stride[a]] - c, a);
              if (at[a] + 1 < extent[a]) f += flux(u[v + stride[a]] - c, a);
            }
            un[v] = static_cast<float>(c + dt * f);
          };
          if (j == 0 || j + 1 == ny || k == 0 || k + 1 == nz || nx < 3) {
            for (std::size_t i = 0; i < nx; ++i) atBorder(i);
            continue;
          }
          atBorder(0);
          // Away from the border: the same sum in the same order, without its tests.
          const float* r = u + row;
          const float *below = r - stride[1], *above = r + stride[1];
          const float *back = r - stride[2], *front = r + stride[2];
          const bool haveY = j > 1;  // row j - 1 was an interior row of this slice
          for (std::size_t i = 0; i + 1 < nx; ++i) forwardX[i] = flux(double(r[i + 1]) - double(r[i]), 0);
          for (std::size_t i = 1; i + 1 < nx; ++i) {
            forwardY[i] = flux(double(above[i]) - double(r[i]), 1);
            forwardZ[i] = flux(double(front[i]) - double(r[i]), 2);
          }
          double* z = previousZ.data() + nx * j;
          for (std::size_t i = 1; i + 1 < nx; ++i) {
            const double c = r[i];
            double f = 0.0;
            f += -forwardX[i - 1];
            f += forwardX[i];
            f += haveY ? -previousY[i] : flux(below[i] - c, 1);
            f += forwardY[i];
            f += haveZ ? -z[i] : flux(back[i] - c, 2);
            f += forwardZ[i];
            un[row + i] = static_cast<float>(c + dt * f);
          }
          atBorder(nx - 1);
          std::swap(previousY, forwardY);
          std::copy(forwardZ.begin() + 1, forwardZ.end() - 1, z + 1);
        }
      }
    });
    out.voxels.swap(next);
    if (p.afterStep) p.afterStep();
  }
  return out;
}

}  // namespace dsc
