#include "dsc/image/EdgePreservingDiffusion.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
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
  FloatVolume out = volume;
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
    for (std::size_t k = k0; k < k1; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t v = i + nx * (j + ny * k);
          const std::size_t at[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            if (at[a] + 1 >= extent[a]) continue;
            sliceSum[k] += std::abs(volume.voxels[v + stride[a]] - volume.voxels[v]) / h[a];
            sliceCount[k] += 1.0;
          }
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

  std::vector<float> next(out.voxels.size());
  for (int it = 0; it < p.iterations; ++it) {
    const std::vector<float>& u = out.voxels;
    parallelFor(nz, 1, [&](std::size_t k0, std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k)
        for (std::size_t j = 0; j < ny; ++j)
          for (std::size_t i = 0; i < nx; ++i) {
            const std::size_t v = i + nx * (j + ny * k);
            const std::size_t at[3] = {i, j, k};
            const double c = u[v];
            double flux = 0.0;
            for (int a = 0; a < 3; ++a) {
              const double w = 1.0 / (h[a] * h[a]);
              // Zero flux across the border (the edge voxel mirrored).
              if (at[a] > 0) {
                const double d = u[v - stride[a]] - c, g = d / h[a];
                flux += w * d / (1.0 + g * g * invK2);
              }
              if (at[a] + 1 < extent[a]) {
                const double d = u[v + stride[a]] - c, g = d / h[a];
                flux += w * d / (1.0 + g * g * invK2);
              }
            }
            next[v] = static_cast<float>(c + dt * flux);
          }
    });
    out.voxels.swap(next);
    if (p.afterStep) p.afterStep();
  }
  return out;
}

}  // namespace dsc
