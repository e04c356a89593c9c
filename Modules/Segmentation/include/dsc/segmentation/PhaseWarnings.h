// What a result says about the phases it was asked for: a phase the run left (almost)
// empty, or two neighbouring phases whose means the noise cannot tell apart. Such a
// result is still a valid mesh; the user learns that the image may hold fewer phases
// than asked, or a phase too thin or too faint for the area weight.
#pragma once

#include <string>
#include <vector>

#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc {

// A phase holding less than this fraction of the voxels is reported as lost.
constexpr double kLostPhaseFraction = 0.001;
// Neighbouring means (intensity model) closer than this many noise sigmas are reported:
// at half a sigma a voxel's intensity tells two such phases apart 60 % of the time. Right
// phases of the benchmark's phantoms and scans lie further apart, a thin phase that its
// neighbour took in closer (Benchmarks.md, "Hard cases").
constexpr double kIndistinctMeansSigmas = 0.5;

// One sentence per finding, with its evidence (volume share and mean, the noise sigma).
// labels: the voxel labels of the result (0..phases-1); means: the phase means in label
// order, sorted increasingly (empty for probability maps); noiseSigma: the residual's
// standard deviation, sqrt(external energy / voxels) (0: not checked).
std::vector<std::string> phaseWarnings(const std::vector<std::uint8_t>& labels, int phases,
                                       const std::vector<double>& means, double noiseSigma);

}  // namespace dsc
