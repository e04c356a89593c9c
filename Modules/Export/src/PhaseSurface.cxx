#include "dsc/export/PhaseSurface.h"

#include <algorithm>
#include <unordered_map>

#include "ExportPhases.h"
#include "dsc/Error.h"

namespace dsc {
namespace {

// The faces of a positively oriented tetrahedron (v0, v1, v2, v3), each ordered so its
// normal points out of the tetrahedron: face f is opposite vertex f.
constexpr int kOutwardFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceRecord {
  std::array<int, 3> key;  // sorted vertex indices
  int tet;
  int face;
};

}  // namespace

TriangleSurface extractPhaseSurface(const TetMesh& mesh, int label, bool includeBoxFaces) {
  detail::requireExportableMesh(mesh, "extractPhaseSurface");
  // All faces, sorted by vertex triple, so that the (at most two) tetrahedra sharing a
  // face are adjacent: O(#tets log #tets), no hashing of triples.
  std::vector<FaceRecord> faces;
  faces.reserve(4 * mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key{mesh.tets[t][kOutwardFaces[f][0]], mesh.tets[t][kOutwardFaces[f][1]],
                             mesh.tets[t][kOutwardFaces[f][2]]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, static_cast<int>(t), f});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const FaceRecord& a, const FaceRecord& b) {
    return a.key != b.key ? a.key < b.key : a.tet < b.tet;
  });

  TriangleSurface surface;
  std::unordered_map<int, int> compact;  // mesh point index -> surface point index
  const auto emit = [&](const FaceRecord& r) {
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.tets[static_cast<std::size_t>(r.tet)][kOutwardFaces[r.face][k]];
      const auto [it, inserted] = compact.emplace(v, static_cast<int>(surface.points.size()));
      if (inserted) surface.points.push_back(mesh.points[static_cast<std::size_t>(v)]);
      tri[k] = it->second;
    }
    surface.triangles.push_back(tri);
  };

  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2) {
      throw ParameterError("extractPhaseSurface: a face is shared by " + std::to_string(j - i) +
                           " tetrahedra (the mesh is not a manifold complex)");
    }
    if (j - i == 1) {
      if (includeBoxFaces && mesh.labels[static_cast<std::size_t>(faces[i].tet)] == label) emit(faces[i]);
    } else {
      const int la = mesh.labels[static_cast<std::size_t>(faces[i].tet)];
      const int lb = mesh.labels[static_cast<std::size_t>(faces[i + 1].tet)];
      if (la != lb) {
        if (la == label) emit(faces[i]);
        if (lb == label) emit(faces[i + 1]);
      }
    }
    i = j;
  }
  return surface;
}

}  // namespace dsc
