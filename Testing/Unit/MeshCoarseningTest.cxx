// Coarsening: fewer tetrahedra, the validator after every sweep, phases kept, flat
// interfaces coarsened and curved ones left, junctions untouched.
#include <gtest/gtest.h>

#include <algorithm>

#include "MeshTestUtilities.h"
#include "dsc/mesh/Coarsening.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Repair.h"

namespace dsc::test {
namespace {

TEST(MeshCoarsening, InternalCollapsesKeepEveryPhaseExactly) {
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 12, [](const Vec3& p) {
    if (p.x() < 0.5) return Label(0);
    return p.y() < 0.5 ? Label(1) : Label(2);
  });
  const auto before = labelVolumes(c);
  const Index tets = c.tetCount();
  CoarseningParameters p;
  p.interface = false;
  for (int sweep = 0; sweep < 4; ++sweep) {
    const CoarseningStats s = coarsen(c, p);
    ASSERT_TRUE(isValid(c)) << "sweep " << sweep;
    if (sweep == 0) {
      EXPECT_GT(s.internalCollapses, 0);
    }
    EXPECT_EQ(s.interfaceCollapses, 0);
  }
  EXPECT_LT(c.tetCount(), tets * 6 / 10);
  const auto after = labelVolumes(c);
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_NEAR(after[k], before[k], 1e-12);
  EXPECT_NEAR(junctionLength(c), 1.0, 1e-12) << "the junction line is kept";
  EXPECT_GT(qualityStats(c).minQuality, 0.3 - 1e-9);
}

// Vertices that `keep` names stay where they are; the others coarsen as before.
TEST(MeshCoarsening, KeptVerticesStay) {
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 12, [](const Vec3& p) { return Label(p.x() < 0.5 ? 0 : 1); });
  std::vector<Vec3> before;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.position(Vertex(v)).z() < 0.5) before.push_back(c.position(Vertex(v)));
  CoarseningParameters p;
  p.keep = [](const Vec3& x) { return x.z() < 0.5; };
  const CoarseningStats s = coarsen(c, p);
  ASSERT_TRUE(isValid(c));
  EXPECT_GT(s.internalCollapses + s.interfaceCollapses, 0);
  std::vector<Vec3> after;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v)) && c.position(Vertex(v)).z() < 0.5) after.push_back(c.position(Vertex(v)));
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < after.size(); ++k) EXPECT_EQ(after[k], before[k]);
}

// alive comes after each grid of blocks and changes nothing.
TEST(MeshCoarsening, CallsAliveInBlocksAndChangesNothing) {
  auto lattice = [] {
    return buildLatticeComplex(unitBox(), 1.0 / 12, [](const Vec3& p) { return Label(p.x() < 0.5 ? 0 : 1); });
  };
  Complex plain = lattice(), told = lattice();
  CoarseningParameters p;
  p.blockSide = 3.0;
  p.minBlockVertices = 1;
  coarsen(plain, p);
  int calls = 0;
  p.alive = [&] { ++calls; };
  coarsen(told, p);
  EXPECT_GE(calls, 1);
  ASSERT_TRUE(isValid(told));
  ASSERT_EQ(told.tetCount(), plain.tetCount());
  for (Index v = 0; v < plain.vertexCapacity(); ++v) {
    ASSERT_EQ(told.isAlive(Vertex(v)), plain.isAlive(Vertex(v)));
    if (plain.isAlive(Vertex(v))) {
      ASSERT_EQ(told.position(Vertex(v)), plain.position(Vertex(v)));
    }
  }
}

TEST(MeshCoarsening, FlatInterfacesCoarsenCurvedOnesStay) {
  // A plane (flat) and a small ball (curvature 1/0.12 >> bound).
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 16, [](const Vec3& p) {
    if ((p - Vec3(0.5, 0.5, 0.3)).norm() < 0.12) return Label(2);
    return p.z() > 0.625 ? Label(1) : Label(0);  // a lattice plane: flat
  });
  const auto areas0 = interfaceAreas(c);
  const double plane0 = areas0[0].area;  // 0|1: the plane z = 0.625
  long planeVertices0 = 0;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    planeVertices0 += c.isAlive(Vertex(v)) && c.isInterface(Vertex(v)) && c.position(Vertex(v)).z() > 0.5;
  CoarseningParameters p;
  p.maxMeanCurvature = 0.5;  // per unit length: the plane passes, the ball (about 8) not
  for (int sweep = 0; sweep < 3; ++sweep) {
    coarsen(c, p);
    ASSERT_TRUE(isValid(c));
  }
  long planeVertices = 0;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    planeVertices += c.isAlive(Vertex(v)) && c.isInterface(Vertex(v)) && c.position(Vertex(v)).z() > 0.5;
  EXPECT_LT(planeVertices, planeVertices0) << "the flat interface lost vertices";
  const auto areas = interfaceAreas(c);
  EXPECT_NEAR(areas[0].area, plane0, 1e-9) << "a plane stays a plane";
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    if (c.isAlive(Vertex(v)) && c.isInterface(Vertex(v)) && c.position(Vertex(v)).z() > 0.5) {
      EXPECT_NEAR(c.position(Vertex(v)).z(), 0.625, 1e-9);
    }
  }
  EXPECT_EQ(componentsPerLabel(c)[2], 1);
  EXPECT_NEAR(labelVolumes(c)[2], labelVolumes(buildLatticeComplex(unitBox(), 1.0 / 16, [](const Vec3& q) {
                                  return (q - Vec3(0.5, 0.5, 0.3)).norm() < 0.12 ? Label(2) : Label(0);
                                }))[2], 1e-9)
      << "the curved ball was not touched";
}

