// Measures against values known for lattice-aligned shapes.
#include <gtest/gtest.h>

#include "MeshTestUtilities.h"
#include "dsc/mesh/Measures.h"

namespace dsc::test {
namespace {

TEST(MeshMeasures, BoxInsideTheBox) {
  // A cube [0.25, 0.75]^3 of label 1 is lattice-aligned at L = 0.125: exact measures.
  Complex c = makeComplex(0.125, [](const Vec3& p) {
    return (p.array() > 0.25).all() && (p.array() < 0.75).all();
  });
  const auto vol = labelVolumes(c);
  ASSERT_EQ(vol.size(), 2u);
  EXPECT_NEAR(vol[1], 0.125, 1e-12);
  EXPECT_NEAR(vol[0], 0.875, 1e-12);
  const auto areas = interfaceAreas(c);
  ASSERT_EQ(areas.size(), 1u);
  EXPECT_EQ(areas[0].a, 0);
  EXPECT_EQ(areas[0].b, 1);
  EXPECT_NEAR(areas[0].area, 6 * 0.25, 1e-12);
  EXPECT_EQ(componentsPerLabel(c), (std::vector<int>{1, 1}));
  EXPECT_EQ(junctionEdges(c).size(), 0u);
}

TEST(MeshMeasures, TripleLineLength) {
  // Three slabs meeting along the line x = 0.5, y = 0.5.
  Complex c = buildLatticeComplex(unitBox(), 0.125, [](const Vec3& p) {
    if (p.x() < 0.5) return Label(0);
    return p.y() < 0.5 ? Label(1) : Label(2);
  });
  EXPECT_NEAR(junctionLength(c), 1.0, 1e-12);
  const auto areas = interfaceAreas(c);
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_NEAR(areas[0].area, 0.5, 1e-12);  // 0|1
  EXPECT_NEAR(areas[1].area, 0.5, 1e-12);  // 0|2
  EXPECT_NEAR(areas[2].area, 0.5, 1e-12);  // 1|2
  EXPECT_EQ(componentsPerLabel(c), (std::vector<int>{1, 1, 1}));
}

TEST(MeshMeasures, ComponentsCountSeparateRegions) {
  Complex c = makeComplex(0.1, [](const Vec3& p) {
    return (p - Vec3(0.25, 0.5, 0.5)).norm() < 0.15 || (p - Vec3(0.75, 0.5, 0.5)).norm() < 0.15;
  });
  EXPECT_EQ(componentsPerLabel(c)[1], 2);
  EXPECT_EQ(componentsPerLabel(c)[0], 1);
}

TEST(MeshMeasures, QualityStatisticsOfTheLattice) {
  Complex c = buildLatticeComplex(unitBox(), 0.25, [](const Vec3&) { return Label(0); });
  const QualityStats q = qualityStats(c);
  EXPECT_EQ(q.tetrahedra, 6 * 64);
  long total = 0;
  for (long n : q.dihedralHistogram) total += n;
  EXPECT_EQ(total, 6 * q.tetrahedra);
  EXPECT_GT(q.dihedralHistogram[4], 0);  // 45 degrees
  EXPECT_GT(q.dihedralHistogram[9], 0);  // 90 degrees falls in [90, 100)
  EXPECT_NEAR(q.minQuality, q.meanQuality, 1e-12) << "all Kuhn tetrahedra are congruent";
}

}  // namespace
}  // namespace dsc::test
