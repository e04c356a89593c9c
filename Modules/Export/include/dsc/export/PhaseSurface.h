// The closed boundary surface of one phase of a labelled tetrahedral mesh.
#pragma once

#include <array>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc {

// A triangle soup with its own compact vertex list.
struct TriangleSurface {
  std::vector<std::array<double, 3>> points;    // LPS mm, only the vertices used
  std::vector<std::array<int, 3>> triangles;    // indices into points, counter-clockwise seen from outside
};

// The faces that bound phase `label`: every tetrahedron face of that phase whose other
// side is a tetrahedron of another label, and, if `includeBoxFaces`, also every face
// of that phase on the mesh boundary (no tetrahedron on the other side), which closes
// the surface when the mesh tiles a box. Triangles are oriented so that their normals
// ((p1-p0) x (p2-p0)) point out of the phase. The triangles of a closed surface
// enclose the phase volume exactly (divergence theorem). A label absent from the mesh
// gives an empty surface. Cost O(#points + #tets). Throws ParameterError for a malformed
// mesh (see writeMesh).
TriangleSurface extractPhaseSurface(const TetMesh& mesh, int label, bool includeBoxFaces = true);

}  // namespace dsc
