// Small helpers shared by the benchmark programs.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc::bench {

// Peak resident memory of this process in kB (Linux VmHWM), or -1.
inline long peakRssKb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

// Percent of voxels whose label equals the truth's.
inline double percentCorrect(const std::vector<std::uint8_t>& labels, const LabelVolume& truth) {
  long ok = 0;
  for (std::size_t v = 0; v < labels.size(); ++v) ok += labels[v] == truth.voxels[v];
  return 100.0 * static_cast<double>(ok) / static_cast<double>(labels.size());
}

}  // namespace dsc::bench
