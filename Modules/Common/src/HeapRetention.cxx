#include "dsc/HeapRetention.h"

#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dsc {

void retainFreedHeapMemory() {
#if defined(__GLIBC__)
  // Setting either disables glibc's own adjustment of both, so both are set: 32 MB is the
  // largest mapping threshold it accepts.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace dsc
