// What a run will take, before it starts, for a scheduler to ask for (DSCSegmentation
// --info, DSCBatch's memory budget). Upper bounds fitted to the runs of
// Documentation/Benchmarks.md ("Speed on real scans"): peaks of 150 MB to 7.7 GB on
// volumes of 2.1 to 134 million voxels stayed below 60 bytes per voxel plus 200 MB at
// the default edge length; run time grew linearly, about 13 microseconds per voxel of a
// real scan on the 2-core machine (phantoms took a quarter of that).
#pragma once

#include <cstdint>
#include <string>

namespace dsc {

struct RunEstimate {
  std::uint64_t peakMB = 0;
  double seconds = 0.0;  // on the 2-core reference machine, real-scan texture
  std::string timeClass;  // "under a minute", "1-10 minutes", "10-60 minutes", "over an hour"
};

// edgeVoxels: the lattice edge in voxel lengths, 0 for the default (2-3 voxels); finer
// lattices add their tetrahedra (4 per cube of the edge, 200 bytes each).
RunEstimate estimateRun(std::uint64_t voxels, double edgeVoxels = 0.0);

}  // namespace dsc
