#include "dsc/mesh/InterfaceFaces.h"

#include "dsc/Parallel.h"

namespace dsc {

std::vector<InterfaceFace> interfaceFaces(const Complex& c) {
  // Chunks of tetrahedra on all threads, joined in chunk order: the walk's order.
  constexpr std::size_t kChunk = std::size_t{1} << 15;
  const std::size_t n = static_cast<std::size_t>(c.tetCapacity());
  std::vector<std::vector<InterfaceFace>> found(chunkCount(n, kChunk));
  parallelChunks(n, kChunk, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
    for (std::size_t ti = begin; ti < end; ++ti) {
      const Tet t(static_cast<Index>(ti));
      if (!c.isAlive(t)) continue;
      for (int i = 0; i < 4; ++i)
        if (isInterfaceFaceFromBelow(c, t, i)) found[chunk].push_back({t.idx(), i});
    }
  });
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  std::vector<InterfaceFace> faces;
  faces.reserve(total);
  for (const auto& f : found) faces.insert(faces.end(), f.begin(), f.end());
  return faces;
}

}  // namespace dsc
