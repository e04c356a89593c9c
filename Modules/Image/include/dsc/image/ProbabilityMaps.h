// The input checks of the probability model, shared by every front end (CLI, ITK
// pipeline, Python): one map per phase on one grid, values in [0, 1], some mass.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

struct ProbabilityMapSummary {
  std::size_t voxels = 0;
  std::size_t voxelsOffOne = 0;  // where the maps' sum is off 1 by more than 0.05
  double meanSum = 0.0;
  // Whether the maps are probably not one per phase: more than 1 % of the voxels off 1.
  // (The model still runs: it compares the maps.)
  bool farFromPartition() const { return voxelsOffOne > voxels / 100; }
};

// Throws InputError, naming names[k] (or "probability map k+1"), when fewer than two maps
// are given, a map's grid is not `geometry`'s (sameGrid: up to the rounding of file
// formats), a value is outside [0, 1] (NaN included), or the maps are zero everywhere.
ProbabilityMapSummary checkProbabilityMaps(const std::vector<const FloatVolume*>& maps, const ImageGeometry& geometry,
                                           const std::vector<std::string>& names = {});

}  // namespace dsc
