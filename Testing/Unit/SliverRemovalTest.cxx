// removeSlivers (Modules/FEM): lattices of the unit box whose free vertices were shaken
// until slivers appeared are repaired to the dihedral bound; every constrained triangle
// (interface and box) survives exactly with its labels, the phase volumes are kept, every
// tetrahedron stays positive and the engine's validator accepts the result. A forced
// tetrahedron is recognised and left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "FemTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/fem/SliverRemoval.h"
#include "dsc/fem/TetMeshQuality.h"
#include "dsc/mesh/Lattice.h"

namespace {

using dsc::TetMesh;
using dsc::test::labelledFaces;
using dsc::test::tilesBoxValidly;
using Point = std::array<double, 3>;

const dsc::Box kUnitBox{dsc::Vec3::Zero(), dsc::Vec3::Ones()};

double det(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

bool allPositive(const TetMesh& m) {
  for (const auto& q : m.tets)
    if (!(det(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]) > 0.0)) return false;
  return true;
}

long countBelow(const TetMesh& m, double degrees) {
  long n = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (const double a : dsc::tetDihedralDegrees(m, t))
      if (a < degrees) {
        ++n;
        break;
      }
  return n;
}

// A 6^3 lattice of the unit box; with `slab`, label 1 below z = 0.5. Every vertex on no
// constrained triangle (not on the box, not on z = 0.5 when slab) is moved at random by
// up to 0.4 of the spacing, each move kept only if its star stays positive.
TetMesh shakenLattice(bool slab, unsigned seed) {
  const dsc::Complex c = dsc::buildLatticeComplex(kUnitBox, 1.0 / 6.0, [&](const dsc::Vec3& p) {
    return slab && p.z() < 0.5 ? dsc::Label(1) : dsc::Label(0);
  });
  TetMesh m = dsc::test::tetMeshOf(c);
  std::vector<std::vector<std::size_t>> stars(m.points.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (const int v : m.tets[t]) stars[static_cast<std::size_t>(v)].push_back(t);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1.0 / 6.0, eps = 1e-9;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Point p = m.points[v];
    bool pinned = false;
    for (const double x : p) pinned = pinned || x < eps || x > 1 - eps;
    if (slab && std::abs(p[2] - 0.5) < eps) pinned = true;
    if (pinned) continue;
    for (int attempt = 0; attempt < 20; ++attempt) {
      m.points[v] = {p[0] + 0.4 * h * u(rng), p[1] + 0.4 * h * u(rng), p[2] + 0.4 * h * u(rng)};
      bool ok = true;
      for (const std::size_t t : stars[v]) {
        const auto& q = m.tets[t];
        ok = ok && det(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]) > 1e-4 * h * h * h;
      }
      if (ok) break;
      m.points[v] = p;
    }
  }
  return m;
}

void expectConstrainedTrianglesAndVolumesKept(const TetMesh& before, const TetMesh& after) {
  EXPECT_EQ(labelledFaces(after), labelledFaces(before));
  const auto a = dsc::tetMeshQuality(before), b = dsc::tetMeshQuality(after);
  ASSERT_EQ(a.labelVolumes.size(), b.labelVolumes.size());
  for (std::size_t k = 0; k < a.labelVolumes.size(); ++k)
    EXPECT_NEAR(b.labelVolumes[k], a.labelVolumes[k], 1e-12) << "phase " << k;
  EXPECT_TRUE(allPositive(after));
  EXPECT_TRUE(tilesBoxValidly(after, kUnitBox, 1.0 / 6.0));
}

