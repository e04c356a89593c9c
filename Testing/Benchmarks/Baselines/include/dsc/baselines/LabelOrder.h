// The label convention of the ground truth (label order = increasing phase mean, 0 =
// darkest), restored for labellings whose classes come out in another order.
#pragma once

#include <vector>

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// The relabelling map m (m[old] = new, a permutation of 0..phases-1) that orders labels by
// increasing mean intensity of `image` over their voxels. Labels with no voxels go after
// all populated ones; ties keep the old order, so an already ordered labelling gives
// the identity.
//   labels  values 0..phases-1 (InputError for a larger value)
//   image   same geometry as labels (ParameterError)
//   phases  in [1, 256] (ParameterError)
// O(#voxels + phases log phases).
std::vector<int> relabelByMean(const LabelVolume& labels, const FloatVolume& image, int phases);

// labels[v] <- map[labels[v]] for every voxel. Every label must index `map` and every
// map value must fit in a label (ParameterError / InputError otherwise). O(#voxels).
void applyLabelMap(LabelVolume& labels, const std::vector<int>& map);

}  // namespace dsc::baselines
