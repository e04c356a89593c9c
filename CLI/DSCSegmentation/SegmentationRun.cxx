#include "SegmentationRun.h"

#include <chrono>
#include <cstdio>

#include "ItkVolumeConversion.h"  // Modules/IO/src: the one copy of the conversion
#include "dsc/Error.h"
#include "dsc/io/ImageReader.h"
#include "itkDSCSegmentationImageFilter.h"
#include <itkCommand.h>

namespace dsc::cli {

namespace {

using FloatImage = itk::Image<float, 3>;

// A one-line progress bar on stderr, redrawn in place; silent when stderr is not a
// terminal except for a line every 10 %.
class ProgressDisplay : public itk::Command {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(ProgressDisplay);
  using Pointer = itk::SmartPointer<ProgressDisplay>;
  itkNewMacro(ProgressDisplay)
  void Execute(itk::Object* caller, const itk::EventObject& e) override {
    Execute(static_cast<const itk::Object*>(caller), e);
  }
  void Execute(const itk::Object* caller, const itk::EventObject&) override {
    const auto* po = static_cast<const itk::ProcessObject*>(caller);
    const int percent = static_cast<int>(100.0f * po->GetProgress());
    if (percent / 10 == last_ / 10 && percent != 100) return;
    last_ = percent;
    std::fprintf(stderr, "DSCSegmentation: %3d %%\n", percent);
    std::fflush(stderr);
  }

 protected:
  ProgressDisplay() = default;

 private:
  int last_ = -10;
};

}  // namespace

SegmentationOutput runSegmentation(const SegmentationOptions& o, const LoadedInput& input) {
  using Filter = itk::DSCSegmentationImageFilter<FloatImage>;
  auto filter = Filter::New();
  filter->SetNumberOfPhases(static_cast<unsigned>(o.phases));
  filter->SetAlpha(o.alpha);
  filter->SetEdgeLength(o.edgeLength);
  filter->SetMaximumNumberOfIterations(static_cast<unsigned>(o.maxIterations));
  filter->SetRelabelInterval(static_cast<unsigned>(o.relabelInterval));
  filter->SetUseOtsuInitialisation(o.otsuInit);
  if (o.probability.empty()) {
    filter->SetInput(detail::toItk(input.rescaled));
  } else {
    filter->SetUseProbabilityInputs(true);
    for (std::size_t k = 0; k < o.probability.size(); ++k) {
      const LoadedImage map = readImage(o.probability[k]);
      if (!(map.volume.geometry == input.image.volume.geometry))
        throw InputError(o.probability[k] + ": probability map does not share the input's geometry");
      for (float x : map.volume.voxels)
        if (!(x >= 0.0f && x <= 1.0f))
          throw InputError(o.probability[k] + ": probability values must lie in [0, 1]");
      filter->SetInput(static_cast<unsigned>(k), detail::toItk(map.volume));
    }
  }
  if (!o.quiet) filter->AddObserver(itk::ProgressEvent(), ProgressDisplay::New());

  const auto t0 = std::chrono::steady_clock::now();
  filter->Update();
  SegmentationOutput out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.mesh = filter->GetMeshOutput()->GetMesh();
  out.stats = filter->GetMeshOutput()->GetStats();
  out.means = filter->GetMeshOutput()->GetPhaseMeans();
  out.measures = filter->GetMeshOutput()->GetMeasures();
  out.labels = detail::fromItk(*filter->GetLabelOutput());
  return out;
}

}  // namespace dsc::cli
