// The memory a segmentation may take, and what each stage of the run holds at its peak:
// a fixed part plus bytes per voxel and per tetrahedron. A run is refused when a stage
// would outgrow the limit, before that stage allocates.
//
// The rates are upper bounds of the peak resident memory measured per stage (VmHWM) on
// the cement micro-CT and phantoms from 128^3 to 512^3 voxels, at edge lengths of 1 to 3
// voxels; the per-tetrahedron rates include the slack of growing arrays and the
// renumbering's fresh array beside the old ones.
#pragma once

#include <cstdint>

namespace dsc {

enum class MemoryStage {
  Start,        // the smoothed copies of the image and the first classification; no mesh
  InitialMesh,  // the image, the smoothed start, the classes and the lattice as it is refined
  Iterations,   // the image, the voxel labels, the complex and its per-vertex arrays
};

struct MemoryStageCost {
  double bytesPerVoxel = 0.0;
  double bytesPerTetrahedron = 0.0;
};

struct MemoryBudget {
  // The libraries, the interface forces' block of faces, the threads' buffers.
  static constexpr double kFixedBytes = 100e6;

  std::uint64_t limitBytes = 0;  // 0: no limit
  std::uint64_t voxels = 0;
  MemoryStageCost start{17.0, 0.0}, initialMesh{13.0, 75.0}, iterations{7.0, 155.0};

  // The intensity model. limitMB > 0: that many megabytes (1e6 bytes); 0: what the
  // machine (and the process's cgroup) has available now plus what the process holds
  // already (the image).
  static MemoryBudget forRun(double limitMB, std::uint64_t voxels);
  // The probability model on `maps` maps of `voxels` voxels each, which the model holds
  // (4 bytes per map and voxel) in place of the intensity model's image and start.
  static MemoryBudget forProbabilityRun(double limitMB, std::uint64_t voxels, int maps);

  // The blur model (SegmentationParameters::blurSigma) holds the image as read beside
  // the one it rewrites, from the initial mesh on (4 bytes per voxel), and at each mean
  // update the segmentation's image, its blurred copy and the blur's scratch (12 more).
  void addBlurModel() {
    initialMesh.bytesPerVoxel += 4.0;
    iterations.bytesPerVoxel += 16.0;
  }
  // The thin-layer refinement (SegmentationParameters::refineThinLayers) holds one flag
  // per voxel through the run, and a second while it finds them.
  void addThinLayers() {
    initialMesh.bytesPerVoxel += 2.0;
    iterations.bytesPerVoxel += 1.0;
  }
  const MemoryStageCost& cost(MemoryStage stage) const;
  double peakBytes(MemoryStage stage, double tetrahedra) const {
    const MemoryStageCost& k = cost(stage);
    return kFixedBytes + k.bytesPerVoxel * static_cast<double>(voxels) + k.bytesPerTetrahedron * tetrahedra;
  }
  // The largest mesh that fits both the initial mesh and the iterations (0 when there is
  // no limit): the initial mesh enters the first iteration whole.
  std::uint64_t maxTetrahedra() const;
  // Throws ParameterError("<what> would need about X MB (...), more than the Y MB ...")
  // when `stage` with a mesh of `tetrahedra` does not fit.
  void require(MemoryStage stage, double tetrahedra, double edgeLength, const char* what) const;
  // Throws ParameterError("<what> would need more than the Y MB ...") for a mesh whose
  // refinement stopped at maxTetrahedra() with more to refine.
  [[noreturn]] void refuseGrowth(double tetrahedra, double edgeLength, const char* what) const;
};

}  // namespace dsc
