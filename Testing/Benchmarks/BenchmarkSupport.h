// Small helpers shared by the benchmark programs.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>

namespace dsc::bench {

// Peak resident memory of this process in kB (Linux VmHWM), or -1.
inline long peakRssKb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

}  // namespace dsc::bench
