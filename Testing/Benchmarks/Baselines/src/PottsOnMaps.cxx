#include "dsc/baselines/PottsOnMaps.h"

#include <cmath>
#include <cstdint>

#include "dsc/Error.h"

namespace dsc::baselines {

namespace {

void check(const std::vector<FloatVolume>& maps) {
  if (maps.size() < 2 || maps.size() > 255) throw ParameterError("pottsOnMaps: 2..255 maps needed");
  for (const FloatVolume& m : maps)
    if (!(m.geometry == maps[0].geometry) || m.voxels.size() != maps[0].geometry.voxelCount())
      throw ParameterError("pottsOnMaps: the maps must share one grid");
}

}  // namespace

LabelVolume argmaxLabels(const std::vector<FloatVolume>& maps) {
  check(maps);
  LabelVolume out;
  out.geometry = maps[0].geometry;
  out.voxels.resize(maps[0].voxels.size());
  for (std::size_t v = 0; v < out.voxels.size(); ++v) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < maps.size(); ++k)
      if (maps[k].voxels[v] > maps[best].voxels[v]) best = k;
    out.voxels[v] = static_cast<std::uint8_t>(best);
  }
  return out;
}

LabelVolume pottsOnMapsLabels(const std::vector<FloatVolume>& maps, double beta, int maxSweeps) {
  if (!(std::isfinite(beta) && beta >= 0.0) || maxSweeps < 1) throw ParameterError("pottsOnMaps: beta >= 0, sweeps >= 1");
  LabelVolume labels = argmaxLabels(maps);
  const auto& size = labels.geometry.size;
  const int nx = size[0], ny = size[1], nz = size[2];
  const std::size_t phases = maps.size();
  std::vector<double> cost(phases);
  for (int sweep = 0; sweep < maxSweeps; ++sweep) {
    long changed = 0;
    for (int colour = 0; colour < 2; ++colour)
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = (colour + j + k) % 2; i < nx; i += 2) {
            const std::size_t v = labels.linearIndex(i, j, k);
            for (std::size_t p = 0; p < phases; ++p) {
              const double d = 1.0 - maps[p].voxels[v];
              cost[p] = d * d;
            }
            const auto neighbour = [&](int a, int b, int c) {
              const std::uint8_t l = labels.at(a, b, c);
              for (std::size_t p = 0; p < phases; ++p)
                if (p != l) cost[p] += beta;
            };
            if (i > 0) neighbour(i - 1, j, k);
            if (i + 1 < nx) neighbour(i + 1, j, k);
            if (j > 0) neighbour(i, j - 1, k);
            if (j + 1 < ny) neighbour(i, j + 1, k);
            if (k > 0) neighbour(i, j, k - 1);
            if (k + 1 < nz) neighbour(i, j, k + 1);
            std::size_t best = labels.voxels[v];
            for (std::size_t p = 0; p < phases; ++p)
              if (cost[p] < cost[best]) best = p;
            if (best != labels.voxels[v]) {
              labels.voxels[v] = static_cast<std::uint8_t>(best);
              ++changed;
            }
          }
    if (changed == 0) break;
  }
  return labels;
}

}  // namespace dsc::baselines
