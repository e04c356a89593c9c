// Agreement of a voxel labelling with the ground truth: the accuracy figure of the
// voxel-baseline benchmark.
#pragma once

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// The fraction of voxels whose label equals the truth's, in [0, 1]. Labels are compared
// as they are: order both by the same convention first (LabelOrder.h).
//   result, truth  the same ImageGeometry (ParameterError otherwise), non-empty
//                  (ParameterError), voxel arrays matching the geometry (InputError)
// O(#voxels).
double correctVoxelFraction(const LabelVolume& result, const LabelVolume& truth);

}  // namespace dsc::baselines
