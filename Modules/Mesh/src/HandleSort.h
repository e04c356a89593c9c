// Sorting lists of handles by index, as the repairs do with their work lists (thousands
// of tetrahedra around the moved vertices) to keep their order deterministic.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Handles.h"

namespace dsc {

// The same order as std::sort: a comparison sort for short lists, for long ones a
// radix sort (three passes of 11 bits over the non-negative 32-bit indices), whose
// cost grows with the length only.
template <class Tag>
void sortByIndex(std::vector<Handle<Tag>>& v) {
  constexpr std::size_t kRadixFrom = 512;
  if (v.size() < kRadixFrom) {
    std::sort(v.begin(), v.end());
    return;
  }
  constexpr int kBits = 11, kDigits = 3;
  constexpr std::uint32_t kMask = (1u << kBits) - 1;
  std::array<std::array<std::uint32_t, 1u << kBits>, kDigits> count{};
  for (const Handle<Tag> h : v) {
    const auto x = static_cast<std::uint32_t>(h.idx());
    for (int d = 0; d < kDigits; ++d) ++count[d][(x >> (kBits * d)) & kMask];
  }
  static thread_local std::vector<Handle<Tag>> scratch;
  scratch.resize(v.size());
  for (int d = 0; d < kDigits; ++d) {
    auto& c = count[d];
    if (c[(static_cast<std::uint32_t>(v[0].idx()) >> (kBits * d)) & kMask] == v.size()) continue;  // one digit
    std::uint32_t sum = 0;
    for (std::uint32_t& n : c) {
      const std::uint32_t here = n;
      n = sum;
      sum += here;
    }
    for (const Handle<Tag> h : v) scratch[c[(static_cast<std::uint32_t>(h.idx()) >> (kBits * d)) & kMask]++] = h;
    v.swap(scratch);
  }
}

}  // namespace dsc
