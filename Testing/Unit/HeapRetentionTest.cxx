// With the freed memory retained, an array the size of a mesh attribute, freed and
// allocated again, comes back without page faults: the process keeps the pages.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <cstring>

#include "dsc/HeapRetention.h"

namespace {

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Seen from outside, so that the compiler keeps the allocation and its writes.
char* volatile escaped = nullptr;

// Allocates and touches `bytes`, frees them; the page faults this took.
long faultsOfAFreshArray(std::size_t bytes) {
  const long before = minorFaults();
  escaped = static_cast<char*>(std::malloc(bytes));
  if (escaped == nullptr) return -1;
  std::memset(escaped, 1, bytes);
  std::free(escaped);
  return minorFaults() - before;
}

}  // namespace

TEST(HeapRetention, AFreedArrayIsTakenAgainWithoutPageFaults) {
#if defined(__GLIBC__)
  dsc::retainFreedHeapMemory();
  constexpr std::size_t kBytes = std::size_t{16} << 20;  // 4,096 pages of 4 KB
  ASSERT_GE(faultsOfAFreshArray(kBytes), 0);  // the first time takes its pages
  // glibc's defaults map the first such array on its own and unmap it when freed; the
  // second grows the heap by fresh pages: 4,096 faults again.
  const long again = faultsOfAFreshArray(kBytes);
  EXPECT_GE(again, 0);
  EXPECT_LT(again, 256) << "freed memory went back to the kernel";
#else
  GTEST_SKIP() << "glibc's allocator only";
#endif
}
