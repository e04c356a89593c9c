// How much memory this process may still use: the smaller of the machine's available
// memory and the room left under the process's cgroup limit (a container, a SLURM job).
#pragma once

#include <cstdint>

namespace dsc {

// Bytes, or 0 when neither can be read (then no limit is assumed).
std::uint64_t availableMemoryBytes();

// The process's resident memory in bytes (0 if unknown).
std::uint64_t residentMemoryBytes();

}  // namespace dsc
