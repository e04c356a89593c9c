// The walk over the interface faces of a complex, each face once: the measures, the
// interface forces and the fairing all start from it.
#pragma once

#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

// Whether face i of t is an interface face seen from the side of its smaller label.
inline bool isInterfaceFaceFromBelow(const Complex& c, Tet t, int i) {
  return c.isInterfaceFace(t, i) && c.label(t) < c.label(c.neighbour(t, i));
}

// Calls f(t, i) once for every interface face, from the side of its smaller label: face
// i of tetrahedron t, whose outward normal (kFaceVertex order) points from label(t) to
// the larger label. Tetrahedra in index order. O(tetrahedron capacity).
template <class F>
void forEachInterfaceFace(const Complex& c, F&& f) {
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    for (int i = 0; i < 4; ++i)
      if (isInterfaceFaceFromBelow(c, t, i)) f(t, i);
  }
}

// An interface face: face `face` of tetrahedron `tet`, seen from its smaller label.
struct InterfaceFace {
  Index tet;
  int face;
};

// The faces forEachInterfaceFace visits, in its order, found on all threads.
std::vector<InterfaceFace> interfaceFaces(const Complex& c);

}  // namespace dsc
