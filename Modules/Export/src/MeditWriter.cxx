// Medit ASCII .mesh (read by MMG, FreeFem, meshio): tetrahedron ref = label, vertex
// ref 0, 1-based indices; MeshVersionFormatted 2 declares double-precision coordinates.
#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"

namespace dsc::detail {

void writeMedit(const TetMesh& mesh, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << mesh.points.size() << '\n';
    for (const auto& p : mesh.points) {
      out << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << " 0\n";
    }
    out << "\nTetrahedra\n" << mesh.tets.size() << '\n';
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      const auto& v = mesh.tets[t];
      out << v[0] + 1 << ' ' << v[1] + 1 << ' ' << v[2] + 1 << ' ' << v[3] + 1 << ' ' << mesh.labels[t] << '\n';
    }
    out << "\nEnd\n";
  });
}

}  // namespace dsc::detail
