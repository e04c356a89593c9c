// TetGen .node/.ele pair (what `tetgen -r` refines and TetView shows), 1-based, the
// region attribute of each tetrahedron = its label. Plain text: no TetGen code runs.
#include <filesystem>

#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"

namespace dsc::detail {

void writeTetGen(const TetMesh& mesh, const std::string& nodePath) {
  const std::string elePath = std::filesystem::path(nodePath).replace_extension(".ele").string();
  writeFilesAtomically({
      {nodePath,
       [&](std::ostream& out) {
         out << "# DSCSeg: " << mesh.points.size() << " points, LPS mm\n";
         out << mesh.points.size() << " 3 0 0\n";
         for (std::size_t v = 0; v < mesh.points.size(); ++v) {
           const auto& p = mesh.points[v];
           out << v + 1 << ' ' << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << '\n';
         }
       }},
      {elePath,
       [&](std::ostream& out) {
         out << "# DSCSeg: " << mesh.tets.size() << " tetrahedra, attribute = label\n";
         out << mesh.tets.size() << " 4 1\n";
         for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
           const auto& v = mesh.tets[t];
           out << t + 1 << ' ' << v[0] + 1 << ' ' << v[1] + 1 << ' ' << v[2] + 1 << ' ' << v[3] + 1 << ' '
               << mesh.labels[t] << '\n';
         }
       }},
  });
}

}  // namespace dsc::detail
