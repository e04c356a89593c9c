#pragma once

#include <exception>

#include <itkMacro.h>

#include "dsc/Parallel.h"
#include "itkDSCVolumeConversion.h"
#include "itkOrientationProbabilityImageFilter.h"

namespace itk {

template <typename TInputImage>
OrientationProbabilityImageFilter<TInputImage>::OrientationProbabilityImageFilter() {
  this->SetNumberOfRequiredInputs(1);
  UpdateOutputCount();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::SetDirections(const std::vector<Direction>& directions) {
  m_Directions = directions;
  m_DirectionsGiven = true;
  m_NumberOfDirections = 0;
  UpdateOutputCount();
  this->Modified();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::AddInPlaneDirection(double degrees) {
  const InputImageType* in = this->GetInput();
  if (!in) itkExceptionMacro(<< "AddInPlaneDirection needs the input (its axes) first");
  if (!m_DirectionsGiven) m_Directions.clear();
  std::vector<Direction> d = m_Directions;
  d.push_back(::dsc::inPlaneDirection(degrees, dsc_detail::geometryOf(*in)));
  SetDirections(d);
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::SetNumberOfDirections(unsigned k) {
  m_NumberOfDirections = k;
  m_Directions.clear();
  m_DirectionsGiven = false;
  UpdateOutputCount();
  this->Modified();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::SetMatrixPhase(MatrixPhaseEnum m) {
  m_MatrixPhase = m;
  UpdateOutputCount();
  this->Modified();
}

template <typename TInputImage>
unsigned OrientationProbabilityImageFilter<TInputImage>::GetNumberOfMaps() const {
  const unsigned directions = m_DirectionsGiven ? static_cast<unsigned>(m_Directions.size()) : m_NumberOfDirections;
  return directions + (m_MatrixPhase == MatrixPhaseEnum::None ? 0u : 1u);
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::UpdateOutputCount() {
  const unsigned n = std::max(1u, GetNumberOfMaps());
  this->SetNumberOfIndexedOutputs(n);  // new slots are empty until filled below
  this->SetNumberOfRequiredOutputs(n);
  for (unsigned k = 0; k < n; ++k)
    if (!this->ProcessObject::GetOutput(k)) this->SetNthOutput(k, this->MakeOutput(k));
}

template <typename TInputImage>
DataObject::Pointer OrientationProbabilityImageFilter<TInputImage>::MakeOutput(DataObjectPointerArraySizeType) {
  return OutputImageType::New().GetPointer();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::GenerateOutputInformation() {
  const InputImageType* in = this->GetInput();
  if (!in) return;
  for (unsigned k = 0; k < this->GetNumberOfIndexedOutputs(); ++k)
    if (OutputImageType* out = GetOutput(k)) {
      out->CopyInformation(in);
      out->SetLargestPossibleRegion(in->GetLargestPossibleRegion());
    }
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::GenerateInputRequestedRegion() {
  Superclass::GenerateInputRequestedRegion();
  if (auto* in = const_cast<InputImageType*>(this->GetInput())) in->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::EnlargeOutputRequestedRegion(DataObject* output) {
  Superclass::EnlargeOutputRequestedRegion(output);
  if (auto* img = dynamic_cast<OutputImageType*>(output)) img->SetRequestedRegionToLargestPossibleRegion();
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::GenerateData() {
  m_PlaneNormal = Direction{0.0, 0.0, 0.0};  // until this run has found one
  ::dsc::OrientationParameters p;
  if (m_DirectionsGiven) p.directions = m_Directions;
  else p.classes = static_cast<int>(m_NumberOfDirections);
  p.sigmaMm = m_Sigma;
  p.rhoMm = m_Rho;
  p.averagingMm = m_Averaging;
  p.planeAlongMm = m_PlaneAlong;
  p.planeAcrossMm = m_PlaneAcross;
  p.temperature = m_Temperature;
  p.matrix = m_MatrixPhase;
  p.memoryLimitMB = m_MemoryLimit;
  ::dsc::OrientationMaps maps;
  // The library reports between its passes, on this thread: progress, and the abort.
  auto progress = [this](double fraction) {
    this->UpdateProgress(static_cast<float>(0.99 * fraction));
    if (this->GetAbortGenerateData()) {
      ProcessAborted abort(__FILE__, __LINE__);
      abort.SetDescription("OrientationProbabilityImageFilter: aborted");
      throw abort;
    }
  };
  try {
    const ::dsc::FloatVolume image = dsc_detail::toFloatVolume(*this->GetInput());
    ::dsc::withThreads(static_cast<int>(m_NumberOfThreads),
                       [&] { maps = ::dsc::orientationProbabilityMaps(image, p, progress); });
  } catch (const ExceptionObject&) {
    throw;
  } catch (const std::exception& e) {  // the library's typed errors become ITK exceptions
    itkExceptionMacro(<< e.what());
  }
  for (unsigned k = 0; k < maps.maps.size(); ++k) dsc_detail::copyVoxels(maps.maps[k], *GetOutput(k));
  if (!m_DirectionsGiven) m_Directions = maps.directions;
  m_Fractions = maps.fractions;
  m_PlaneNormal = maps.planeNormal;
  this->UpdateProgress(1.0f);
}

template <typename TInputImage>
void OrientationProbabilityImageFilter<TInputImage>::PrintSelf(std::ostream& os, Indent indent) const {
  Superclass::PrintSelf(os, indent);
  os << indent << "Directions: " << m_Directions.size() << (m_DirectionsGiven ? " given" : " found") << "\n"
     << indent << "NumberOfDirections: " << m_NumberOfDirections << "\n"
     << indent << "Sigma: " << m_Sigma << " mm, Rho: " << m_Rho << " mm (0 = 1 and 3 voxel lengths)\n"
     << indent << "Averaging: " << m_Averaging << " mm (0 = off, " << ::dsc::kDefaultAveraging
     << " = 4 voxel lengths)\n"
     << indent << "PlaneAlong: " << m_PlaneAlong << " mm, PlaneAcross: " << m_PlaneAcross << " mm (PlaneAlong 0 = no plane, "
     << ::dsc::kDefaultAveraging << " = 12 and 2 voxel lengths)\n"
     << indent << "Temperature: " << m_Temperature << "\n"
     << indent << "MatrixPhase: "
     << (m_MatrixPhase == MatrixPhaseEnum::Intensity    ? "Intensity"
         : m_MatrixPhase == MatrixPhaseEnum::Anisotropy ? "Anisotropy"
                                                        : "None")
     << "\n"
     << indent << "NumberOfThreads: " << m_NumberOfThreads << " (0 = all cores)\n"
     << indent << "MemoryLimit: " << m_MemoryLimit << " MB (0 = what is free)\n";
}

}  // namespace itk
