// itk::DSCSegmentationImageFilter: the DSCSeg segmentation as an ITK process object.
//
//   reader -> rescale to [0, 1] -> DSCSegmentationImageFilter -> mesh / label image
//
// Input 0 is an intensity image in [0, 1] (or, with SetUseProbabilityInputs(true),
// inputs 0..N-1 are probability maps of one grid, up to the rounding of file formats).
// Output 0 is an itk::DSCMeshObject (the labelled tetrahedral mesh in the input's
// physical space), output 1 the label image (uint8, the input's geometry): every voxel
// centre gets the label of the tetrahedron containing it. Progress events and
// AbortGenerateData are honoured. The work is done by the ITK-free engine
// (dsc::segmentIntensity/segmentProbabilities); this class only converts at the boundary.
#pragma once

#include <cstdint>

#include <itkImage.h>
#include <itkProcessObject.h>

#include "dsc/Parallel.h"
#include "itkDSCMeshObject.h"

namespace itk {

template <typename TInputImage>
class DSCSegmentationImageFilter : public ProcessObject {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(DSCSegmentationImageFilter);
  static_assert(TInputImage::ImageDimension == 3, "DSCSegmentationImageFilter needs 3-D images");

  using Self = DSCSegmentationImageFilter;
  using Superclass = ProcessObject;
  using Pointer = SmartPointer<Self>;
  using ConstPointer = SmartPointer<const Self>;
  using InputImageType = TInputImage;
  using LabelImageType = Image<unsigned char, 3>;
  itkNewMacro(Self)
  itkTypeMacro(DSCSegmentationImageFilter, ProcessObject);

  // The intensity image (values in [0, 1]), or probability map k.
  void SetInput(const InputImageType* image) { this->SetInput(0, image); }
  void SetInput(unsigned k, const InputImageType* image) {
    this->SetNthInput(k, const_cast<InputImageType*>(image));
  }
  const InputImageType* GetInputImage(unsigned k = 0) const {
    return dynamic_cast<const InputImageType*>(this->ProcessObject::GetInput(k));
  }

  // Optional, on the intensity image's grid: voxels where the mask is 0 are outside the
  // model (e.g. the padding around a CT's reconstruction circle, dsc::detectPadding):
  // they cost nothing for every phase and take no part in the thresholds or the means.
  using MaskImageType = Image<unsigned char, 3>;
  void SetMaskImage(const MaskImageType* mask) { this->ProcessObject::SetInput("MaskImage", const_cast<MaskImageType*>(mask)); }
  const MaskImageType* GetMaskImage() const {
    return dynamic_cast<const MaskImageType*>(this->ProcessObject::GetInput("MaskImage"));
  }

  // Optional, on the intensity image's grid: the labelling to start from instead of the
  // thresholds of the smoothed image (dsc::segmentIntensityFromLabels): labels 0..N-1,
  // each on some voxel, N the number of phases (or NumberOfPhases 0: the labels' count).
  // A previous segmentation, or one drawn by hand; the result's labels are ordered by
  // their means. Intensity model only.
  void SetInitialLabelImage(const LabelImageType* labels) {
    this->ProcessObject::SetInput("InitialLabelImage", const_cast<LabelImageType*>(labels));
  }
  const LabelImageType* GetInitialLabelImage() const {
    return dynamic_cast<const LabelImageType*>(this->ProcessObject::GetInput("InitialLabelImage"));
  }

  DSCMeshObject* GetMeshOutput() { return dynamic_cast<DSCMeshObject*>(this->GetOutput(0)); }
  LabelImageType* GetLabelOutput() { return dynamic_cast<LabelImageType*>(this->GetOutput(1)); }

