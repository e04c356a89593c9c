// itk::OrientationProbabilityImageFilter: fibre-orientation probability maps of a grey
// image as an ITK process object, to feed DSCSegmentationImageFilter's probability model.
//
//   reader -> OrientationProbabilityImageFilter -> outputs 0..N-1 ->
//     DSCSegmentationImageFilter (SetUseProbabilityInputs(true), inputs 0..N-1)
//
// Output k is a float image on the input's grid; in every voxel the outputs sum to 1.
// With a matrix phase, output 0 is the matrix and outputs 1..K the directions. The
// algorithm (structure tensor, membership, directions found by k-means) is the ITK-free
// dsc::orientationProbabilityMaps (OrientationMaps.h, where its parameters are
// documented); this class converts at the boundary.
#pragma once

#include <array>
#include <vector>

#include <itkImage.h>
#include <itkProcessObject.h>

#include "dsc/orientation/OrientationMaps.h"

namespace itk {

template <typename TInputImage>
class OrientationProbabilityImageFilter : public ProcessObject {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(OrientationProbabilityImageFilter);
  static_assert(TInputImage::ImageDimension == 3, "OrientationProbabilityImageFilter needs 3-D images");

  using Self = OrientationProbabilityImageFilter;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using InputImageType = TInputImage;
  using OutputImageType = Image<float, 3>;
  using Direction = std::array<double, 3>;
  using MatrixPhaseEnum = ::dsc::MatrixPhase;
  itkNewMacro(Self)
  itkTypeMacro(OrientationProbabilityImageFilter, ProcessObject);

  void SetInput(const InputImageType* image) { this->SetNthInput(0, const_cast<InputImageType*>(image)); }
  const InputImageType* GetInput() const { return dynamic_cast<const InputImageType*>(this->ProcessObject::GetInput(0)); }

  // The fibre directions (LPS, either sign), or K directions to find (then directions
  // stay empty until Update() has found them: GetDirections()).
  void SetDirections(const std::vector<Direction>& directions);
  void SetNumberOfDirections(unsigned k);
  const std::vector<Direction>& GetDirections() const { return m_Directions; }
  // An angle in degrees in the plane of the input's first two axes (SetInput first).
  void AddInPlaneDirection(double degrees);
  itkGetConstMacro(NumberOfDirections, unsigned);

  // Structure-tensor scales in mm; 0 = one and three voxel lengths.
  itkSetMacro(Sigma, double);
  itkGetConstMacro(Sigma, double);
  itkSetMacro(Rho, double);
  itkGetConstMacro(Rho, double);
  // The scale in mm over which the directions' costs are averaged among the fibres
  // (OrientationParameters::averagingMm): 0 = off, dsc::kDefaultAveraging = four voxel
  // lengths.
  itkSetMacro(Averaging, double);
  itkGetConstMacro(Averaging, double);
  // Where the directions lie in one plane, the averaging over PlaneAlong mm within it and
  // PlaneAcross mm across it (OrientationParameters::planeAlongMm): PlaneAlong 0 = no
  // plane, dsc::kDefaultAveraging = 12 and 2 voxel lengths. After Update(),
  // GetPlaneNormal() is the plane's unit normal (LPS), or zero where there was none.
  itkSetMacro(PlaneAlong, double);
  itkGetConstMacro(PlaneAlong, double);
  itkSetMacro(PlaneAcross, double);
  itkGetConstMacro(PlaneAcross, double);
  const Direction& GetPlaneNormal() const { return m_PlaneNormal; }
  itkSetMacro(Temperature, double);
  itkGetConstMacro(Temperature, double);
  void SetMatrixPhase(MatrixPhaseEnum m);
  itkGetConstMacro(MatrixPhase, MatrixPhaseEnum);
  // Worker threads (0 = all cores); the maps are the same for every count.
  itkSetMacro(NumberOfThreads, unsigned);
  itkGetConstMacro(NumberOfThreads, unsigned);
  // Memory the maps may take in MB (0 = what the machine has free); more makes Update()
  // throw at once.
  itkSetMacro(MemoryLimit, double);
  itkGetConstMacro(MemoryLimit, double);

  // The number of maps: directions (given or to find) plus the matrix.
  unsigned GetNumberOfMaps() const;
  OutputImageType* GetOutput(unsigned k) { return dynamic_cast<OutputImageType*>(this->ProcessObject::GetOutput(k)); }
  // Share of the voxels whose largest map is each (after Update()).
  const std::vector<double>& GetFractions() const { return m_Fractions; }

 protected:
  OrientationProbabilityImageFilter();
  ~OrientationProbabilityImageFilter() override = default;
  using Superclass::MakeOutput;
  DataObject::Pointer MakeOutput(DataObjectPointerArraySizeType idx) override;
  void GenerateOutputInformation() override;
  void GenerateInputRequestedRegion() override;
  void EnlargeOutputRequestedRegion(DataObject* output) override;
  void GenerateData() override;
  void PrintSelf(std::ostream& os, Indent indent) const override;

 private:
  void UpdateOutputCount();

  std::vector<Direction> m_Directions;
  bool m_DirectionsGiven = false;
  unsigned m_NumberOfDirections = 0;
  double m_Sigma = 0.0;
  double m_Rho = 0.0;
  double m_Averaging = ::dsc::kDefaultAveraging;
  double m_PlaneAlong = ::dsc::kDefaultAveraging;
  double m_PlaneAcross = ::dsc::kDefaultAveraging;
  Direction m_PlaneNormal{0.0, 0.0, 0.0};
  double m_Temperature = ::dsc::OrientationParameters{}.temperature;
  MatrixPhaseEnum m_MatrixPhase = MatrixPhaseEnum::None;
  unsigned m_NumberOfThreads = 0;
  double m_MemoryLimit = 0.0;
  std::vector<double> m_Fractions;
};

}  // namespace itk

#ifndef ITK_MANUAL_INSTANTIATION
#include "itkOrientationProbabilityImageFilter.hxx"
#endif
