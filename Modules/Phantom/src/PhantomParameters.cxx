#include "dsc/phantom/PhantomParameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "dsc/Error.h"
#include "dsc/image/SeparableFilter.h"

namespace dsc {

void validate(const PhantomParameters& p) {
  for (int a = 0; a < 3; ++a) {
    if (p.size[a] < 8 || p.size[a] > 4096) throw ParameterError("phantom size must be 8..4096 voxels per axis");
    if (!(std::isfinite(p.spacing[a]) && p.spacing[a] > 0.0)) throw ParameterError("phantom spacing must be > 0");
    if (!std::isfinite(p.origin[a])) throw ParameterError("phantom origin must be finite");
  }
  if (p.phases < 2 || p.phases > 8) {
    throw ParameterError("phantom phases must be 2..8, got " + std::to_string(p.phases));
  }
  if (p.layout == PhantomLayout::Electrode && p.phases != 3)
    throw ParameterError("the electrode phantom has 3 phases (pores, particles, network)");
  if (p.layout == PhantomLayout::Layers && p.phases != 3)
    throw ParameterError("the layers phantom has 3 phases (two slab phases and the layers between them)");
  if (p.layout == PhantomLayout::Laminate && p.phases != 5)
    throw ParameterError("the laminate phantom has 5 phases (resin and plies of four fibre directions)");
  if (p.layout == PhantomLayout::Laminate && !p.intensities.empty() && p.intensities.size() != 2)
    throw ParameterError("the laminate phantom takes two intensities: resin, fibre");
  if (!p.intensities.empty()) {
    if (p.layout != PhantomLayout::Laminate && static_cast<int>(p.intensities.size()) != p.phases) {
      throw ParameterError("give one intensity per phase (" + std::to_string(p.phases) + ")");
    }
    for (std::size_t k = 0; k < p.intensities.size(); ++k) {
      const double v = p.intensities[k];
      if (!(v >= 0.0 && v <= 1.0)) throw ParameterError("phase intensities must lie in [0,1]");
      if (k > 0 && !(v > p.intensities[k - 1])) {
        throw ParameterError("phase intensities must increase strictly (label k = k-th darkest phase)");
      }
    }
  }
  if (!(std::isfinite(p.blurSigma) && p.blurSigma >= 0.0)) throw ParameterError("blur sigma must be >= 0");
  if (p.blurSigma > widestGaussianScaleMm(p.spacing)) {
    std::ostringstream text;
    text << "blur sigma must be at most " << kMaxGaussianScaleVoxels << " voxel lengths ("
         << widestGaussianScaleMm(p.spacing) << " mm)";
    throw ParameterError(text.str());
  }
  if (!(std::isfinite(p.noiseVariance) && p.noiseVariance >= 0.0)) {
    throw ParameterError("noise variance must be >= 0");
  }
  if (p.supersampling < 1 || p.supersampling > 8) throw ParameterError("supersampling must be 1..8");
  if (!isOrthonormal(p.direction, 1e-6)) throw ParameterError("the direction matrix must be orthonormal");
}

std::vector<double> phaseIntensities(const PhantomParameters& p) {
  if (!p.intensities.empty()) return p.intensities;
  if (p.layout == PhantomLayout::Electrode) return {0.15, 0.55, 0.85};
  if (p.layout == PhantomLayout::Laminate) return {0.3, 0.7};
  std::vector<double> v;
  for (int k = 0; k < p.phases; ++k) v.push_back(static_cast<double>(k) / (p.phases - 1));
  return v;
}

ImageGeometry phantomGeometry(const PhantomParameters& p) {
  ImageGeometry g;
  g.size = p.size;
  g.spacing = p.spacing;
  g.origin = p.origin;
  g.direction = p.direction;
  return g;
}

}  // namespace dsc
