#include "dsc/phantom/GeneratePhantom.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/ElectrodePhantom.h"
#include "dsc/phantom/GaussianNoise.h"
#include "dsc/phantom/LaminatePhantom.h"
#include "dsc/phantom/LayersPhantom.h"

namespace dsc {

PhantomVolumes rasterizePhantom(const Phantom& phantom, const ImageGeometry& geometry,
                                const std::vector<double>& intensities, int supersampling) {
  if (static_cast<int>(intensities.size()) != phantom.phaseCount()) {
    throw ParameterError("one intensity per phantom phase is needed");
  }
  if (supersampling < 1) throw ParameterError("supersampling must be >= 1");
  PhantomVolumes out;
  out.image.geometry = geometry;
  out.labels.geometry = geometry;
  out.image.voxels.resize(geometry.voxelCount());
  out.labels.voxels.resize(geometry.voxelCount());
  const auto& d = geometry.direction;
  const auto& s = geometry.spacing;
  // Physical point of continuous index (x, y, z).
  auto world = [&](double x, double y, double z) {
    const double lx = x * s[0], ly = y * s[1], lz = z * s[2];
    return Point3{geometry.origin[0] + d[0] * lx + d[1] * ly + d[2] * lz,
                  geometry.origin[1] + d[3] * lx + d[4] * ly + d[5] * lz,
                  geometry.origin[2] + d[6] * lx + d[7] * ly + d[8] * lz};
  };
  const int n = supersampling;
  const double weight = 1.0 / (static_cast<double>(n) * n * n);
  // Each row of voxels tests only the shapes whose bounds meet the row's local bounds
  // (its two ends, widened by a voxel's half diagonal for the sub-samples): phantoms of
  // hundreds of particles stay linear in the voxel count.
  const double halfDiagonal = 0.5 * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  std::vector<ShapeBounds> bounds;
  for (const PaintedShape& shape : phantom.shapes()) bounds.push_back(shapeBounds(shape.shape));
  std::vector<int> candidates;
  auto labelAt = [&](double x, double y, double z) { return phantom.labelAmong(phantom.toLocal(world(x, y, z)), candidates); };
  for (int k = 0; k < geometry.size[2]; ++k) {
    for (int j = 0; j < geometry.size[1]; ++j) {
      const Point3 a = phantom.toLocal(world(-0.5, j, k)), b = phantom.toLocal(world(geometry.size[0] - 0.5, j, k));
      candidates.clear();
      for (std::size_t q = 0; q < bounds.size(); ++q) {
        bool meets = true;
        for (int c = 0; c < 3; ++c)
          meets = meets && std::min(a[c], b[c]) - halfDiagonal <= bounds[q].hi[c] &&
                  std::max(a[c], b[c]) + halfDiagonal >= bounds[q].lo[c];
        if (meets) candidates.push_back(static_cast<int>(q));
      }
      for (int i = 0; i < geometry.size[0]; ++i) {
        const std::size_t idx = out.image.linearIndex(i, j, k);
        const int centreLabel = labelAt(i, j, k);
        out.labels.voxels[idx] = static_cast<unsigned char>(centreLabel);
        if (n == 1) {
          out.image.voxels[idx] = static_cast<float>(intensities[static_cast<std::size_t>(centreLabel)]);
          continue;
        }
        double sum = 0.0;
        for (int c = 0; c < n; ++c) {
          for (int bb = 0; bb < n; ++bb) {
            for (int aa = 0; aa < n; ++aa) {
              const int label = labelAt(i + (aa + 0.5) / n - 0.5, j + (bb + 0.5) / n - 0.5, k + (c + 0.5) / n - 0.5);
              sum += intensities[static_cast<std::size_t>(label)];
            }
          }
        }
        out.image.voxels[idx] = static_cast<float>(sum * weight);
      }
    }
  }
  return out;
}

Phantom makePhantom(const PhantomParameters& parameters) {
  if (parameters.layout == PhantomLayout::Laminate)
    throw ParameterError("the laminate phantom is not made of shapes (its labels are plies, not grey values)");
  if (parameters.layout == PhantomLayout::Layers) return makeLayersPhantom(parameters);
  return parameters.layout == PhantomLayout::Electrode ? makeElectrodePhantom(parameters)
                                                       : makeDefaultPhantom(parameters);
}

PhantomVolumes generatePhantom(const PhantomParameters& parameters) {
  PhantomVolumes out = parameters.layout == PhantomLayout::Laminate
                           ? rasterizeLaminate(parameters)  // validates
                           : rasterizePhantom(makePhantom(parameters), phantomGeometry(parameters),
                                              phaseIntensities(parameters), parameters.supersampling);
  if (parameters.blurSigma > 0.0) out.image = gaussianBlur(out.image, parameters.blurSigma);
  addGaussianNoise(out.image, parameters.noiseVariance, parameters.seed);
  return out;
}

}  // namespace dsc
