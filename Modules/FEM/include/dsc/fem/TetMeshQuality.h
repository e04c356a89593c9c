// Shape measures of a plain TetMesh (before or after the FEM pass), for the CLI's
// report, the tests and the benchmark.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc {

struct TetMeshQuality {
  long tetrahedra = 0;
  double minDihedralDegrees = 0.0, maxDihedralDegrees = 0.0;  // over all six of every tet
  double minSignedVolume = 0.0;          // mm^3; > 0 when every tet is positively oriented
  std::vector<double> labelVolumes;      // mm^3, indexed by label (size = largest label + 1)
};

// O(#tets). An empty mesh gives zeros.
TetMeshQuality tetMeshQuality(const TetMesh& mesh);

// The six dihedral angles of tetrahedron t (degrees), at edges 01, 02, 03, 12, 13, 23;
// 0 at an edge whose two faces are degenerate. O(1).
std::array<double, 6> tetDihedralDegrees(const TetMesh& mesh, std::size_t t);

}  // namespace dsc