TEST(MeshCoarsening, RepairKeepsTheLongEdgesOfACoarsenedFlatInterface) {
  // After coarsening a plane its interface edges exceed 2 L; the repair's long-edge split
  // would undo that, unless flat parts get their own, longer limit. (Edges at the box are
  // left out: the area gradient at the rim of an open surface is not a curvature.)
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 16, [](const Vec3& p) { return p.z() > 0.625 ? Label(1) : Label(0); });
  CoarseningParameters cp;
  cp.maxMeanCurvature = 0.5;
  for (int sweep = 0; sweep < 4; ++sweep) coarsen(c, cp);
  ASSERT_TRUE(isValid(c));
  const double L = c.edgeLength();
  auto longest = [&](const Complex& m) {
    double l = 0.0;
    for (Index t = 0; t < m.tetCapacity(); ++t) {
      if (!m.isAlive(Tet(t))) continue;
      const auto& v = m.tetVertices(Tet(t));
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          if (m.isInterface(Vertex(v[i])) && m.isInterface(Vertex(v[j])) && m.boxMask(Vertex(v[i])) == 0 &&
              m.boxMask(Vertex(v[j])) == 0)
            l = std::max(l, (m.position(Vertex(v[i])) - m.position(Vertex(v[j]))).norm());
    }
    return l;
  };
  const double coarsened = longest(c);
  ASSERT_GT(coarsened, 2.0 * L) << "the test needs long flat interface edges";
  auto repairedCopy = [&](double flatCurvature) {
    Complex m = c;
    RepairParameters rp;
    rp.flatCurvature = flatCurvature;
    rp.flatInterfaceEdge = 4.0;
    std::vector<Vertex> all;
    for (Index v = 0; v < m.vertexCapacity(); ++v)
      if (m.isAlive(Vertex(v))) all.push_back(Vertex(v));
    const RepairStats s = repairAround(m, all, rp);
    EXPECT_TRUE(isValid(m));
    return std::make_pair(s.splits, longest(m));
  };
  const auto plain = repairedCopy(0.0);  // every interface edge above 2 L is split
  EXPECT_GT(plain.first, 0);
  EXPECT_LE(plain.second, 2.0 * L + 1e-12);
  const auto flat = repairedCopy(0.5);  // the plane is flat: edges up to 4 L stay
  EXPECT_LT(flat.first, plain.first);
  ASSERT_LE(coarsened, 4.0 * L);
  EXPECT_NEAR(flat.second, coarsened, 1e-12) << "longest interface edge " << coarsened / L << " L";
}

TEST(MeshCoarsening, MeanCurvatureOfASphere) {
  // Vertices pushed onto a sphere of radius 0.3: |H| close to 1 / 0.3.
  const Vec3 centre(0.5, 0.5, 0.5);
  Complex c = makeComplex(1.0 / 24, [&](const Vec3& p) { return (p - centre).norm() < 0.3; });
  for (int k = 0; k < 3; ++k) {
    Destinations d(c);
    for (Index v = 0; v < c.vertexCapacity(); ++v)
      if (c.isAlive(Vertex(v)) && c.isInterface(Vertex(v)))
        d.set(Vertex(v), centre + 0.3 * (c.position(Vertex(v)) - centre).normalized());
    deform(c, d);
  }
  double sum = 0.0;
  long n = 0;
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v)) && c.isInterface(Vertex(v))) {
      sum += interfaceMeanCurvature(c, Vertex(v));
      ++n;
    }
  EXPECT_NEAR(sum / n, 1.0 / 0.3, 0.1 / 0.3);
  EXPECT_EQ(interfaceMeanCurvature(c, Vertex(0)), 0.0);  // a box corner, off the interface
}

}  // namespace
}  // namespace dsc::test
