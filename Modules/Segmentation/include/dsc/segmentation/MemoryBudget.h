// The memory a segmentation may take, and what a mesh of a given size takes: 40 MB + 24
// bytes per voxel + 200 bytes per tetrahedron (the complex, its attributes, the voxel
// labels and the exported copy), an upper bound of the run's peak at edge lengths of 1 to
// 3 voxels.
#pragma once

#include <cstdint>

namespace dsc {

struct MemoryBudget {
  static constexpr double kFixedBytes = 40e6, kBytesPerVoxel = 24.0, kBytesPerTetrahedron = 200.0;

  std::uint64_t limitBytes = 0;  // 0: no limit
  std::uint64_t voxels = 0;

  // limitMB > 0: that many megabytes (1e6 bytes); 0: what the machine (and the process's
  // cgroup) has available now plus what the process holds already (the image).
  static MemoryBudget forRun(double limitMB, std::uint64_t voxels);

  double peakBytes(double tetrahedra) const {
    return kFixedBytes + kBytesPerVoxel * static_cast<double>(voxels) + kBytesPerTetrahedron * tetrahedra;
  }
  // The largest mesh that fits (0 when there is no limit).
  std::uint64_t maxTetrahedra() const {
    if (limitBytes == 0) return 0;
    const double room = static_cast<double>(limitBytes) - peakBytes(0.0);
    return room > kBytesPerTetrahedron ? static_cast<std::uint64_t>(room / kBytesPerTetrahedron) : 1;
  }
  // Throws ParameterError("<what> would need about X GB (N tetrahedra at edge length L),
  // more than the Y GB ...") when a mesh of `tetrahedra` does not fit.
  void require(double tetrahedra, double edgeLength, const char* what) const;
};

}  // namespace dsc
