// The allowed range of every parameter a user sets, written once. The library refuses
// values outside them (validateParameters, ParameterError); the command line's parser
// and --help, the 3D Slicer module's constraints, the ITK filter and the Python module
// all read them from here, and their defaults from SegmentationParameters{}.
#pragma once

#include <string>

#include "dsc/Parallel.h"

namespace dsc {

struct ParameterRange {
  const char* name;  // as the messages name it
  double minimum;
  double maximum;
  bool integer;
  const char* unit;  // "" for none
};

// Whether v lies in [minimum, maximum] (and is whole for an integer parameter); NaN never.
bool inRange(const ParameterRange& r, double v);

// A bound as messages and help print it: "0.1", "1000", "1e6".
std::string numberText(double v);

// "2..255" for an integer range, "[0, 1e9] MB" for a real one.
std::string rangeText(const ParameterRange& r);

namespace ranges {

inline constexpr ParameterRange phases{"phases", 2, 255, true, ""};
inline constexpr ParameterRange alpha{"alpha", 0, 1000, false, ""};
// mm; 0 = from the image (SegmentationParameters::edgeLength).
inline constexpr ParameterRange edgeLength{"edge length", 0, 1e6, false, "mm"};
// The command line's alternative in voxel lengths; 0 = from the image.
inline constexpr ParameterRange edgeVoxels{"edge length in voxels", 0.5, 100, false, "voxel lengths"};
inline constexpr ParameterRange maxIterations{"max iterations", 0, 100000, true, ""};
inline constexpr ParameterRange relabelInterval{"relabel interval", 0, 100000, true, ""};
inline constexpr ParameterRange threads{"threads", 0, kMaxThreads, true, ""};
inline constexpr ParameterRange memoryLimitMB{"memory limit", 0, 1e9, false, "MB"};
// The FEM pass (FemRemesh.h; the command line checks them also in builds without it):
// higher dihedral targets do not finish, radius-edge bounds below 1.1 neither.
inline constexpr ParameterRange femMinDihedralDegrees{"FEM minimum dihedral angle", 1, 20, false, "degrees"};
inline constexpr ParameterRange femRadiusEdge{"FEM radius-edge ratio", 1.1, 100, false, ""};

}  // namespace ranges

}  // namespace dsc