TEST(SliverRemoval, ShakenOnePhaseLatticeReachesTheBoundAndKeepsItsBox) {
  const TetMesh input = shakenLattice(false, 7);
  ASSERT_TRUE(allPositive(input));
  ASSERT_GT(countBelow(input, 10.0), 10);
  TetMesh output = input;
  const dsc::SliverRemovalStats s = dsc::removeSlivers(output);
  expectConstrainedTrianglesAndVolumesKept(input, output);
  EXPECT_EQ(s.badAfter, 0);
  EXPECT_EQ(s.forcedAfter, 0);
  EXPECT_EQ(countBelow(output, 10.0), 0);
  EXPECT_GE(dsc::tetMeshQuality(output).minDihedralDegrees, 10.0);
  EXPECT_NEAR(s.minDihedralAfter, dsc::tetMeshQuality(output).minDihedralDegrees, 1e-9);
  EXPECT_NEAR(s.minDihedralBefore, dsc::tetMeshQuality(input).minDihedralDegrees, 1e-9);
  EXPECT_GT(s.smoothed + s.edgeRemovals + s.faceFlips + s.steinerPoints, 0);
  std::printf("shaken lattice: %ld bad -> %ld, dihedral min %.2f -> %.2f; %ld edge removals, %ld face flips, "
              "%ld moves, %ld Steiner points\n",
              s.badBefore, s.badAfter, s.minDihedralBefore, s.minDihedralAfter, s.edgeRemovals, s.faceFlips,
              s.smoothed, s.steinerPoints);
}

TEST(SliverRemoval, ShakenTwoPhaseLatticeKeepsItsInterface) {
  const TetMesh input = shakenLattice(true, 11);
  ASSERT_TRUE(allPositive(input));
  ASSERT_GT(countBelow(input, 10.0), 10);
  ASSERT_FALSE(dsc::test::interfaceFaces(input).empty());
  TetMesh output = input;
  const dsc::SliverRemovalStats s = dsc::removeSlivers(output);
  expectConstrainedTrianglesAndVolumesKept(input, output);
  EXPECT_EQ(s.badAfter, 0);
  EXPECT_GE(dsc::tetMeshQuality(output).minDihedralDegrees, 10.0);
}

TEST(SliverRemoval, FlipsAndSmoothingAloneImproveAndStayValid) {
  const TetMesh input = shakenLattice(true, 3);
  TetMesh output = input;
  dsc::SliverRemovalParameters p;
  p.insertSteinerPoints = false;
  const dsc::SliverRemovalStats s = dsc::removeSlivers(output, p);
  expectConstrainedTrianglesAndVolumesKept(input, output);
  EXPECT_EQ(s.steinerPoints, 0);
  EXPECT_EQ(output.points.size(), input.points.size());
  EXPECT_GT(s.smoothed, 0);
  EXPECT_LT(s.badAfter, s.badBefore);
  EXPECT_GT(dsc::tetMeshQuality(output).minDihedralDegrees, dsc::tetMeshQuality(input).minDihedralDegrees);
}

TEST(SliverRemoval, AForcedTetrahedronIsCountedAndLeftAlone) {
  // One flat tetrahedron: all four faces are on the boundary, so it is the only mesh of
  // them; its small angles are at edges between two constrained faces.
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.05}};
  m.tets = {{0, 1, 2, 3}};
  m.labels = {0};
  ASSERT_TRUE(allPositive(m));
  ASSERT_LT(dsc::tetMeshQuality(m).minDihedralDegrees, 10.0);
  EXPECT_EQ(dsc::countForcedTetrahedra(m, 10.0), 1);
  const TetMesh before = m;
  const dsc::SliverRemovalStats s = dsc::removeSlivers(m);
  EXPECT_EQ(m.points, before.points);
  EXPECT_EQ(m.tets, before.tets);
  EXPECT_EQ(s.badAfter, 1);
  EXPECT_EQ(s.forcedAfter, 1);
  EXPECT_EQ(s.minDihedralUnforced, 180.0);
}

TEST(SliverRemoval, RejectsBadParameters) {
  TetMesh m = shakenLattice(false, 1);
  dsc::SliverRemovalParameters p;
  p.minDihedralDegrees = 0;
  EXPECT_THROW(dsc::removeSlivers(m, p), dsc::ParameterError);
  p = {};
  p.maxDihedralDegrees = 80;
  EXPECT_THROW(dsc::removeSlivers(m, p), dsc::ParameterError);
  p = {};
  p.targetMargin = 0.5;
  EXPECT_THROW(dsc::removeSlivers(m, p), dsc::ParameterError);
  m.labels.pop_back();
  EXPECT_THROW(dsc::removeSlivers(m, {}), dsc::ParameterError);
}

}  // namespace
