// What a run will take, before it starts, for a scheduler to ask for (DSCSegmentation
// --info, DSCBatch's memory budget). Upper bounds fitted to the runs of
// Documentation/Benchmarks.md ("Speed on real scans"): peaks of 150 MB to 7.7 GB on
// volumes of 2.1 to 134 million voxels stayed below 60 bytes per voxel plus 200 MB at
// the default edge length; run time grew linearly, about 13 microseconds per voxel of a
// real scan on the 2-core machine (phantoms took a quarter of that). The options that
// change these add their own measured rates (RunEstimateParameters).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace dsc {

struct RunEstimate {
  std::uint64_t peakMB = 0;
  double seconds = 0.0;  // on the 2-core reference machine, real-scan texture
  std::string timeClass;  // "under a minute", "1-10 minutes", "10-60 minutes", "over an hour"
};

// The options of a run that change its memory and time.
struct RunEstimateParameters {
  // The lattice edge in voxel lengths (edgeInVoxelLengths), 0 for the default (2-3
  // voxels); finer lattices add their tetrahedra (4 per cube of the edge, 200 bytes each).
  double edgeVoxels = 0.0;
  // The thin-layer refinement (SegmentationParameters::refineThinLayers): the finer mesh
  // around the layers added 41-79 bytes per voxel and took 2.3-2.6 times as long on the
  // cement micro-CT, the electrode phantom and the layers phantom (layers through most of
  // the volume); bounded by kThinLayerBytesPerVoxel and kThinLayerTimeFactor.
  bool thinLayers = false;
  // The blur model (SegmentationParameters::blurSigma > 0): the image as read and the
  // blurred segmentation beside the image (MemoryBudget::addBlurModel); the cement
  // mirrored to 256^3 took 19 bytes per voxel more and 1.2 times as long, the electrode
  // phantom 1.3 times as long.
  bool blurModel = false;
};

inline constexpr double kThinLayerBytesPerVoxel = 96.0, kThinLayerTimeFactor = 3.0;
inline constexpr double kBlurModelBytesPerVoxel = 24.0, kBlurModelTimeFactor = 1.5;

RunEstimate estimateRun(std::uint64_t voxels, const RunEstimateParameters& p = {});

// An edge in mm in voxel lengths, the cube root of the voxel volume: what --edge-voxels
// counts, and what the lattice's tetrahedra per voxel go by (4 per cube of the edge).
double edgeInVoxelLengths(double edgeMm, const std::array<double, 3>& spacingMm);

}  // namespace dsc
