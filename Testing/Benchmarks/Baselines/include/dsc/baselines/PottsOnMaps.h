// A Potts model on probability maps, the voxel peer of the DSC probability model:
//   E(L) = sum_v (1 - P_{L_v}(v))^2 + beta * #{6-neighbour pairs (u, v) : L_u != L_v}
// minimised by iterated conditional modes from the arg-max labels, red-black sweeps
// (PottsIcm.h explains why), fixed data costs.
#pragma once

#include <vector>

#include "dsc/image/Volume.h"

namespace dsc::baselines {

// Label k is map k. maps: 2..255 maps on one grid (ParameterError otherwise);
// beta >= 0; stops after a sweep that changes nothing or after maxSweeps.
LabelVolume pottsOnMapsLabels(const std::vector<FloatVolume>& maps, double beta, int maxSweeps = 30);

// The arg-max of the maps (ties: the lower label).
LabelVolume argmaxLabels(const std::vector<FloatVolume>& maps);

}  // namespace dsc::baselines
