// Grading of the mesh boundary (the image box) to the interfaces, before the FEM pass.
//
// The segmentation coarsens the box triangles where the image is uniform, so a box face
// can carry triangles several times longer than the interface triangles a few
// millimetres away. TetGen may not split a preserved triangle (switch "Y"), and every
// point it would insert between such a box triangle and the interface encroaches upon
// the big triangle, so the tetrahedra bridging the two stay flat (below 10 degrees).
// Splitting the long box edges first, to a size that grows with the distance from the
// interfaces, removes that obstacle; it moves no point and changes no label, so the
// interfaces, the phase volumes and the box are exactly what they were.
#pragma once

#include "dsc/TetMesh.h"

namespace dsc {

struct BoundaryGradingParameters {
  // Target edge length on the boundary at a point x: min over interface vertices v of
  // (h_v + gradation * |x - v|), h_v the mean length of v's interface edges. A boundary
  // edge longer than that at its midpoint is split there. 0 = split to the interface's
  // own size everywhere; larger values keep the far box coarser.
  double gradation = 0.5;
};

struct BoundaryGradingStats {
  long splits = 0;  // boundary edges split (each adds one point)
};

// Splits boundary edges of `mesh` (faces used by one tetrahedron) at their midpoints,
// longest relative to the target first, until none is longer than the target; an edge
// is split only while it is the longest of its boundary triangles (longest-edge
// bisection, which terminates), so a triangle whose longest edge lies on an interface
// keeps its other edges. Never
// splits an edge of an interface face (a face between two labels), so every interface
// triangle is kept with its labels; every tetrahedron around a split edge becomes two
// positively oriented halves with its label. A mesh without interfaces is left alone.
// Cost: O(#boundary edges split * (#interface vertices + star size)) plus one pass over
// the mesh. Throws ParameterError for a negative gradation.
BoundaryGradingStats gradeBoundaryToInterfaces(TetMesh& mesh, const BoundaryGradingParameters& parameters = {});

}  // namespace dsc
