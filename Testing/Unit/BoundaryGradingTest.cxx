// gradeBoundaryToInterfaces (Modules/FEM): long box edges are split towards the size of
// the interfaces; the mesh stays a valid tiling of the box (the engine's validator), no
// interface triangle, label or phase volume changes, and a second call has nothing to do.
#include <gtest/gtest.h>

#include <cmath>

#include "FemTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/fem/BoundaryGrading.h"
#include "dsc/fem/TetMeshQuality.h"
#include "dsc/mesh/Lattice.h"

namespace {

using dsc::TetMesh;
using dsc::test::interfaceFaces;
using dsc::test::labelledFaces;
using dsc::test::tilesBoxValidly;

const dsc::Box kUnitBox{dsc::Vec3::Zero(), dsc::Vec3::Ones()};

// A 6^3 lattice of the unit box with a small block of label 1 off-centre.
TetMesh latticeWithBlock() {
  const dsc::Complex c = dsc::buildLatticeComplex(kUnitBox, 1.0 / 6.0, [](const dsc::Vec3& p) {
    return (p.x() > 0.34 && p.x() < 0.66 && p.y() > 0.17 && p.y() < 0.5 && p.z() > 0.34 && p.z() < 0.5)
               ? dsc::Label(1)
               : dsc::Label(0);
  });
  return dsc::test::tetMeshOf(c);
}

double boundaryArea(const TetMesh& m) {
  double area = 0.0;
  for (const auto& [k, labels] : labelledFaces(m)) {
    if (labels.first >= 0) continue;
    const double u[3] = {k[1][0] - k[0][0], k[1][1] - k[0][1], k[1][2] - k[0][2]};
    const double v[3] = {k[2][0] - k[0][0], k[2][1] - k[0][1], k[2][2] - k[0][2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    area += 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  return area;
}

TEST(BoundaryGrading, SplitsBoxEdgesAndKeepsInterfacesLabelsAndVolumes) {
  const TetMesh input = latticeWithBlock();
  ASSERT_TRUE(tilesBoxValidly(input, kUnitBox, 1.0 / 6.0));
  TetMesh graded = input;
  dsc::BoundaryGradingParameters p;
  p.gradation = 0.0;  // the interface's own size on the whole box: many splits
  const dsc::BoundaryGradingStats s = dsc::gradeBoundaryToInterfaces(graded, p);
  EXPECT_GT(s.splits, 0);
  EXPECT_EQ(graded.points.size(), input.points.size() + static_cast<std::size_t>(s.splits));
  EXPECT_TRUE(tilesBoxValidly(graded, kUnitBox, 1.0 / 6.0));

  // The old points stay where they were; interfaces and volumes are unchanged.
  for (std::size_t v = 0; v < input.points.size(); ++v) ASSERT_EQ(graded.points[v], input.points[v]) << v;
  EXPECT_EQ(interfaceFaces(graded), interfaceFaces(input));
  const auto before = dsc::tetMeshQuality(input), after = dsc::tetMeshQuality(graded);
  ASSERT_EQ(after.labelVolumes.size(), before.labelVolumes.size());
  for (std::size_t k = 0; k < before.labelVolumes.size(); ++k)
    EXPECT_NEAR(after.labelVolumes[k], before.labelVolumes[k], 1e-12) << "label " << k;
  EXPECT_NEAR(boundaryArea(graded), 6.0, 1e-12);
  EXPECT_GT(labelledFaces(graded).size(), labelledFaces(input).size());

  // Done: a second call finds no edge above the target.
  TetMesh again = graded;
  EXPECT_EQ(dsc::gradeBoundaryToInterfaces(again, p).splits, 0);
  EXPECT_EQ(again.tets, graded.tets);

  // A gentler gradation splits less.
  TetMesh gentle = input;
  p.gradation = 1.0;
  EXPECT_LT(dsc::gradeBoundaryToInterfaces(gentle, p).splits, s.splits);
  EXPECT_TRUE(tilesBoxValidly(gentle, kUnitBox, 1.0 / 6.0));
}

TEST(BoundaryGrading, LeavesAMeshWithoutInterfacesAloneAndRejectsBadParameters) {
  TetMesh m = latticeWithBlock();
  std::fill(m.labels.begin(), m.labels.end(), 0);
  const TetMesh copy = m;
  EXPECT_EQ(dsc::gradeBoundaryToInterfaces(m).splits, 0);
  EXPECT_EQ(m.tets, copy.tets);
  dsc::BoundaryGradingParameters p;
  p.gradation = -1.0;
  EXPECT_THROW(dsc::gradeBoundaryToInterfaces(m, p), dsc::ParameterError);
}

}  // namespace
