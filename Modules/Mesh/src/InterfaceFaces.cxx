#include "dsc/mesh/InterfaceFaces.h"

#include "dsc/Parallel.h"

namespace dsc {

std::vector<InterfaceFace> interfaceFaces(const Complex& c) {
  return collectInChunks<InterfaceFace>(
      static_cast<std::size_t>(c.tetCapacity()), std::size_t{1} << 15,
      [&](std::size_t begin, std::size_t end, std::vector<InterfaceFace>& out) {
        for (std::size_t ti = begin; ti < end; ++ti) {
          const Tet t(static_cast<Index>(ti));
          if (!c.isAlive(t)) continue;
          for (int i = 0; i < 4; ++i)
            if (isInterfaceFaceFromBelow(c, t, i)) out.push_back({t.idx(), i});
        }
      });
}

}  // namespace dsc
