// itk::DSCSegmentationImageFilter in an ITK pipeline: outputs, geometry, progress, abort;
// itk::OrientationProbabilityImageFilter in front of it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <itkCommand.h>
#include <itkAbsImageAdaptor.h>
#include <itkImage.h>
#include <itkImageRegionIterator.h>

#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/phantom/LaminatePhantom.h"
#include "itkDSCSegmentationImageFilter.h"
#include "itkOrientationProbabilityImageFilter.h"

namespace {

using ImageType = itk::Image<float, 3>;

ImageType::Pointer toItk(const dsc::FloatVolume& v) { return dsc::detail::toItk(v); }

// The description of what Update() threw, or "" when it ran.
std::string updateError(itk::ProcessObject& filter) {
  try {
    filter.Update();
  } catch (const itk::ExceptionObject& e) {
    return e.GetDescription();
  }
  return "";
}

dsc::PhantomVolumes rotatedPhantom() {
  dsc::PhantomParameters p;
  p.size = {36, 32, 30};
  p.spacing = {0.9, 1.1, 1.3};
  p.origin = {-20.0, 5.0, 12.5};
  const double c = std::cos(0.4), s = std::sin(0.4);
  p.direction = {c, -s, 0, s, c, 0, 0, 0, 1};
  p.noiseVariance = 0.01;
  return dsc::generatePhantom(p);
}

TEST(ITKFilter, SegmentsInPhysicalSpaceWithTheInputGeometry) {
  const dsc::PhantomVolumes ph = rotatedPhantom();
  auto filter = itk::DSCSegmentationImageFilter<ImageType>::New();
  filter->SetInput(toItk(ph.image));
  filter->SetNumberOfPhases(3);
  std::vector<float> progress;
  auto cmd = itk::CStyleCommand::New();
  cmd->SetClientData(&progress);
  cmd->SetCallback([](itk::Object* caller, const itk::EventObject&, void* data) {
    static_cast<std::vector<float>*>(data)->push_back(
        static_cast<itk::ProcessObject*>(caller)->GetProgress());
  });
  filter->AddObserver(itk::ProgressEvent(), cmd);
  filter->Update();

  auto* labels = filter->GetLabelOutput();
  const auto in = toItk(ph.image);
  EXPECT_EQ(labels->GetLargestPossibleRegion(), in->GetLargestPossibleRegion());
  EXPECT_EQ(labels->GetSpacing(), in->GetSpacing());
  EXPECT_EQ(labels->GetOrigin(), in->GetOrigin());
  EXPECT_EQ(labels->GetDirection(), in->GetDirection());
  long ok = 0;
  for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v)
    ok += labels->GetBufferPointer()[v] == ph.labels.voxels[v];
  EXPECT_GE(static_cast<double>(ok) / ph.labels.voxels.size(), 0.97);

  // Mesh points lie in the physical image box: map them back to continuous indices.
  const dsc::TetMesh& mesh = filter->GetMeshOutput()->GetMesh();
  ASSERT_GT(mesh.tets.size(), 0u);
  double minIdx = 1e9, maxIdx = -1e9;
  for (const auto& p : mesh.points) {
    ImageType::PointType q;
    for (unsigned a = 0; a < 3; ++a) q[a] = p[a];
    const auto ci = in->TransformPhysicalPointToContinuousIndex<double>(q);
    for (unsigned a = 0; a < 3; ++a) {
      minIdx = std::min(minIdx, ci[a]);
      maxIdx = std::max(maxIdx, ci[a] - (in->GetLargestPossibleRegion().GetSize()[a] - 1));
    }
  }
  EXPECT_NEAR(minIdx, -0.5, 1e-6);
  EXPECT_NEAR(maxIdx, 0.5, 1e-6);
  for (const auto& t : mesh.tets) {
    const auto& a = mesh.points[t[0]];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) e[k][d] = mesh.points[t[k + 1]][d] - a[d];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    ASSERT_GT(det, 0.0);
  }
  ASSERT_GE(progress.size(), 3u);
  for (std::size_t k = 1; k < progress.size(); ++k) EXPECT_GE(progress[k], progress[k - 1]);
  EXPECT_FLOAT_EQ(progress.back(), 1.0f);
  EXPECT_EQ(filter->GetMeshOutput()->GetPhaseMeans().size(), 3u);
}