  // Number of phases N, 2..255 (intensity model; the probability model uses one input
  // each), or 0: chosen from the image (PhaseCount.h; the mesh object's stats give it).
  itkSetMacro(NumberOfPhases, unsigned);
  itkGetConstMacro(NumberOfPhases, unsigned);
  // Weight of the interface area in voxel units (see the README on alpha).
  itkSetMacro(Alpha, double);
  itkGetConstMacro(Alpha, double);
  // The scanner's blur, mm: the standard deviation of a Gaussian point-spread function
  // the data term applies to the segmentation (0 = none; intensity input only).
  itkSetMacro(BlurSigma, double);
  itkGetConstMacro(BlurSigma, double);
  // Initial lattice edge in mm; 0 = from the image (dsc::defaultEdgeLength: 2 or 3
  // voxel lengths).
  itkSetMacro(EdgeLength, double);
  itkGetConstMacro(EdgeLength, double);
  itkSetMacro(MaximumNumberOfIterations, unsigned);
  itkGetConstMacro(MaximumNumberOfIterations, unsigned);
  // Worker threads of the segmentation (0 = all cores). The mesh and the label image are
  // the same for every count. (ITK's NumberOfWorkUnits is for region-split filters; this
  // one is global.)
  itkSetMacro(NumberOfThreads, unsigned);
  itkGetConstMacro(NumberOfThreads, unsigned);
  // Memory the segmentation may reach, in MB (0 = what the machine has free when it
  // starts); a mesh that would outgrow it makes Update() throw instead of exhausting RAM.
  itkSetMacro(MemoryLimit, double);
  itkGetConstMacro(MemoryLimit, double);
  itkSetMacro(RelabelInterval, unsigned);
  itkGetConstMacro(RelabelInterval, unsigned);
  // Multi-level Otsu instead of the Gaussian mixture for the initial labels.
  itkSetMacro(UseOtsuInitialisation, bool);
  itkGetConstMacro(UseOtsuInitialisation, bool);
  itkBooleanMacro(UseOtsuInitialisation);
  // Feature-preserving fairing of the converged interface (on by default): removes the
  // noise scatter of the interface vertices; creases and junctions stay.
  itkSetMacro(InterfaceFairing, bool);
  itkGetConstMacro(InterfaceFairing, bool);
  itkBooleanMacro(InterfaceFairing);
  // A finer initial edge around layers of the first classification at most two voxels
  // thick (dsc::SegmentationParameters::refineThinLayers; off by default).
  itkSetMacro(RefineThinLayers, bool);
  itkGetConstMacro(RefineThinLayers, bool);
  itkBooleanMacro(RefineThinLayers);
  // How the intensity model reads the image between voxel centres: Auto (default) the
  // nearest voxel for sharp images and trilinear for partial-volume ones, as the image's
  // transitions show (dsc::Sampling); Linear or Nearest forced.
  enum class SamplingEnum : std::uint8_t { Auto, Linear, Nearest };
  void SetSampling(SamplingEnum s) {
    if (s != m_Sampling) {
      m_Sampling = s;
      this->Modified();
    }
  }
  SamplingEnum GetSampling() const { return m_Sampling; }
  // Inputs are probability maps (paper Eq. 8) rather than one intensity image.
  itkSetMacro(UseProbabilityInputs, bool);
  itkGetConstMacro(UseProbabilityInputs, bool);
  itkBooleanMacro(UseProbabilityInputs);

  // Release the inputs' (and the mask's and the initial labels') bulk data as soon as the
  // engine has its copy, before the iterations: the run then holds one copy of the volume
  // instead of two (0.5 GB of floats at 512^3). ITK's ReleaseDataFlag releases an input
  // only after the update. The inputs are empty after Update(); off by default.
  itkSetMacro(ReleaseInputsBeforeRun, bool);
  itkGetConstMacro(ReleaseInputsBeforeRun, bool);
  itkBooleanMacro(ReleaseInputsBeforeRun);

  using DataObjectPointerArraySizeType = ProcessObject::DataObjectPointerArraySizeType;
  using Superclass::MakeOutput;
  DataObject::Pointer MakeOutput(DataObjectPointerArraySizeType idx) override;

 protected:
  DSCSegmentationImageFilter();
  ~DSCSegmentationImageFilter() override = default;
  void GenerateOutputInformation() override;
  void GenerateInputRequestedRegion() override;
  void EnlargeOutputRequestedRegion(DataObject* output) override;
  void GenerateData() override;
  void PrintSelf(std::ostream& os, Indent indent) const override;

 private:
  // The defaults are the library's (dsc::SegmentationParameters); so are the checks of
  // the values, made when the filter runs.
  inline static const ::dsc::SegmentationParameters kDefaults{};
  unsigned m_NumberOfPhases = static_cast<unsigned>(kDefaults.phases);
  double m_Alpha = kDefaults.alpha;
  double m_BlurSigma = kDefaults.blurSigma;
  double m_EdgeLength = kDefaults.edgeLength;
  unsigned m_MaximumNumberOfIterations = static_cast<unsigned>(kDefaults.maxIterations);
  unsigned m_NumberOfThreads = static_cast<unsigned>(kDefaults.threads);
  double m_MemoryLimit = kDefaults.memoryLimitMB;
  unsigned m_RelabelInterval = static_cast<unsigned>(kDefaults.relabelInterval);
  bool m_UseOtsuInitialisation = kDefaults.initialisation == ::dsc::Initialisation::Otsu;
  bool m_InterfaceFairing = kDefaults.interfaceFairing;
  bool m_RefineThinLayers = kDefaults.refineThinLayers;
  SamplingEnum m_Sampling = SamplingEnum::Auto;
  bool m_UseProbabilityInputs = false;
  bool m_ReleaseInputsBeforeRun = false;

  // With ReleaseInputsBeforeRun, releases the inputs and the mask.
  void ReleaseConvertedInputs();
};

}  // namespace itk

#include "itkDSCSegmentationImageFilter.hxx"
