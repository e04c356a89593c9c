#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <itkCurvatureAnisotropicDiffusionImageFilter.h>
#include <itkImage.h>

#include "PhaseCount.h"
#include "dsc/Error.h"
#include "dsc/baselines/OtsuLabels.h"
#include "dsc/image/VolumeStatistics.h"
#include "dsc/io/ItkVolumeConversion.h"

namespace dsc::baselines {
namespace {

using ItkImage = itk::Image<float, 3>;

// FloatVolume -> itk::Image with the same geometry; both store x fastest, so the voxels
// copy straight across.
ItkImage::Pointer toItk(const FloatVolume& volume) { return ::dsc::detail::toItk(volume); }

}  // namespace

FloatVolume curvatureDiffusion(const FloatVolume& image, int iterations, double conductance) {
  if (iterations < 0) throw ParameterError("diffusion iterations must be >= 0, got " + std::to_string(iterations));
  if (!(std::isfinite(conductance) && conductance > 0.0)) {
    throw ParameterError("diffusion conductance must be > 0, got " + std::to_string(conductance));
  }
  requireFiniteNonEmpty(image, "curvature diffusion");
  if (iterations == 0) return image;

  using Filter = itk::CurvatureAnisotropicDiffusionImageFilter<ItkImage, ItkImage>;
  auto filter = Filter::New();
  filter->SetInput(toItk(image));
  filter->SetNumberOfIterations(static_cast<unsigned>(iterations));
  filter->SetConductanceParameter(conductance);
  const auto& s = image.geometry.spacing;
  filter->SetTimeStep(0.0625 * std::min({s[0], s[1], s[2]}));
  try {
    filter->Update();
  } catch (const itk::ExceptionObject& e) {
    // Our callers know only dsc errors; ITK failing on a valid image is our bug.
    throw InternalError(std::string("curvature diffusion failed in ITK: ") + e.GetDescription());
  }
  const ItkImage* out = filter->GetOutput();
  FloatVolume result;
  result.geometry = image.geometry;
  result.voxels.assign(out->GetBufferPointer(), out->GetBufferPointer() + image.voxels.size());
  return result;
}

LabelVolume curvatureDiffusionOtsuLabels(const FloatVolume& image, int phases, int iterations,
                                         double conductance) {
  detail::requirePhaseCount(phases);
  return otsuLabels(curvatureDiffusion(image, iterations, conductance), phases);
}

}  // namespace dsc::baselines