TEST(ITKFilter, SamplingIsAPipelineParameter) {
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  auto filter = Filter::New();
  EXPECT_EQ(filter->GetSampling(), Filter::SamplingEnum::Auto);
  const auto before = filter->GetMTime();
  filter->SetSampling(Filter::SamplingEnum::Linear);
  EXPECT_EQ(filter->GetSampling(), Filter::SamplingEnum::Linear);
  EXPECT_GT(filter->GetMTime(), before);
  const auto set = filter->GetMTime();
  filter->SetSampling(Filter::SamplingEnum::Linear);  // the same value: not modified
  EXPECT_EQ(filter->GetMTime(), set);
  std::ostringstream printed;
  filter->Print(printed);
  EXPECT_NE(printed.str().find("Sampling: Linear"), std::string::npos) << printed.str();

  // Either sampling segments the phantom.
  const dsc::PhantomVolumes ph = rotatedPhantom();
  for (auto s : {Filter::SamplingEnum::Linear, Filter::SamplingEnum::Nearest}) {
    filter->SetInput(toItk(ph.image));
    filter->SetSampling(s);
    filter->Update();
    long ok = 0;
    for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v)
      ok += filter->GetLabelOutput()->GetBufferPointer()[v] == ph.labels.voxels[v];
    EXPECT_GE(static_cast<double>(ok) / ph.labels.voxels.size(), 0.97);
  }
}

TEST(ITKFilter, TheSameOutputsForAnyNumberOfThreads) {
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  const dsc::PhantomVolumes ph = rotatedPhantom();
  std::vector<std::vector<unsigned char>> labels;
  std::vector<dsc::TetMesh> meshes;
  for (unsigned threads : {1u, 2u, 3u}) {
    auto filter = Filter::New();
    filter->SetInput(toItk(ph.image));
    filter->SetNumberOfThreads(threads);
    EXPECT_EQ(filter->GetNumberOfThreads(), threads);
    filter->Update();
    const auto* l = filter->GetLabelOutput();
    labels.emplace_back(l->GetBufferPointer(), l->GetBufferPointer() + ph.labels.voxels.size());
    meshes.push_back(filter->GetMeshOutput()->GetMesh());
  }
  for (std::size_t k = 1; k < labels.size(); ++k) {
    EXPECT_EQ(labels[k], labels[0]);
    EXPECT_EQ(meshes[k].points, meshes[0].points);
    EXPECT_EQ(meshes[k].tets, meshes[0].tets);
    EXPECT_EQ(meshes[k].labels, meshes[0].labels);
  }
}

// An initial label image replaces the thresholds: the phantom's truth gives it back, in
// mean order; one of another size, or with probability maps, is refused at Update().
TEST(ITKFilter, StartsFromAnInitialLabelImage) {
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  const dsc::PhantomVolumes ph = rotatedPhantom();
  dsc::LabelVolume start = ph.labels;
  for (std::uint8_t& l : start.voxels) l = static_cast<std::uint8_t>(2 - l);  // reversed
  auto filter = Filter::New();
  filter->SetInput(toItk(ph.image));
  filter->SetInitialLabelImage(dsc::detail::toItk(start));
  filter->SetNumberOfPhases(0);  // the labels' count
  filter->Update();
  const auto* l = filter->GetLabelOutput();
  std::size_t right = 0;
  for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v) right += l->GetBufferPointer()[v] == ph.labels.voxels[v];
  EXPECT_GE(static_cast<double>(right) / static_cast<double>(ph.labels.voxels.size()), 0.98);
  EXPECT_EQ(filter->GetMeshOutput()->GetStats().phases, 3);

  dsc::LabelVolume small;
  small.geometry = start.geometry;
  small.geometry.size[0] -= 1;
  small.voxels.assign(small.geometry.voxelCount(), 0);
  dsc::LabelVolume shifted = start;
  shifted.geometry.origin[0] += 0.5;
  for (const dsc::LabelVolume* other : {&small, &shifted}) {
    auto f2 = Filter::New();
    f2->SetInput(toItk(ph.image));
    f2->SetInitialLabelImage(dsc::detail::toItk(*other));
    f2->SetNumberOfPhases(0);
    const std::string error = updateError(*f2);
    EXPECT_NE(error.find("must lie on the intensity image's grid"), std::string::npos)
        << "initial labels on another grid: '" << error << "'";
  }
  auto otsu = Filter::New();  // the start replaces the thresholds
  otsu->SetInput(toItk(ph.image));
  otsu->SetInitialLabelImage(dsc::detail::toItk(start));
  otsu->SetNumberOfPhases(0);
  otsu->UseOtsuInitialisationOn();
  EXPECT_THROW(otsu->Update(), itk::ExceptionObject);
  auto f3 = Filter::New();
  f3->SetUseProbabilityInputs(true);
  f3->SetInput(0, toItk(ph.image));
  f3->SetInput(1, toItk(ph.image));
  f3->SetInitialLabelImage(dsc::detail::toItk(start));
  EXPECT_THROW(f3->Update(), itk::ExceptionObject);
}

