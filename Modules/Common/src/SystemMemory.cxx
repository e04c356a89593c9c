#include "dsc/SystemMemory.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace dsc {

namespace {

// The first number in a file ("max" and unreadable files give 0).
std::uint64_t readNumber(const char* path) {
  std::ifstream in(path);
  std::uint64_t v = 0;
  return (in >> v) ? v : 0;
}

std::uint64_t memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    std::uint64_t kb = 0;
    fields >> kb;
    return kb * 1024;
  }
  return 0;
}

// The process's own cgroup directory, from /proc/self/cgroup ("0::/path" for v2,
// "N:memory:/path" for v1): a batch scheduler's job limit sits there, not at the top.
std::string cgroupDirectory(const std::string& prefix, const std::string& root) {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find(prefix);
    if (at != std::string::npos && (prefix != "0::" || at == 0)) return root + line.substr(at + prefix.size());
  }
  return root;
}

}  // namespace

std::uint64_t availableMemoryBytes() {
  std::uint64_t available = memAvailable();
  auto narrow = [&](std::uint64_t limit, std::uint64_t used) {
    if (limit == 0 || limit > (std::uint64_t{1} << 60)) return;  // none set
    const std::uint64_t room = limit > used ? limit - used : 0;
    available = available ? std::min(available, room) : room;
  };
  const std::string v2 = cgroupDirectory("0::", "/sys/fs/cgroup");
  narrow(readNumber((v2 + "/memory.max").c_str()), readNumber((v2 + "/memory.current").c_str()));
  const std::string v1 = cgroupDirectory(":memory:", "/sys/fs/cgroup/memory");
  narrow(readNumber((v1 + "/memory.limit_in_bytes").c_str()), readNumber((v1 + "/memory.usage_in_bytes").c_str()));
  return available;
}

std::uint64_t residentMemoryBytes() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace dsc
