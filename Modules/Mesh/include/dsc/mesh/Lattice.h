// The initial complex: a conforming lattice of cubes over the box, each split into six
// Kuhn tetrahedra around its main diagonal (dihedral angles 45, 60 and 90 degrees).
#pragma once

#include <functional>

#include "dsc/mesh/Complex.h"

namespace dsc {

// Cubes of side close to edgeLength (the box is divided into round(extent / edgeLength)
// cells per axis, at least one, so cells may be slightly anisotropic). Every tetrahedron
// gets labelAt(barycentre). Preconditions: edgeLength > 0, box non-empty, and at most
// 2^31 tetrahedra. O(cells).
Complex buildLatticeComplex(const Box& box, double edgeLength,
                            const std::function<Label(const Vec3&)>& labelAt);

}  // namespace dsc