// With ReleaseInputsBeforeRun the input is released once the engine has its copy,
// before the iterations; the outputs are those of a run that keeps it.
TEST(ITKFilter, InputsReleasedBeforeTheRunGiveTheSameOutputs) {
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  const dsc::PhantomVolumes ph = rotatedPhantom();
  std::vector<std::vector<unsigned char>> labels;
  std::vector<dsc::TetMesh> meshes;
  for (const bool release : {false, true}) {
    auto filter = Filter::New();
    auto image = toItk(ph.image);
    filter->SetReleaseInputsBeforeRun(release);
    filter->SetInput(image);
    bool releasedDuringRun = false, sawRun = false;
    auto observer = itk::CStyleCommand::New();
    struct Watch {
      ImageType* image;
      Filter* filter;
      bool* released;
      bool* saw;
    } watch{image.GetPointer(), filter.GetPointer(), &releasedDuringRun, &sawRun};
    observer->SetClientData(&watch);
    observer->SetCallback([](itk::Object*, const itk::EventObject&, void* data) {
      auto* w = static_cast<Watch*>(data);
      const float f = w->filter->GetProgress();
      if (f > 0.0f && f < 1.0f) {
        *w->saw = true;
        *w->released = *w->released || w->image->GetDataReleased();
      }
    });
    filter->AddObserver(itk::ProgressEvent(), observer);
    filter->Update();
    EXPECT_TRUE(sawRun);
    EXPECT_EQ(releasedDuringRun, release);
    EXPECT_EQ(image->GetDataReleased(), release);
    const auto* l = filter->GetLabelOutput();
    labels.emplace_back(l->GetBufferPointer(), l->GetBufferPointer() + ph.labels.voxels.size());
    meshes.push_back(filter->GetMeshOutput()->GetMesh());
  }
  EXPECT_EQ(labels[1], labels[0]);
  EXPECT_EQ(meshes[1].points, meshes[0].points);
  EXPECT_EQ(meshes[1].tets, meshes[0].tets);
  // Run again on the released input: an exception, not a read of the freed buffer.
  auto filter = Filter::New();
  auto image = toItk(ph.image);
  filter->SetInput(image);
  filter->ReleaseInputsBeforeRunOn();
  filter->Update();
  filter->SetAlpha(0.2);
  EXPECT_THROW(filter->Update(), itk::ExceptionObject);
}

TEST(ITKFilter, AbortAndBadInputRaiseITKExceptions) {
  const dsc::PhantomVolumes ph = rotatedPhantom();
  auto filter = itk::DSCSegmentationImageFilter<ImageType>::New();
  filter->SetInput(toItk(ph.image));
  auto cmd = itk::CStyleCommand::New();
  cmd->SetCallback([](itk::Object* caller, const itk::EventObject&, void*) {
    auto* po = static_cast<itk::ProcessObject*>(caller);
    if (po->GetProgress() > 0.0f) po->AbortGenerateDataOn();
  });
  filter->AddObserver(itk::ProgressEvent(), cmd);
  EXPECT_THROW(filter->Update(), itk::ProcessAborted);

  dsc::FloatVolume raw = ph.image;
  for (float& x : raw.voxels) x *= 1000.0f;  // not rescaled
  auto f2 = itk::DSCSegmentationImageFilter<ImageType>::New();
  f2->SetInput(toItk(raw));
  EXPECT_THROW(f2->Update(), itk::ExceptionObject);
}

