// The interface and boundary triangles of a TetMesh, keyed by their sorted vertex
// coordinates (the FEM pass renumbers points, so indices cannot be compared), with the
// labels on their two sides. Shared by the FEM tests and DSCFemBenchmark.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc::support {

using TriangleKey = std::array<std::array<double, 3>, 3>;  // sorted vertex coordinates

// The face of tetrahedron t opposite its local vertex `skip`.
inline TriangleKey triangleKey(const TetMesh& m, std::size_t t, int skip) {
  TriangleKey k{};
  std::size_t n = 0;
  for (int j = 0; j < 4; ++j)
    if (j != skip) k[n++] = m.points[static_cast<std::size_t>(m.tets[t][static_cast<std::size_t>(j)])];
  std::sort(k.begin(), k.end());
  return k;
}

// Triangles used by one tetrahedron (first = -1, second its label) or between two labels
// (smaller first). `overShared`, if given, counts faces used by more than two tetrahedra.
inline std::map<TriangleKey, std::pair<int, int>> labelledFaces(const TetMesh& m, long* overShared = nullptr) {
  std::map<TriangleKey, std::vector<int>> uses;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) uses[triangleKey(m, t, skip)].push_back(m.labels[t]);
  std::map<TriangleKey, std::pair<int, int>> out;
  long over = 0;
  for (const auto& [k, labels] : uses) {
    over += labels.size() > 2;
    if (labels.size() == 1) out[k] = {-1, labels[0]};
    else if (labels[0] != labels[1]) out[k] = {std::min(labels[0], labels[1]), std::max(labels[0], labels[1])};
  }
  if (overShared) *overShared = over;
  return out;
}

}  // namespace dsc::support
