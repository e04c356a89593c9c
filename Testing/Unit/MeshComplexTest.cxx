// The complex itself: lattice construction, adjacency queries, flags, compaction.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "MeshTestUtilities.h"
#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/Measures.h"

namespace dsc::test {
namespace {

TEST(MeshComplex, LatticeTilesTheBoxAndIsValid) {
  const Box box{Vec3(-1.0, 2.0, 0.5), Vec3(3.0, 4.5, 2.0)};
  Complex c = buildLatticeComplex(box, 0.5, [](const Vec3&) { return Label(0); });
  EXPECT_TRUE(isValid(c));
  // 8 x 5 x 3 cubes of six tetrahedra each.
  EXPECT_EQ(c.tetCount(), 8 * 5 * 3 * 6);
  EXPECT_EQ(c.vertexCount(), 9 * 6 * 4);
  EXPECT_NEAR(labelVolumes(c)[0], box.volume(), 1e-12 * box.volume());
}

TEST(MeshComplex, KuhnLatticeHasTheExpectedAngles) {
  Complex c = buildLatticeComplex(unitBox(), 0.25, [](const Vec3&) { return Label(0); });
  const QualityStats q = qualityStats(c);
  EXPECT_NEAR(q.minDihedral, 45.0, 1e-9);
  EXPECT_NEAR(q.maxDihedral, 90.0, 1e-9);
  EXPECT_GT(q.minQuality, 0.65);
}

TEST(MeshComplex, BoxMasksAndInterfaceFlags) {
  Complex c = makeComplex(0.25, [](const Vec3& p) { return p.x() < 0.5; });
  ASSERT_TRUE(isValid(c));
  int corners = 0, interfaceVertices = 0;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (fixedAxes(c.boxMask(v)) == 7) ++corners;
    if (c.isInterface(v)) {
      ++interfaceVertices;
      EXPECT_NEAR(c.position(v).x(), 0.5, 1e-12);
      EXPECT_FALSE(c.isJunction(v));
    }
  }
  EXPECT_EQ(corners, 8);
  EXPECT_EQ(interfaceVertices, 5 * 5);  // the plane x = 0.5
}

TEST(MeshComplex, StarRingAndAdjacencyAgreeWithTheTetrahedra) {
  Complex c = buildLatticeComplex(unitBox(), 0.25, [](const Vec3&) { return Label(0); });
  // An interior vertex of the Kuhn lattice has 24 tetrahedra and 14 neighbours.
  const Vertex centre(2 + 5 * (2 + 5 * 2));
  std::vector<Tet> star;
  c.star(centre, star);
  EXPECT_EQ(star.size(), 24u);
  std::vector<Vertex> nbrs;
  c.adjacentVertices(centre, nbrs);
  EXPECT_EQ(nbrs.size(), 14u);
  for (Vertex w : nbrs) {
    std::vector<Tet> ring;
    std::vector<Vertex> rv;
    ASSERT_TRUE(c.edgeRing(centre, w, ring, rv));
    EXPECT_EQ(ring.size(), rv.size()) << "interior edges have closed rings";
    for (std::size_t i = 0; i < ring.size(); ++i) {
      // Every ring tetrahedron is (a, b, r[i], r[i+1]) and positively oriented that way.
      const Vertex r0 = rv[i], r1 = rv[(i + 1) % rv.size()];
      for (Vertex x : {centre, w, r0, r1}) EXPECT_GE(c.localIndex(ring[i], x), 0);
      EXPECT_GT(orient3d(c.position(centre), c.position(w), c.position(r0), c.position(r1)), 0.0);
    }
  }
  // A box edge has an open fan.
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  ASSERT_TRUE(c.edgeRing(Vertex(0), Vertex(1), ring, rv));
  EXPECT_EQ(rv.size(), ring.size() + 1);
  EXPECT_FALSE(c.edgeRing(Vertex(0), Vertex(24), ring, rv)) << "not an edge";
}

TEST(MeshComplex, JunctionFlagsWhereThreeLabelsMeet) {
  Complex c = buildLatticeComplex(unitBox(), 0.25, [](const Vec3& p) {
    if (p.x() < 0.5) return Label(0);
    return p.y() < 0.5 ? Label(1) : Label(2);
  });
  ASSERT_TRUE(isValid(c));
  int junction = 0;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    const bool onLine = std::abs(c.position(v).x() - 0.5) < 1e-12 &&
                        std::abs(c.position(v).y() - 0.5) < 1e-12;
    EXPECT_EQ(c.isJunction(v), onLine) << "vertex " << vi;
    junction += c.isJunction(v);
  }
  EXPECT_EQ(junction, 5);
  EXPECT_NEAR(junctionLength(c), 1.0, 1e-12);
}

