#pragma once
// What the allocator does with freed memory, for the programs that run a segmentation.
// Every iteration allocates and frees arrays the size of the mesh or of the volume.
// glibc's defaults hand much of that memory back to the kernel at once, and the next
// iteration takes each page again with a page fault, which is costly on a virtual
// machine. Keeping it saves that work and changes no result.

namespace dsc {

// Process-wide, glibc only (a no-op elsewhere): blocks below 32 MB come from the heap,
// and the heap keeps up to 64 MB of free memory for the next allocations. Larger blocks
// are still mapped on their own and go back to the kernel when freed, so a freed volume
// or mesh array does not stay resident. For main(), before threads start; a library
// leaves its host's allocator alone.
void retainFreedHeapMemory();

}  // namespace dsc
