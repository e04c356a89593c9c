// The allowed range of every segmentation parameter a user sets, written once. The
// library refuses values outside them (validateParameters, ParameterError); the command
// line's parser and --help, the 3D Slicer module's constraints, the ITK filter and the
// Python module all read them from here, and their defaults from SegmentationParameters{}.
// The FEM pass's ranges are in dsc/fem/FemRemeshParameters.h.
#pragma once

#include "dsc/Parallel.h"
#include "dsc/ParameterRange.h"

namespace dsc {

namespace ranges {

inline constexpr ParameterRange phases{"phases", 2, 255, true, ""};
inline constexpr ParameterRange alpha{"alpha", 0, 1000, false, ""};
// mm; also at most kMaxGaussianScaleVoxels voxel lengths of the image (validated with it).
inline constexpr ParameterRange blurSigma{"blur sigma", 0, 1e6, false, "mm"};
// mm; 0 = from the image (SegmentationParameters::edgeLength).
inline constexpr ParameterRange edgeLength{"edge length", 0, 1e6, false, "mm"};
// The command line's alternative in voxel lengths; 0 = from the image.
inline constexpr ParameterRange edgeVoxels{"edge length in voxels", 0.5, 100, false, "voxel lengths"};
inline constexpr ParameterRange maxIterations{"max iterations", 0, 100000, true, ""};
inline constexpr ParameterRange relabelInterval{"relabel interval", 0, 100000, true, ""};
inline constexpr ParameterRange threads{"threads", 0, kMaxThreads, true, ""};
inline constexpr ParameterRange memoryLimitMB{"memory limit", 0, 1e9, false, "MB"};
// Library parameters without a command-line option.
inline constexpr ParameterRange autoMaxPhases{"the automatic phase count's maximum", 2, 20, true, ""};
inline constexpr ParameterRange timeStep{"time step", 0, 10, false, "", true, false};
inline constexpr ParameterRange freezeDisplacement{"freeze displacement", 0, 1, false, "voxel lengths", false, true};

}  // namespace ranges

}  // namespace dsc