TEST(MeshComplex, CompactRenumbersAndStaysValid) {
  Complex c = makeComplex(0.2, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
  // Compaction of a dense complex is the identity (compaction after collapses is
  // tested with the operations).
  const Index nv = c.vertexCount(), nt = c.tetCount();
  const auto map = c.compact();
  EXPECT_EQ(c.vertexCount(), nv);
  EXPECT_EQ(c.tetCount(), nt);
  for (Index i = 0; i < nv; ++i) EXPECT_EQ(map[i], i);
  EXPECT_TRUE(isValid(c));
}

TEST(MeshComplex, SpatialCompactionIsAPermutationAlongTheMortonCurve) {
  Complex c = makeComplex(0.2, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
  // The lattice is numbered in raster order; compaction after collapses (holes) is
  // tested with the operations.
  const Complex before = c;
  const auto map = c.compact(Complex::Order::Spatial);
  ASSERT_TRUE(isValid(c));
  ASSERT_EQ(c.vertexCount(), before.vertexCount());
  ASSERT_EQ(c.tetCount(), before.tetCount());
  std::vector<int> hit(static_cast<std::size_t>(c.vertexCount()), 0);
  bool moved = false;
  for (Index v = 0; v < before.vertexCapacity(); ++v) {
    ASSERT_NE(map[v], kNoIndex);
    ++hit[static_cast<std::size_t>(map[v])];
    EXPECT_EQ(c.position(Vertex(map[v])), before.position(Vertex(v)));
    EXPECT_EQ(c.isInterface(Vertex(map[v])), before.isInterface(Vertex(v)));
    moved |= map[v] != v;
  }
  for (int h : hit) EXPECT_EQ(h, 1) << "the vertex map is a permutation";
  EXPECT_TRUE(moved) << "the raster order of the lattice is not a Morton order";
  const auto va = labelVolumes(c), vb = labelVolumes(before);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t k = 0; k < va.size(); ++k) EXPECT_NEAR(va[k], vb[k], 1e-12);
  // Consecutive vertices are close: the mean step along the new order is a small
  // multiple of the edge, far below the raster order's jumps between rows and planes.
  double sumStep = 0.0, sumStepBefore = 0.0;
  for (Index v = 1; v < c.vertexCapacity(); ++v) {
    sumStep += (c.position(Vertex(v)) - c.position(Vertex(v - 1))).norm();
    sumStepBefore += (before.position(Vertex(v)) - before.position(Vertex(v - 1))).norm();
  }
  EXPECT_LT(sumStep, sumStepBefore);
}

// Every alive vertex's star, as the thread remembers it, is what a fresh walk gives, in
// the same order, and exactly the tetrahedra that contain the vertex.
void expectStarsCurrent(const Complex& c, const std::string& after) {
  std::vector<std::vector<Tet>> containing(static_cast<std::size_t>(c.vertexCapacity()));
  for (Index t = 0; t < c.tetCapacity(); ++t)
    if (c.isAlive(Tet(t)))
      for (Index v : c.tetVertices(Tet(t))) containing[static_cast<std::size_t>(v)].push_back(Tet(t));
  std::vector<Tet> remembered, walked;
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    if (!c.isAlive(Vertex(v))) continue;
    c.star(Vertex(v), remembered);
    c.walkStar(Vertex(v), walked);
    ASSERT_EQ(remembered, walked) << after << ": vertex " << v;
    std::sort(walked.begin(), walked.end());
    ASSERT_EQ(walked, containing[static_cast<std::size_t>(v)]) << after << ": vertex " << v;
  }
}

