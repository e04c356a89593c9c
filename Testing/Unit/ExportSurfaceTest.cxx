// Per-phase boundary surfaces: closed and outward (the divergence theorem gives back
// each phase's volume), interfaces only when asked, and the surface files read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "ExportTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/export/PhaseSurface.h"

namespace dsc {
namespace {

class PhaseSurfaces : public ::testing::TestWithParam<bool> {};

TEST_P(PhaseSurfaces, ClosedOutwardAndEncloseThePhaseVolume) {
  TetMesh mesh = test::kuhnBox(2);
  if (GetParam()) mesh = test::transformed(mesh, test::PhysicalTransform::example());
  for (int label = 0; label < 3; ++label) {
    const TriangleSurface s = extractPhaseSurface(mesh, label, true);
    ASSERT_FALSE(s.triangles.empty());
    const double expected = test::phaseVolume(mesh, label);
    EXPECT_NEAR(test::enclosedVolume(s), expected, 1e-9 * expected) << "label " << label;
    // Closed and consistently oriented: every directed edge appears once, and its
    // reverse once.
    std::multiset<std::pair<int, int>> edges;
    for (const auto& t : s.triangles) {
      for (int k = 0; k < 3; ++k) edges.insert({t[k], t[(k + 1) % 3]});
    }
    for (const auto& [a, b] : edges) {
      EXPECT_EQ(edges.count({a, b}), 1u);
      EXPECT_EQ(edges.count({b, a}), 1u);
    }
    // Only the vertices used are kept.
    std::set<int> used;
    for (const auto& t : s.triangles) used.insert(t.begin(), t.end());
    EXPECT_EQ(used.size(), s.points.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Box, PhaseSurfaces, ::testing::Bool(),
                         [](const auto& testInfo) { return testInfo.param ? "rotated" : "axisAligned"; });

TEST(PhaseSurfaceTest, InterfacesOnlyWithoutBoxFaces) {
  const int n = 2;
  const TetMesh mesh = test::kuhnBox(n, false);  // labels 0 | 1 split at x = 1
  const TriangleSurface s0 = extractPhaseSurface(mesh, 0, false);
  const TriangleSurface s1 = extractPhaseSurface(mesh, 1, false);
  // The x = 1 square, n x n cells of 2 triangles, seen from each side.
  EXPECT_EQ(s0.triangles.size(), 2u * n * n);
  EXPECT_EQ(s1.triangles.size(), 2u * n * n);
  for (const auto& p : s0.points) EXPECT_DOUBLE_EQ(p[0], 1.0);
  // Outward from phase 0 means +x.
  for (const auto& t : s0.triangles) {
    const auto& a = s0.points[t[0]];
    const auto& b = s0.points[t[1]];
    const auto& c = s0.points[t[2]];
    const double nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
    EXPECT_GT(nx, 0.0);
  }
  EXPECT_TRUE(extractPhaseSurface(mesh, 7, true).triangles.empty());
}

TEST(PhaseSurfaceTest, NonManifoldMeshIsRefused) {
  TetMesh mesh = test::kuhnBox(1);
  // A third tetrahedron on an existing face: the mirror image of tet 0's apex.
  const auto t = mesh.tets[0];
  mesh.points.push_back({-1, -1, -1});
  mesh.tets.push_back({t[0], t[1], t[2], static_cast<int>(mesh.points.size()) - 1});
  if (test::det3(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points.back()) < 0) {
    std::swap(mesh.tets.back()[0], mesh.tets.back()[1]);
  }
  mesh.labels.push_back(1);
  // Add yet another so the face (t0, t1, t2) has three tetrahedra.
  mesh.points.push_back({-2, -1, -1.5});
  mesh.tets.push_back({t[0], t[1], t[2], static_cast<int>(mesh.points.size()) - 1});
  if (test::det3(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points.back()) < 0) {
    std::swap(mesh.tets.back()[0], mesh.tets.back()[1]);
  }
  mesh.labels.push_back(1);
  try {
    extractPhaseSurface(mesh, 0, true);
    ADD_FAILURE() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("shared by more than two tetrahedra"), std::string::npos) << e.what();
  }
}

std::size_t expectedTriangles(const TetMesh& mesh) {
  std::size_t n = 0;
  for (int label = 0; label < 3; ++label) n += extractPhaseSurface(mesh, label, true).triangles.size();
  return n;
}

TEST(SurfaceFiles, StlPerPhaseReadBack) {
  if (!test::haveMeshio()) GTEST_SKIP() << "/usr/bin/python3 with meshio not available";
  TetMesh mesh = test::transformed(test::kuhnBox(2), test::PhysicalTransform::example());
  mesh.phases = defaultPhases(3, {"air", "bone", "soft tissue"});
  for (bool binary : {true, false}) {
    test::TempDir dir;
    MeshExportOptions options;
    options.binaryStl = binary;
    writeMesh(mesh, dir.file("surf.stl"), options);
    EXPECT_FALSE(std::filesystem::exists(dir.file("surf.stl")));
    EXPECT_EQ(test::fileCount(dir.path()), 3u);
    const char* names[3] = {"air", "bone", "soft_tissue"};
    for (int label = 0; label < 3; ++label) {
      const std::string file = dir.file(std::string("surf_") + names[label] + ".stl");
      const test::ReadBack r = test::readBack(file);
      ASSERT_EQ(r.exitCode, 0) << r.output;
      EXPECT_EQ(r.triangles, extractPhaseSurface(mesh, label, true).triangles.size());
      // Binary STL is single precision; ASCII keeps every digit.
      const double expected = test::phaseVolume(mesh, label);
      EXPECT_NEAR(r.surfaceVolume, expected, (binary ? 1e-4 : 1e-9) * expected) << file;
    }
  }
}

TEST(SurfaceFiles, ObjGroupsReadBack) {
  if (!test::haveMeshio()) GTEST_SKIP() << "/usr/bin/python3 with meshio not available";
  const TetMesh mesh = test::transformed(test::kuhnBox(2), test::PhysicalTransform::example());
  test::TempDir dir;
  writeMesh(mesh, dir.file("surf.obj"));
  const test::ReadBack r = test::readBack(dir.file("surf.obj"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.triangles, expectedTriangles(mesh));
  ASSERT_EQ(r.groups.size(), 3u) << r.output;
  for (int label = 0; label < 3; ++label) {
    const double expected = test::phaseVolume(mesh, label);
    EXPECT_NEAR(r.groups[label][2], expected, 1e-9 * expected);
  }
}

TEST(SurfaceFiles, VtpHasPhaseArrayAndReadsBack) {
  if (!test::haveMeshio()) GTEST_SKIP() << "/usr/bin/python3 with meshio not available";
  const TetMesh mesh = test::transformed(test::kuhnBox(2), test::PhysicalTransform::example());
  test::TempDir dir;
  writeMesh(mesh, dir.file("surf.vtp"));
  const test::ReadBack r = test::readBack(dir.file("surf.vtp"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.triangles, expectedTriangles(mesh));
  ASSERT_EQ(r.groups.size(), 3u) << r.output;
  for (int label = 0; label < 3; ++label) {
    EXPECT_EQ(r.groups[label][0], label);
    const double expected = test::phaseVolume(mesh, label);
    EXPECT_NEAR(r.groups[label][2], expected, 1e-9 * expected);
  }
}

}  // namespace
}  // namespace dsc
