// The runs of a voxel grid along one axis, for the passes over a classification that
// look at how long a class lasts along a line (ThinLayers, RampBands). Internal.
#pragma once

#include <array>
#include <cstddef>

namespace dsc::detail {

// The lines along axis a: size / size[a] of them, numbered with the axis after a
// fastest. For line `line`, calls visit(k, e, at) for each maximal run [k, e) of
// positions along the axis over which key(voxel) stays the same, `at(r)` giving the
// voxel index of position r on the line (0 <= r < size[a]).
template <class Key, class Visit>
void forEachRunOnLine(const std::array<int, 3>& size, int a, std::size_t line, const Key& key, const Visit& visit) {
  const std::size_t nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]);
  const std::size_t stride[3] = {1, nx, nx * ny};
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const std::size_t first = line % static_cast<std::size_t>(size[b]) * stride[b] +
                            line / static_cast<std::size_t>(size[b]) * stride[c];
  const std::size_t s = stride[a], n = static_cast<std::size_t>(size[a]);
  const auto at = [first, s](std::size_t r) { return first + r * s; };
  std::size_t k = 0;
  while (k < n) {
    const auto own = key(at(k));
    std::size_t e = k + 1;
    while (e < n && key(at(e)) == own) ++e;
    visit(k, e, at);
    k = e;
  }
}

}  // namespace dsc::detail
