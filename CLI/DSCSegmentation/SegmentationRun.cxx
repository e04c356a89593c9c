#include "SegmentationRun.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/Error.h"
#include "dsc/image/ProbabilityMaps.h"
#include "dsc/io/ImageReader.h"
#include "itkDSCSegmentationImageFilter.h"
#include "RunControl.h"
#include <itkCommand.h>

namespace dsc::cli {

namespace {

using FloatImage = itk::Image<float, 3>;

// Forwards the filter's progress to the reporter and asks the filter to abort once a
// cancel signal has arrived (the engine checks after every iteration).
class ProgressObserver : public itk::Command {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(ProgressObserver);
  using Pointer = itk::SmartPointer<ProgressObserver>;
  itkNewMacro(ProgressObserver)
  void SetReporter(ProgressReporter* reporter) { reporter_ = reporter; }
  void Execute(itk::Object* caller, const itk::EventObject&) override {
    auto* po = static_cast<itk::ProcessObject*>(caller);
    if (cancelSignal() != 0) po->AbortGenerateDataOn();
    if (reporter_) reporter_->stageProgress(po->GetProgress());
  }
  void Execute(const itk::Object* caller, const itk::EventObject&) override {
    if (reporter_) reporter_->stageProgress(static_cast<const itk::ProcessObject*>(caller)->GetProgress());
  }

 protected:
  ProgressObserver() = default;

 private:
  ProgressReporter* reporter_ = nullptr;
};

}  // namespace

SegmentationOutput runSegmentation(const SegmentationOptions& o, LoadedInput& input,
                                   ProgressReporter* progress, std::vector<FloatVolume>* computedMaps,
                                   bool returnMaps) {
  using Filter = itk::DSCSegmentationImageFilter<FloatImage>;
  auto filter = Filter::New();
  filter->SetNumberOfPhases(static_cast<unsigned>(o.phases));
  filter->SetAlpha(o.alpha);
  filter->SetBlurSigma(o.blurSigma);
  filter->SetEdgeLength(o.edgeLength);
  filter->SetMaximumNumberOfIterations(static_cast<unsigned>(o.maxIterations));
  filter->SetNumberOfThreads(static_cast<unsigned>(o.threads));
  filter->SetMemoryLimit(o.memoryLimit);
  filter->SetRelabelInterval(static_cast<unsigned>(o.relabelInterval));
  filter->SetUseOtsuInitialisation(o.initialisation == Initialisation::Otsu);
  filter->SetInterfaceFairing(o.fairing);
  filter->SetRefineThinLayers(o.thinLayers);
  filter->SetSampling(o.sampling == Sampling::Linear    ? Filter::SamplingEnum::Linear
                      : o.sampling == Sampling::Nearest ? Filter::SamplingEnum::Nearest
                                                        : Filter::SamplingEnum::Auto);
  itk::Image<unsigned char, 3>::Pointer mask, start;  // kept alive through Update()
  std::vector<FloatImage::Pointer> mapImages;
  // The filter releases its inputs once the engine has its copy, except maps to be given back.
  filter->SetReleaseInputsBeforeRun(!(computedMaps && returnMaps));
  if (computedMaps) {  // each map lives on as the filter's input only
    filter->SetUseProbabilityInputs(true);
    for (std::size_t k = 0; k < computedMaps->size(); ++k) {
      mapImages.push_back(detail::toItk((*computedMaps)[k]));
      (*computedMaps)[k] = FloatVolume{};
      filter->SetInput(static_cast<unsigned>(k), mapImages.back());
    }
  } else if (o.probability.empty()) {
    filter->SetInput(detail::toItk(input.rescaled));
    if (input.padding.found) {  // 0 = padding, outside the model
      LabelVolume inside;
      inside.geometry = input.rescaled.geometry;
      inside.voxels.resize(input.padding.padded.size());
      for (std::size_t i = 0; i < inside.voxels.size(); ++i) inside.voxels[i] = input.padding.padded[i] ? 0 : 1;
      mask = detail::toItk(inside);
      filter->SetMaskImage(mask);
    }
    if (!input.initialLabels.voxels.empty()) {
      start = detail::toItk(input.initialLabels);
      input.initialLabels = LabelVolume{};  // the filter holds its copy
      filter->SetInitialLabelImage(start);
    }
  } else {
    filter->SetUseProbabilityInputs(true);
    std::vector<LoadedImage> maps;
    ReadOptions read;
    read.spacing = o.spacing;  // as the input's
    for (const std::string& path : o.probability) maps.push_back(readImage(path, read));
    std::vector<const FloatVolume*> volumes;
    for (const LoadedImage& m : maps) volumes.push_back(&m.volume);
    const ProbabilityMapSummary summary = checkProbabilityMaps(volumes, input.image.volume.geometry, o.probability);
    if (summary.farFromPartition())
      std::cerr << "DSCSegmentation: note: the probability maps do not sum to 1 at " << summary.voxelsOffOne << " of "
                << summary.voxels << " voxels (mean sum " << summary.meanSum << ")" << std::endl;
    for (std::size_t k = 0; k < maps.size(); ++k) {
      maps[k].volume.geometry = input.image.volume.geometry;  // the same grid up to the files' rounding
      filter->SetInput(static_cast<unsigned>(k), detail::toItk(maps[k].volume));
      maps[k] = LoadedImage{};  // the filter holds its copy
    }
  }
  input.rescaled.voxels = std::vector<float>{};  // the filter's copy is the run's only one
  auto observer = ProgressObserver::New();
  observer->SetReporter(progress);
  filter->AddObserver(itk::ProgressEvent(), observer);
  throwIfCancelled();

  const auto t0 = std::chrono::steady_clock::now();
  try {
    filter->Update();
  } catch (const itk::ProcessAborted&) {
    throw Cancelled(cancelSignal());
  } catch (const itk::ExceptionObject& e) {
    // The filter's message without ITK's decoration (source file, class and address).
    std::string text = e.GetDescription();
    const std::string prefix = "ITK ERROR: ";
    if (text.rfind(prefix, 0) == 0) {
      const auto end = text.find("): ");
      text = end == std::string::npos ? text.substr(prefix.size()) : text.substr(end + 3);
    }
    throw InputError(o.input + ": " + text);
  }
  SegmentationOutput out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.mesh = filter->GetMeshOutput()->GetMesh();
  out.stats = filter->GetMeshOutput()->GetStats();
  out.means = filter->GetMeshOutput()->GetPhaseMeans();
  out.measures = filter->GetMeshOutput()->GetMeasures();
  out.labels = detail::fromItk(*filter->GetLabelOutput());
  filter = nullptr;
  for (std::size_t k = 0; k < mapImages.size(); ++k) {
    if (returnMaps) (*computedMaps)[k] = detail::fromItk(*mapImages[k]);
    mapImages[k] = nullptr;
  }
  return out;
}

}  // namespace dsc::cli
