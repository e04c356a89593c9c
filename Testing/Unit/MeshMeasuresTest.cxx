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
  const auto lines = junctionLengthsByLabels(c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].labels, (std::vector<Label>{0, 1, 2}));
  EXPECT_NEAR(lines[0].length, 1.0, 1e-12);
  const auto areas = interfaceAreas(c);
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_NEAR(areas[0].area, 0.5, 1e-12);  // 0|1
  EXPECT_NEAR(areas[1].area, 0.5, 1e-12);  // 0|2
  EXPECT_NEAR(areas[2].area, 0.5, 1e-12);  // 1|2
  EXPECT_EQ(componentsPerLabel(c), (std::vector<int>{1, 1, 1}));
}

TEST(MeshMeasures, JunctionLinesAreKeyedByThePhasesMeeting) {
  // Four quadrant columns around x = y = 0.5: 0 and 2 diagonal to each other, 1 and 3
  // diagonal; the column x, y < 0.5 is cut at z = 0.5 into phases 0 (below) and 4 (above).
  // Below z = 0.5 phases {0,1,2,3} meet on the axis, above {1,2,3,4}; the 0|4 plane
  // meets the 1 and 3 columns in two half-edges of length 0.5 each ({0,1,4}, {0,3,4}).
  Complex c = buildLatticeComplex(unitBox(), 0.125, [](const Vec3& p) {
    const bool lx = p.x() < 0.5, ly = p.y() < 0.5;
    if (lx && ly) return p.z() < 0.5 ? Label(0) : Label(4);
    if (!lx && ly) return Label(1);
    if (!lx && !ly) return Label(2);
    return Label(3);
  });
  const auto lines = junctionLengthsByLabels(c);
  double sum = 0.0;
  for (const auto& j : lines) sum += j.length;
  EXPECT_NEAR(sum, junctionLength(c), 1e-12);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_LT(lines[i - 1].labels, lines[i].labels);
  auto lengthOf = [&](const std::vector<Label>& key) {
    for (const auto& j : lines)
      if (j.labels == key) return j.length;
    return 0.0;
  };
  EXPECT_NEAR(lengthOf({0, 1, 2, 3}), 0.5, 1e-12);
  EXPECT_NEAR(lengthOf({1, 2, 3, 4}), 0.5, 1e-12);
  EXPECT_NEAR(lengthOf({0, 1, 4}), 0.5, 1e-12);
  EXPECT_NEAR(lengthOf({0, 3, 4}), 0.5, 1e-12);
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