// The filter's defaults are the library's, and a value out of range is refused by the
// library's check when the filter runs, not clamped to something else in silence.
TEST(ITKFilter, DefaultsAndChecksAreTheLibrarys) {
  const dsc::SegmentationParameters defaults;
  auto filter = itk::DSCSegmentationImageFilter<ImageType>::New();
  EXPECT_EQ(filter->GetAlpha(), defaults.alpha);
  EXPECT_EQ(filter->GetNumberOfPhases(), static_cast<unsigned>(defaults.phases));
  EXPECT_EQ(filter->GetMaximumNumberOfIterations(), static_cast<unsigned>(defaults.maxIterations));
  EXPECT_EQ(filter->GetInterfaceFairing(), defaults.interfaceFairing);
  EXPECT_EQ(filter->GetBlurSigma(), defaults.blurSigma);
  filter->SetInput(toItk(rotatedPhantom().image));
  for (const auto& [set, fragment] : std::vector<std::pair<std::function<void()>, std::string>>{
           {[&] { filter->SetAlpha(-1.0); }, "alpha"},
           {[&] { filter->SetAlpha(0.1); filter->SetBlurSigma(-0.5); }, "blur sigma"},
           {[&] { filter->SetBlurSigma(0.0); filter->SetNumberOfPhases(1); }, "phases"},
           {[&] { filter->SetNumberOfPhases(3); filter->SetMemoryLimit(-5.0); }, "memory limit"}}) {
    set();
    const std::string error = updateError(*filter);
    EXPECT_NE(error.find(fragment), std::string::npos) << fragment << ": '" << error << "'";
  }
}

}  // namespace

// Probability inputs on one grid up to the rounding of file formats (a map read back from
// NIfTI) are taken on input 0's grid; a map on another grid is refused.
TEST(ITKFilter, ProbabilityInputsShareOneGridUpToRounding) {
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  const dsc::PhantomVolumes ph = rotatedPhantom();
  std::vector<dsc::FloatVolume> maps(3, ph.image);
  for (int k = 0; k < 3; ++k)
    for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v)
      maps[k].voxels[v] = ph.labels.voxels[v] == k ? 0.8f : 0.1f;
  maps[1].geometry.spacing[0] = static_cast<float>(maps[1].geometry.spacing[0]);  // single precision
  maps[2].geometry.origin[2] = static_cast<float>(maps[2].geometry.origin[2]);
  auto filter = Filter::New();
  filter->SetUseProbabilityInputs(true);
  for (unsigned k = 0; k < 3; ++k) filter->SetInput(k, toItk(maps[k]));
  EXPECT_NO_THROW(filter->Update());
  maps[2].geometry.spacing[1] *= 1.01;
  auto other = Filter::New();
  other->SetUseProbabilityInputs(true);
  for (unsigned k = 0; k < 3; ++k) other->SetInput(k, toItk(maps[k]));
  const std::string error = updateError(*other);
  EXPECT_NE(error.find("probability input 2 does not lie on input 0's grid"), std::string::npos)
      << "a map on another grid: '" << error << "'";
}

