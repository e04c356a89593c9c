// Edge split: a new vertex on edge (a, b); every tetrahedron around the edge becomes two
// with the parent's label. Used to remove slivers and caps that no collapse can fix.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

// Splits (a, b) at a + t (b - a), 0 < t < 1, if every new tetrahedron reaches minQuality
// (by default the validator's degenerate bound, so that no split can break a valid
// complex; 0 skips the check where the shapes are known, as in the lattice's bisection).
// Returns the new vertex, or invalid if (a, b) is not an edge or the split is refused.
// The new vertex lies on every box plane both ends lie on. O(|ring(a, b)|).
Vertex splitEdge(Complex& c, Vertex a, Vertex b, double t = 0.5, double minQuality = 0.02);

}  // namespace dsc
