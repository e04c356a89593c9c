#pragma once
// Large arrays backed by the kernel's huge pages. Resizing a vector touches each fresh
// page on the calling thread, one page fault each, and a volume of 256^3 floats is 16,384
// pages of 4 KB: asked for before the first touch, transparent huge pages (Linux,
// "madvise" or "always" mode) make that 32 faults of 2 MB. Elsewhere, or where the
// kernel declines, nothing changes.

#include <cstddef>
#include <vector>

namespace dsc {

// Advises the kernel to back [data, data + bytes) with huge pages; a no-op below a few
// huge pages or where not supported.
void adviseHugePages(void* data, std::size_t bytes);

// v.reserve(n), new storage advised for huge pages before the elements are copied in.
template <class T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  adviseHugePages(fresh.data(), n * sizeof(T));
  fresh.assign(v.begin(), v.end());
  v.swap(fresh);
}

// v.resize(n), its storage advised for huge pages before the new elements are written.
template <class T>
void resizeOnHugePages(std::vector<T>& v, std::size_t n) {
  reserveOnHugePages(v, n);
  v.resize(n);
}

}  // namespace dsc
