// The segmentation stage of the CLI: a thin layer over itk::DSCSegmentationImageFilter
// reporting progress and honouring cancellation (RunControl.h).
#pragma once

#include <vector>

#include "FemStage.h"
#include "InputLoading.h"
#include "RunControl.h"
#include "dsc/TetMesh.h"
#include "dsc/segmentation/Segmentation.h"
#include "itkDSCMeshObject.h"

namespace dsc::cli {

struct SegmentationOutput {
  TetMesh mesh;                // physical LPS, labels ordered darkest first
  LabelVolume labels;          // the input's geometry
  SegmentationStats stats;
  std::vector<double> means;   // intensity model: phase means on the rescaled [0, 1] scale
  double seconds = 0.0;        // wall time of the segmentation
  itk::DSCMeshMeasures measures;  // of the segmentation's mesh
  FemPassReport fem;           // --fem-quality: what the FEM pass did (mesh then holds its result)
};

// Runs the model chosen by the options (intensity, or the probability maps they name,
// which must share the input's grid and lie in [0, 1], or the maps made in this run,
// `computedMaps`, when not null). Reports the filter's progress as the current stage of
// `progress` (may be null). Throws Cancelled when a cancel signal stopped the filter.
// input.rescaled's voxels and computedMaps are released: the engine's copy is the run's
// only one (the filter releases its inputs before the iterations). The maps are given
// back after the run with returnMaps (their filter inputs then stay), the image is not.
SegmentationOutput runSegmentation(const SegmentationOptions& options, LoadedInput& input,
                                   ProgressReporter* progress, std::vector<FloatVolume>* computedMaps = nullptr,
                                   bool returnMaps = false);

}  // namespace dsc::cli