// The stars a thread remembers follow splits, collapses, moves, relabelling and
// compaction, and a copy keeps stars of its own.
TEST(MeshComplex, RememberedStarsFollowEveryChange) {
  Complex c = makeComplex(0.2, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
  expectStarsCurrent(c, "construction");
  expectStarsCurrent(c, "asking again");
  auto splitSome = [](Complex& m, Index first) {
    int splits = 0;
    for (Index t = first; t < first + 40 && t < m.tetCapacity(); ++t) {
      if (!m.isAlive(Tet(t))) continue;
      const auto v = m.tetVertices(Tet(t));
      splits += splitEdge(m, Vertex(v[0]), Vertex(v[1])).isValid();
    }
    return splits;
  };
  EXPECT_GT(splitSome(c, 0), 0);
  expectStarsCurrent(c, "splits");
  int collapses = 0;
  for (Index t = 100; t < 200; t += 3) {
    if (!c.isAlive(Tet(t))) continue;
    const auto v = c.tetVertices(Tet(t));
    collapses += collapseEdgeBest(c, Vertex(v[0]), Vertex(v[1]), CollapseParameters{}).isValid();
  }
  EXPECT_GT(collapses, 0);
  expectStarsCurrent(c, "collapses");
  const Vertex moved = c.tetVertex(Tet(300), 0);
  c.setPosition(moved, c.position(moved));
  expectStarsCurrent(c, "a move");
  c.setLabel(Tet(300), c.label(Tet(300)) == 0 ? 1 : 0);
  expectStarsCurrent(c, "a relabelling");
  const Complex copy = c;
  c.compact(Complex::Order::Spatial);
  expectStarsCurrent(c, "compaction");
  expectStarsCurrent(copy, "the copy");
  EXPECT_GT(splitSome(c, 0), 0);
  expectStarsCurrent(copy, "the copy after the original changed");
  expectStarsCurrent(c, "splits after compaction");
  EXPECT_TRUE(isValid(c));
}

// findTetWithEdge gives the first tetrahedron of the star, in walkStar's order, that holds
// the other end, whether it walks (the star not remembered) or scans a remembered star;
// on irregular stars, one of them larger than a walk's stack table.
TEST(MeshComplex, FindTetWithEdgeIsTheFirstOfTheStarWithTheOtherEnd) {
  Complex c = makeComplex(0.2, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
  for (Index t = 0; t < 60; ++t)
    if (c.isAlive(Tet(t))) splitEdge(c, c.tetVertex(Tet(t), 0), c.tetVertex(Tet(t), 1));
  const Vertex hub = c.tetVertex(Tet(400), 0);
  std::vector<Tet> star;
  for (int k = 0; k < 40; ++k) {  // splits of its link's edges grow the hub's star past 48
    c.walkStar(hub, star);
    const Tet t = star[static_cast<std::size_t>(7 * k) % star.size()];
    std::vector<Vertex> link;
    for (Index w : c.tetVertices(t))
      if (w != hub.idx()) link.push_back(Vertex(w));
    splitEdge(c, link[0], link[1]);
  }
  c.walkStar(hub, star);
  ASSERT_GT(star.size(), 48u);
  for (int pass = 0; pass < 2; ++pass) {
    const Complex copy = c;  // a copy remembers no star of its own yet
    if (pass == 1)
      for (Index v = 0; v < copy.vertexCapacity(); ++v)
        if (copy.isAlive(Vertex(v))) copy.star(Vertex(v), star);
    std::vector<Tet> walked;
    for (Index a = 0; a < copy.vertexCapacity(); ++a) {
      if (!copy.isAlive(Vertex(a))) continue;
      copy.walkStar(Vertex(a), walked);
      std::vector<Index> ends;
      for (Tet t : walked)
        for (Index w : copy.tetVertices(t)) ends.push_back(w);
      ends.push_back((a + 7) % copy.vertexCapacity());  // mostly not a neighbour
      for (Index b : ends) {
        if (b == a || !copy.isAlive(Vertex(b))) continue;
        Tet expected;
        for (Tet t : walked)
          if (copy.localIndex(t, Vertex(b)) >= 0) {
            expected = t;
            break;
          }
        ASSERT_EQ(copy.findTetWithEdge(Vertex(a), Vertex(b)), expected)
            << (pass ? "remembered" : "walked") << " star of " << a << ", other end " << b;
      }
    }
  }
}

TEST(MeshComplex, AFailedImprovementStandsUntilItsStarsChange) {
  Complex c = makeComplex(0.25, [](const Vec3&) { return false; });
  const Tet t(0);
  EXPECT_FALSE(c.failedImprovementStands(t));
  c.markFailedImprovement(t);
  EXPECT_TRUE(c.failedImprovementStands(t));
  // Moving a vertex of a neighbouring tetrahedron in a vertex's star lifts the mark.
  const Vertex v = c.tetVertex(t, 0);
  c.setPosition(v, c.position(v));
  EXPECT_FALSE(c.failedImprovementStands(t));
  c.markFailedImprovement(t);
  c.compact();
  EXPECT_FALSE(c.failedImprovementStands(t)) << "compaction forgets the marks";
}

TEST(MeshComplex, ValidatorReportsBrokenState) {
  Complex c = buildLatticeComplex(unitBox(), 0.5, [](const Vec3&) { return Label(0); });
  ASSERT_TRUE(isValid(c));
  // The 2x2x2 lattice has one interior vertex (index 13): pushing it towards a box edge
  // inverts tetrahedra, which the validator must name.
  const Vertex v(13);
  c.setPosition(v, Vec3(0.95, 0.05, 0.5));
  const ValidationReport r = validateComplex(c);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.summary().find("not positively oriented"), std::string::npos) << r.summary();
}

TEST(MeshComplex, SetLabelKeepsFlagsCurrent) {
  Complex c = makeComplex(0.25, [](const Vec3& p) { return p.x() < 0.5; });
  // Relabel through the flag-keeping setter: still valid.
  c.setLabel(Tet(0), 1 - c.label(Tet(0)));
  EXPECT_TRUE(isValid(c));
}

}  // namespace
}  // namespace dsc::test
