#include "dsc/export/PhaseSurface.h"

#include "ExportPhases.h"
#include "dsc/Error.h"
#include "dsc/mesh/FaceMatching.h"

namespace dsc {

TriangleSurface extractPhaseSurface(const TetMesh& mesh, int label, bool includeBoxFaces) {
  detail::requireExportableMesh(mesh, "extractPhaseSurface");
  // The engine's face table: across[t][f] is the tetrahedron on the other side of face f.
  std::vector<std::array<Index, 4>> across;
  if (!matchFaces(mesh.tets, mesh.points.size(), nullptr, across))
    throw ParameterError(
        "extractPhaseSurface: a face is shared by more than two tetrahedra (the mesh is not a manifold complex)");

  TriangleSurface surface;
  std::vector<int> compact(mesh.points.size(), -1);  // mesh point index -> surface point index
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (mesh.labels[t] != label) continue;
    for (int f = 0; f < 4; ++f) {
      const Index n = across[t][static_cast<std::size_t>(f)];
      if (n == kNoIndex ? !includeBoxFaces : mesh.labels[static_cast<std::size_t>(n)] == label) continue;
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {  // kFaceVertex orders the face outward
        const int v = mesh.tets[t][static_cast<std::size_t>(kFaceVertex[f][k])];
        int& i = compact[static_cast<std::size_t>(v)];
        if (i < 0) {
          i = static_cast<int>(surface.points.size());
          surface.points.push_back(mesh.points[static_cast<std::size_t>(v)]);
        }
        tri[static_cast<std::size_t>(k)] = i;
      }
      surface.triangles.push_back(tri);
    }
  }
  return surface;
}

}  // namespace dsc
