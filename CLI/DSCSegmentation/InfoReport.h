// The --info report: what was read, and the Otsu thresholds that initialise the phases
// (with --orientation: the directions and scales the probability maps will be made of).
#pragma once

#include <ostream>
#include <vector>

#include "InputLoading.h"

namespace dsc::cli {

// thresholds: N-1 Otsu thresholds on the rescaled image (in [0,1]).
void printInfo(std::ostream& os, const LoadedInput& input, const SegmentationOptions& options,
               const std::vector<double>& thresholds);

}  // namespace dsc::cli
