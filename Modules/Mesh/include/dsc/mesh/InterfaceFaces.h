// The walk over the interface faces of a complex, each face once: the measures, the
// interface forces and the fairing all start from it.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

// Calls f(t, i) once for every interface face, from the side of its smaller label: face
// i of tetrahedron t, whose outward normal (kFaceVertex order) points from label(t) to
// the larger label. Tetrahedra in index order. O(tetrahedron capacity).
template <class F>
void forEachInterfaceFace(const Complex& c, F&& f) {
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    for (int i = 0; i < 4; ++i)
      if (c.isInterfaceFace(t, i) && c.label(t) < c.label(c.neighbour(t, i))) f(t, i);
  }
}

}  // namespace dsc
