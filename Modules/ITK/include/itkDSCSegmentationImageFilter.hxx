#pragma once

#include <itkImageAlgorithm.h>
#include <itkImageRegionConstIterator.h>
#include <itkMacro.h>

#include <exception>

#include "dsc/segmentation/PhysicalOutput.h"
#include "itkDSCSegmentationImageFilter.h"
#include "itkDSCVolumeConversion.h"

namespace itk {

template <typename TInputImage>
DSCSegmentationImageFilter<TInputImage>::DSCSegmentationImageFilter() {
  this->SetNumberOfRequiredInputs(1);
  this->AddOptionalInputName("MaskImage");
  this->AddOptionalInputName("InitialLabelImage");
  this->SetNumberOfRequiredOutputs(2);
  this->SetNthOutput(0, this->MakeOutput(0));
  this->SetNthOutput(1, this->MakeOutput(1));
}

template <typename TInputImage>
DataObject::Pointer DSCSegmentationImageFilter<TInputImage>::MakeOutput(
    DataObjectPointerArraySizeType idx) {
  if (idx == 0) return DSCMeshObject::New().GetPointer();
  return LabelImageType::New().GetPointer();
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::GenerateOutputInformation() {
  const InputImageType* in = this->GetInputImage(0);
  LabelImageType* out = this->GetLabelOutput();
  if (!in || !out) return;
  out->CopyInformation(in);
  out->SetLargestPossibleRegion(in->GetLargestPossibleRegion());
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::GenerateInputRequestedRegion() {
  Superclass::GenerateInputRequestedRegion();
  for (unsigned k = 0; k < this->GetNumberOfIndexedInputs(); ++k) {
    auto* in = const_cast<InputImageType*>(this->GetInputImage(k));
    if (in) in->SetRequestedRegionToLargestPossibleRegion();  // the model is global
  }
  if (auto* mask = const_cast<MaskImageType*>(this->GetMaskImage())) mask->SetRequestedRegionToLargestPossibleRegion();
  if (auto* start = const_cast<LabelImageType*>(this->GetInitialLabelImage()))
    start->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::EnlargeOutputRequestedRegion(DataObject* output) {
  Superclass::EnlargeOutputRequestedRegion(output);
  if (auto* img = dynamic_cast<LabelImageType*>(output)) img->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::GenerateData() {
  ::dsc::SegmentationParameters p;
  p.phases = static_cast<int>(m_NumberOfPhases);
  p.alpha = m_Alpha;
  p.blurSigma = m_BlurSigma;
  p.edgeLength = m_EdgeLength;
  p.maxIterations = static_cast<int>(m_MaximumNumberOfIterations);
  p.threads = static_cast<int>(m_NumberOfThreads);
  p.memoryLimitMB = m_MemoryLimit;
  p.relabelInterval = static_cast<int>(m_RelabelInterval);
  p.initialisation = m_UseOtsuInitialisation ? ::dsc::Initialisation::Otsu : ::dsc::Initialisation::Mixture;
  p.interfaceFairing = m_InterfaceFairing;
  p.refineThinLayers = m_RefineThinLayers;
  p.sampling = m_Sampling == SamplingEnum::Linear    ? ::dsc::Sampling::Linear
               : m_Sampling == SamplingEnum::Nearest ? ::dsc::Sampling::Nearest
                                                     : ::dsc::Sampling::Auto;
  this->UpdateProgress(0.0f);
  auto progress = [this](double fraction, const ::dsc::IterationReport&) {
    this->UpdateProgress(static_cast<float>(std::min(1.0, fraction)));
    return !this->GetAbortGenerateData();
  };

  ::dsc::SegmentationResult r;
  ::dsc::ImageGeometry geometry;
  try {
    if (m_UseProbabilityInputs && this->GetInitialLabelImage())
      itkExceptionMacro(<< "initial labels are for the intensity model; probability maps start from their arg-max");
    if (m_UseProbabilityInputs) {
      std::vector<::dsc::FloatVolume> maps;
      for (unsigned k = 0; k < this->GetNumberOfIndexedInputs(); ++k) {
        const InputImageType* in = this->GetInputImage(k);
        if (!in) itkExceptionMacro(<< "probability input " << k << " is missing");
        if (in->GetDataReleased())
          itkExceptionMacro(<< "probability input " << k << " holds no data (released by an earlier run)");
        maps.push_back(dsc_detail::toFloatVolume(*in));
        // One grid, up to the rounding of the files the maps came from.
        if (!::dsc::sameGrid(maps.back().geometry, maps.front().geometry))
          itkExceptionMacro(<< "probability input " << k << " does not lie on input 0's grid (size, spacing, "
                               "origin, directions)");
        maps.back().geometry = maps.front().geometry;
      }
      geometry = maps[0].geometry;
      this->ReleaseConvertedInputs();
      r = ::dsc::segmentProbabilities(std::move(maps), p, progress);  // the copies become the model's
    } else {
      if (this->GetInputImage(0)->GetDataReleased())
        itkExceptionMacro(<< "the input holds no data (released by an earlier run)");
      ::dsc::FloatVolume image = dsc_detail::toFloatVolume(*this->GetInputImage(0));
      for (float x : image.voxels)
        if (!(x >= -1e-6f && x <= 1.0f + 1e-6f))
          itkExceptionMacro(<< "intensities must lie in [0, 1] (rescale the image first), found " << x);
      geometry = image.geometry;
      std::vector<std::uint8_t> excluded;
      if (const MaskImageType* mask = this->GetMaskImage()) {
        if (mask->GetDataReleased()) itkExceptionMacro(<< "the mask holds no data (released by an earlier run)");
        if (mask->GetLargestPossibleRegion().GetSize() != this->GetInputImage(0)->GetLargestPossibleRegion().GetSize())
          itkExceptionMacro(<< "the mask image must have the intensity image's size");
        excluded.reserve(image.voxels.size());
        for (ImageRegionConstIterator<MaskImageType> it(mask, mask->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
          excluded.push_back(it.Get() == 0 ? 1 : 0);
      }
      std::vector<std::uint8_t> start;
      if (const LabelImageType* labels = this->GetInitialLabelImage()) {
        if (labels->GetDataReleased())
          itkExceptionMacro(<< "the initial labels hold no data (released by an earlier run)");
        if (!::dsc::sameGrid(dsc_detail::geometryOf(*labels), image.geometry))
          itkExceptionMacro(<< "the initial label image must lie on the intensity image's grid (size, spacing, "
                               "origin, directions)");
        start.reserve(image.voxels.size());
        for (ImageRegionConstIterator<LabelImageType> it(labels, labels->GetLargestPossibleRegion()); !it.IsAtEnd();
             ++it)
          start.push_back(it.Get());
      }
      this->ReleaseConvertedInputs();
      // The copy becomes the model's.
      r = start.empty() ? ::dsc::segmentIntensity(std::move(image), std::move(excluded), p, progress)
                        : ::dsc::segmentIntensityFromLabels(std::move(image), std::move(start), std::move(excluded),
                                                            p, progress);
    }
  } catch (const ExceptionObject&) {
    throw;
  } catch (const std::exception& e) {  // the engine's typed errors become ITK exceptions
    itkExceptionMacro(<< e.what());
  }
  if (r.stats.aborted) {
    ProcessAborted abort(__FILE__, __LINE__);
    abort.SetDescription("DSCSegmentationImageFilter: aborted");
    throw abort;
  }

  DSCMeshObject* mesh = this->GetMeshOutput();
  mesh->GetMesh() = ::dsc::physicalTetMesh(r.complex, geometry);
  mesh->SetStats(r.stats);
  mesh->SetPhaseMeans(r.means);
  DSCMeshMeasures m;
  m.volumes = ::dsc::labelVolumes(r.complex);
  m.volumes.resize(std::max<std::size_t>(m.volumes.size(), static_cast<std::size_t>(r.stats.phases)), 0.0);
  m.interfaceAreas = ::dsc::interfaceAreas(r.complex);
  m.components = ::dsc::componentsPerLabel(r.complex);
  m.components.resize(m.volumes.size(), 0);
  const std::vector<::dsc::JunctionEdge> junctions = ::dsc::junctionEdges(r.complex);  // one sort for both
  m.junctionLength = ::dsc::junctionLength(r.complex, junctions);
  m.junctionLines = ::dsc::junctionLengthsByLabels(r.complex, junctions);
  m.quality = ::dsc::qualityStats(r.complex);
  for (::dsc::Index t = 0; t < r.complex.tetCapacity(); ++t)
    for (int i = 0; i < 4; ++i)
      if (r.complex.isAlive(::dsc::Tet(t)) && r.complex.isInterfaceFace(::dsc::Tet(t), i) &&
          r.complex.label(::dsc::Tet(t)) < r.complex.label(r.complex.neighbour(::dsc::Tet(t), i)))
        ++m.interfaceTriangles;
  mesh->SetMeasures(m);

  LabelImageType* labels = this->GetLabelOutput();
  labels->SetBufferedRegion(labels->GetLargestPossibleRegion());
  labels->Allocate();
  std::copy(r.voxels.labels.begin(), r.voxels.labels.end(), labels->GetBufferPointer());
  this->UpdateProgress(1.0f);
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::ReleaseConvertedInputs() {
  if (!m_ReleaseInputsBeforeRun) return;
  for (unsigned k = 0; k < this->GetNumberOfIndexedInputs(); ++k) {
    auto* in = const_cast<InputImageType*>(this->GetInputImage(k));
    if (in) in->ReleaseData();
  }
  auto* mask = const_cast<MaskImageType*>(this->GetMaskImage());
  if (mask) mask->ReleaseData();
  auto* start = const_cast<LabelImageType*>(this->GetInitialLabelImage());
  if (start) start->ReleaseData();
}

template <typename TInputImage>
void DSCSegmentationImageFilter<TInputImage>::PrintSelf(std::ostream& os, Indent indent) const {
  Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPhases: " << m_NumberOfPhases << "\n"
     << indent << "Alpha: " << m_Alpha << "\n"
     << indent << "BlurSigma: " << m_BlurSigma << "\n"
     << indent << "EdgeLength: " << m_EdgeLength << "\n"
     << indent << "MaximumNumberOfIterations: " << m_MaximumNumberOfIterations << "\n"
     << indent << "NumberOfThreads: " << m_NumberOfThreads << " (0 = all cores)\n"
     << indent << "MemoryLimit: " << m_MemoryLimit << " MB (0 = what is free)\n"
     << indent << "RelabelInterval: " << m_RelabelInterval << "\n"
     << indent << "InterfaceFairing: " << m_InterfaceFairing << "\n"
     << indent << "RefineThinLayers: " << m_RefineThinLayers << "\n"
     << indent << "Sampling: "
     << (m_Sampling == SamplingEnum::Linear ? "Linear" : m_Sampling == SamplingEnum::Nearest ? "Nearest" : "Auto") << "\n"
     << indent << "UseOtsuInitialisation: " << m_UseOtsuInitialisation << "\n"
     << indent << "UseProbabilityInputs: " << m_UseProbabilityInputs << "\n"
     << indent << "ReleaseInputsBeforeRun: " << m_ReleaseInputsBeforeRun << "\n";
}

}  // namespace itk