// The orientation filter in front of the segmentation filter: the laminate's plies, given
// as angles in the image plane of a rotated input, come out as phases; the maps sum to 1
// and share the input's geometry; K directions found from the data; a constant image is
// an ITK exception.
TEST(ITKFilter, OrientationMapsFeedTheProbabilityModel) {
  dsc::PhantomParameters p;
  p.layout = dsc::PhantomLayout::Laminate;
  p.phases = 5;
  p.size = {64, 64, 64};
  p.spacing = {0.5, 0.5, 0.5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  p.direction = {c, -s, 0, s, c, 0, 0, 0, 1};
  p.noiseVariance = 0.01;
  const dsc::PhantomVolumes ph = dsc::generatePhantom(p);
  const ImageType::Pointer image = toItk(ph.image);

  using Orientation = itk::OrientationProbabilityImageFilter<ImageType>;
  auto orientation = Orientation::New();
  orientation->SetInput(image);
  for (const double angle : {0.0, 45.0, 90.0, -45.0}) orientation->AddInPlaneDirection(angle);
  orientation->SetMatrixPhase(Orientation::MatrixPhaseEnum::Intensity);
  ASSERT_EQ(orientation->GetNumberOfMaps(), 5u);
  using Filter = itk::DSCSegmentationImageFilter<ImageType>;
  auto filter = Filter::New();
  filter->SetUseProbabilityInputs(true);
  for (unsigned k = 0; k < 5; ++k) filter->SetInput(k, orientation->GetOutput(k));
  filter->Update();

  const ImageType* first = orientation->GetOutput(0);
  EXPECT_EQ(first->GetDirection(), image->GetDirection());
  EXPECT_EQ(first->GetSpacing(), image->GetSpacing());
  const std::size_t n = ph.image.voxels.size();
  double worst = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    double sum = 0.0;
    for (unsigned k = 0; k < 5; ++k) sum += orientation->GetOutput(k)->GetBufferPointer()[v];
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  EXPECT_LT(worst, 1e-5);
  const unsigned char* labels = filter->GetLabelOutput()->GetBufferPointer();
  long ok = 0;
  for (std::size_t v = 0; v < n; ++v) ok += labels[v] == ph.labels.voxels[v];
  EXPECT_GT(static_cast<double>(ok) / static_cast<double>(n), 0.85);

  // SetAveraging reaches the library: the maps are orientationProbabilityMaps' with the
  // same averaging, and 0 (off) gives other maps than the default.
  auto own = Orientation::New();
  own->SetInput(image);
  for (const double angle : {0.0, 45.0, 90.0, -45.0}) own->AddInPlaneDirection(angle);
  own->SetMatrixPhase(Orientation::MatrixPhaseEnum::Intensity);
  own->SetAveraging(0.0);
  own->Update();
  dsc::OrientationParameters op;
  for (const double angle : {0.0, 45.0, 90.0, -45.0}) op.directions.push_back(dsc::inPlaneDirection(angle, ph.image.geometry));
  op.matrix = dsc::MatrixPhase::Intensity;
  op.averagingMm = 0.0;
  const dsc::OrientationMaps library = dsc::orientationProbabilityMaps(ph.image, op);
  // The filter's first fibre map equals the library's, and differs from the default filter's.
  const auto expectLibrarysMap = [&](Orientation* made, const dsc::OrientationMaps& maps) {
    bool same = true, differs = false;
    for (std::size_t v = 0; v < n; ++v) {
      same = same && made->GetOutput(1)->GetBufferPointer()[v] == maps.maps[1].voxels[v];
      differs = differs || made->GetOutput(1)->GetBufferPointer()[v] != orientation->GetOutput(1)->GetBufferPointer()[v];
    }
    EXPECT_TRUE(same);
    EXPECT_TRUE(differs);
  };
  expectLibrarysMap(own, library);
  EXPECT_EQ(own->GetPlaneNormal(), (std::array<double, 3>{0, 0, 0}));  // no averaging, no plane
  // The plies share a plane, which the default averaging is flattened to; SetPlaneAlong
  // and SetPlaneAcross reach the library, and its normal comes back.
  EXPECT_GT(std::abs(orientation->GetPlaneNormal()[2]), 0.999);
  auto planar = Orientation::New();
  planar->SetInput(image);
  for (const double angle : {0.0, 45.0, 90.0, -45.0}) planar->AddInPlaneDirection(angle);
  planar->SetMatrixPhase(Orientation::MatrixPhaseEnum::Intensity);
  planar->SetPlaneAlong(6.0);
  planar->SetPlaneAcross(1.5);
  planar->Update();
  op.averagingMm = dsc::kDefaultAveraging;
  op.planeAlongMm = 6.0;
  op.planeAcrossMm = 1.5;
  const dsc::OrientationMaps libraryPlanar = dsc::orientationProbabilityMaps(ph.image, op);
  EXPECT_EQ(planar->GetPlaneNormal(), libraryPlanar.planeNormal);
  expectLibrarysMap(planar, libraryPlanar);

  auto found = Orientation::New();
  found->SetInput(image);
  found->SetNumberOfDirections(4);
  found->SetNumberOfThreads(2);
  found->Update();
  ASSERT_EQ(found->GetDirections().size(), 4u);
  dsc::ImageGeometry g = ph.image.geometry;
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_LT(dsc::axialAngleDegrees(found->GetDirections()[k], dsc::inPlaneDirection(dsc::kLaminatePlyAngles[k], g)), 3.0)
        << k;

  // Progress while it runs, and an abort asked from an observer stops it.
  auto aborted = Orientation::New();
  aborted->SetInput(image);
  aborted->SetNumberOfDirections(4);
  std::vector<float> progress;
  auto observer = itk::CStyleCommand::New();
  struct Watch {
    Orientation* filter;
    std::vector<float>* progress;
  } watch{aborted.GetPointer(), &progress};
  observer->SetClientData(&watch);
  observer->SetCallback([](itk::Object*, const itk::EventObject&, void* data) {
    auto* w = static_cast<Watch*>(data);
    w->progress->push_back(w->filter->GetProgress());
    if (w->filter->GetProgress() > 0.3f) w->filter->AbortGenerateDataOn();
  });
  aborted->AddObserver(itk::ProgressEvent(), observer);
  EXPECT_THROW(aborted->Update(), itk::ProcessAborted);
  ASSERT_GE(progress.size(), 3u);
  EXPECT_LT(progress.back(), 0.9f);

  dsc::FloatVolume flat = ph.image;
  std::fill(flat.voxels.begin(), flat.voxels.end(), 0.5f);
  auto constant = Orientation::New();
  constant->SetInput(toItk(flat));
  constant->SetNumberOfDirections(2);
  EXPECT_THROW(constant->Update(), itk::ExceptionObject);

  // An averaging scale that is neither a length nor the default is refused at Update().
  auto badAveraging = Orientation::New();
  badAveraging->SetInput(image);
  badAveraging->SetNumberOfDirections(4);
  badAveraging->SetAveraging(-0.5);
  const std::string averagingError = updateError(*badAveraging);
  EXPECT_NE(averagingError.find("averaging scale"), std::string::npos)
      << "a negative averaging scale: '" << averagingError << "'";
  auto badPlane = Orientation::New();
  badPlane->SetInput(image);
  badPlane->SetNumberOfDirections(4);
  badPlane->SetPlaneAlong(3.0);
  badPlane->SetPlaneAcross(4.0);
  const std::string planeError = updateError(*badPlane);
  EXPECT_NE(planeError.find("must not exceed its along scale"), std::string::npos)
      << "an across scale above the along one: '" << planeError << "'";
}

TEST(ITKFilter, AdaptedInputsAreReadThroughTheirAdaptor) {
  // An image adaptor converts its pixels on access; its buffer holds the raw ones.
  using Raw = itk::Image<short, 3>;
  auto raw = Raw::New();
  Raw::SizeType size;
  size.Fill(4);
  raw->SetRegions(size);
  raw->Allocate();
  short value = -30;
  for (itk::ImageRegionIterator<Raw> it(raw, raw->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it) it.Set(value++);
  using Abs = itk::AbsImageAdaptor<Raw, float>;
  auto adaptor = Abs::New();
  adaptor->SetImage(raw);
  const dsc::FloatVolume v = itk::dsc_detail::toFloatVolume(*adaptor);
  ASSERT_EQ(v.voxels.size(), 64u);
  for (std::size_t i = 0; i < v.voxels.size(); ++i) EXPECT_EQ(v.voxels[i], std::abs(-30.0f + static_cast<float>(i))) << i;
  const dsc::FloatVolume plain = itk::dsc_detail::toFloatVolume(*raw);
  for (std::size_t i = 0; i < plain.voxels.size(); ++i) EXPECT_EQ(plain.voxels[i], -30.0f + static_cast<float>(i)) << i;
}
