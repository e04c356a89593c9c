// Shared by the FEM tests: a plain TetMesh from an engine complex and back (so that the
// engine's validator can check a mesh the FEM module changed), and the labelled
// interface and boundary triangles of a TetMesh.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "LabelledFaces.h"
#include "dsc/TetMesh.h"
#include "dsc/mesh/Complex.h"
#include "dsc/mesh/Validator.h"

namespace dsc::test {

// The complex's live elements in its own frame, numbered densely.
inline TetMesh tetMeshOf(const Complex& c) {
  TetMesh m;
  std::vector<int> index(static_cast<std::size_t>(c.vertexCapacity()), -1);
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v))) {
      index[static_cast<std::size_t>(v)] = static_cast<int>(m.points.size());
      const Vec3& p = c.position(Vertex(v));
      m.points.push_back({p.x(), p.y(), p.z()});
    }
  for (Index t = 0; t < c.tetCapacity(); ++t)
    if (c.isAlive(Tet(t))) {
      std::array<int, 4> q{};
      for (std::size_t k = 0; k < 4; ++k) q[k] = index[static_cast<std::size_t>(c.tetVertices(Tet(t))[k])];
      m.tets.push_back(q);
      m.labels.push_back(c.label(Tet(t)));
    }
  return m;
}

// A complex over `box` holding the mesh (which must tile the box), for validateComplex.
inline Complex complexOf(const TetMesh& m, const Box& box, double edgeLength) {
  Complex c(box, edgeLength);
  for (const auto& p : m.points) c.addVertex(Vec3(p[0], p[1], p[2]));
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    c.addTet({m.tets[t][0], m.tets[t][1], m.tets[t][2], m.tets[t][3]}, m.labels[t]);
  c.buildAdjacency();
  return c;
}

inline ::testing::AssertionResult tilesBoxValidly(const TetMesh& m, const Box& box, double edgeLength) {
  const ValidationReport r = validateComplex(complexOf(m, box, edgeLength));
  if (r.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.violationCount << " violations:\n" << r.summary();
}

using support::TriangleKey;

// Interface and boundary triangles with the labels on their two sides (-1: outside),
// smaller label first; no face may be used by more than two tetrahedra.
inline std::map<TriangleKey, std::pair<int, int>> labelledFaces(const TetMesh& m) {
  long overShared = 0;
  auto out = support::labelledFaces(m, &overShared);
  EXPECT_EQ(overShared, 0) << "faces used by more than two tetrahedra";
  return out;
}

// Only the triangles between two labels.
inline std::map<TriangleKey, std::pair<int, int>> interfaceFaces(const TetMesh& m) {
  auto all = labelledFaces(m);
  for (auto it = all.begin(); it != all.end();) it = it->second.first < 0 ? all.erase(it) : std::next(it);
  return all;
}

}  // namespace dsc::test
