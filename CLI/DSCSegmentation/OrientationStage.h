// The orientation stage of the CLI: the options' fibre directions and scales as the
// library's parameters, the probability maps it makes for the segmentation, and the
// files --probability-output writes them to.
#pragma once

#include <string>
#include <vector>

#include "RunControl.h"
#include "SegmentationOptions.h"
#include "dsc/orientation/OrientationMaps.h"

namespace dsc::cli {

// options' orientation settings as OrientationParameters, angles turned into directions
// with `geometry`'s axes. Throws ParameterError naming the option.
OrientationParameters orientationParameters(const SegmentationOptions& options, const ImageGeometry& geometry);

// Phases the maps make: the directions, plus one for the matrix when asked.
int orientationPhaseCount(const SegmentationOptions& options);

// --probability-output PREFIX: PREFIX1.nrrd .. PREFIXn.nrrd, or with PREFIX's own
// volume extension (maps.nii.gz -> maps1.nii.gz, ...).
std::vector<std::string> probabilityOutputPaths(const std::string& prefix, int count);

// The maps of input (rescaled to [0, 1]), with a note on stderr naming the directions
// unless quiet, reporting as the current stage of `progress` (may be null). Throws
// InputError naming the input, Cancelled once a cancel signal has arrived.
OrientationMaps makeOrientationMaps(const SegmentationOptions& options, const FloatVolume& rescaled,
                                    ProgressReporter* progress);

}  // namespace dsc::cli
