// Reading an image in a child process. The third-party readers (ITK's ImageIOs, GDCM,
// niftilib, libtiff, MetaIO, NrrdIO) parse hostile bytes; our header checks refuse every
// case found so far, but fuzzing keeps finding new ones. In a child, whatever a reader
// does on a file nobody has tried yet (abort, crash, allocate without bound, loop for
// ever) ends the child, and the caller gets one InputError instead.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "dsc/io/ImageReader.h"

namespace dsc::detail {

struct ChildLimits {
  // Address space of the child, bytes (0: none). Ignored under AddressSanitizer, which
  // reserves terabytes of shadow memory.
  std::uint64_t memoryBytes = 0;
  // CPU time of the child, seconds (0: none). Waiting for a disk costs none.
  unsigned cpuSeconds = 0;
};

// The limits readImage uses: the memory the machine (or the process's cgroup) has
// available (at least 1 GiB; no cap where that is unknown), and 600 s of CPU time.
ChildLimits defaultChildLimits();

// Runs read() in a forked child under `limits`; the image comes back through an
// anonymous memory file, without a second full copy. InputError and ParameterError of
// the child reach the caller with their message; a crash, an abort, exhausted memory
// or CPU time become InputError("<what>: ..."). Where no child can be started (no
// memfd, fork refused), read() runs here and says so in the image's notes.
LoadedImage readInChildProcess(const std::function<LoadedImage()>& read, const std::string& what,
                               const ChildLimits& limits);

}  // namespace dsc::detail
