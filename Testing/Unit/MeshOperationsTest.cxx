// Every local operation on small hand-made configurations, including the refusals; the
// validator after each.
#include <gtest/gtest.h>

#include <random>

#include "MeshTestUtilities.h"
#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/EdgeRemoval.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/MultiFaceRemoval.h"
#include "dsc/mesh/Smoothing.h"

namespace dsc::test {
namespace {

Complex lattice(double L, Label (*labelAt)(const Vec3&) = [](const Vec3&) { return Label(0); }) {
  return buildLatticeComplex(unitBox(), L, labelAt);
}

Vertex vertexAt(const Complex& c, const Vec3& p) {
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v)) && (c.position(Vertex(v)) - p).norm() < 1e-9) return Vertex(v);
  return Vertex();
}

TEST(MeshOperations, SplitInteriorEdge) {
  Complex c = lattice(0.25);
  const Vertex a = vertexAt(c, Vec3(0.5, 0.5, 0.5)), b = vertexAt(c, Vec3(0.75, 0.5, 0.5));
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  ASSERT_TRUE(c.edgeRing(a, b, ring, rv));
  const Index tets = c.tetCount();
  const Vertex m = splitEdge(c, a, b);
  ASSERT_TRUE(m.isValid());
  EXPECT_EQ(c.tetCount(), tets + static_cast<Index>(ring.size()));
  EXPECT_TRUE(c.position(m).isApprox(Vec3(0.625, 0.5, 0.5)));
  EXPECT_EQ(c.boxMask(m), 0);
  EXPECT_TRUE(isValid(c));
}

// The halves of every tetrahedron around (a, b), made the general way: replaceTets
// matches their faces.
Vertex splitByFaceMatching(Complex& c, Vertex a, Vertex b) {
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  if (!c.edgeRing(a, b, ring, rv)) return Vertex();
  const Vertex m = c.addVertex(0.5 * (c.position(a) + c.position(b)));
  std::vector<TetSpec> halves;
  for (Tet r : ring)
    for (int replaced : {c.localIndex(r, a), c.localIndex(r, b)}) {
      TetSpec s{c.tetVertices(r), c.label(r)};
      s.v[replaced] = m.idx();
      halves.push_back(s);
    }
  c.replaceTets(ring, halves, nullptr, Complex::FlagUpdate::None);
  c.updateVertexFlags(m);
  return m;
}

TEST(MeshOperations, BisectionEqualsTheGeneralReplacement) {
  // Edges of a labelled lattice split one after another, inside and on the box: the
  // bisection's shortcut and replaceTets give the same complex, slot for slot.
  Complex fast = lattice(0.25, [](const Vec3& x) { return Label(x[0] + 0.3 * x[1] > 0.55 ? 1 : 0); });
  Complex general = fast;
  std::mt19937 rng(5);
  int splits = 0;
  for (int round = 0; round < 300; ++round) {
    const Tet t(static_cast<Index>(rng() % static_cast<unsigned>(fast.tetCapacity())));
    if (!fast.isAlive(t)) continue;
    const auto& tv = fast.tetVertices(t);
    const int i = static_cast<int>(rng() % 4), j = (i + 1 + static_cast<int>(rng() % 3)) % 4;
    const Vertex a(tv[i]), b(tv[j]);
    // A quality bound keeps the complex valid; where it refuses, neither splits.
    const Vertex m1 = splitEdge(fast, a, b, 0.5, 0.1);
    if (!m1.isValid()) continue;
    ASSERT_EQ(m1, splitByFaceMatching(general, a, b));
    ++splits;
  }
  EXPECT_GT(splits, 100);
  ASSERT_EQ(fast.tetCapacity(), general.tetCapacity());
  ASSERT_EQ(fast.vertexCapacity(), general.vertexCapacity());
  for (Index t = 0; t < fast.tetCapacity(); ++t) {
    ASSERT_EQ(fast.isAlive(Tet(t)), general.isAlive(Tet(t)));
    if (!fast.isAlive(Tet(t))) continue;
    EXPECT_EQ(fast.tetVertices(Tet(t)), general.tetVertices(Tet(t))) << t;
    EXPECT_EQ(fast.label(Tet(t)), general.label(Tet(t))) << t;
    for (int f = 0; f < 4; ++f) EXPECT_EQ(fast.neighbour(Tet(t), f), general.neighbour(Tet(t), f)) << t;
  }
  for (Index v = 0; v < fast.vertexCapacity(); ++v) {
    EXPECT_EQ(fast.incidentTet(Vertex(v)), general.incidentTet(Vertex(v))) << v;
    EXPECT_EQ(fast.isInterface(Vertex(v)), general.isInterface(Vertex(v))) << v;
  }
  EXPECT_TRUE(isValid(fast));
  EXPECT_TRUE(isValid(general));
}

TEST(MeshOperations, SplitBoxEdgeKeepsTheNewVertexOnTheBox) {
  Complex c = lattice(0.25);
  const Vertex a = vertexAt(c, Vec3(0, 0, 0)), b = vertexAt(c, Vec3(0.25, 0, 0));
  const Vertex m = splitEdge(c, a, b, 0.5);
  ASSERT_TRUE(m.isValid());
  EXPECT_EQ(c.boxMask(m), boxPlaneBit(1, false) | boxPlaneBit(2, false));
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, SplitRefusesNonEdgesAndBadParameters) {
  Complex c = lattice(0.25);
  const Vertex a = vertexAt(c, Vec3(0, 0, 0)), far = vertexAt(c, Vec3(1, 1, 1));
  EXPECT_FALSE(splitEdge(c, a, far).isValid());
  const Vertex b = vertexAt(c, Vec3(0.25, 0, 0));
  EXPECT_FALSE(splitEdge(c, a, b, 1.0).isValid());
  EXPECT_FALSE(splitEdge(c, a, b, 0.5, 0.99).isValid()) << "quality bound not reachable";
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, CollapseSplitVertexBackAndCompact) {
  Complex c = lattice(0.25);
  const Index nv = c.vertexCount(), nt = c.tetCount();
  const Vertex a = vertexAt(c, Vec3(0.5, 0.5, 0.5)), b = vertexAt(c, Vec3(0.75, 0.5, 0.5));
  const Vertex m = splitEdge(c, a, b);
  ASSERT_TRUE(m.isValid());
  CollapseParameters p;
  EXPECT_TRUE(collapseEdge(c, m, a, c.position(a), p));
  EXPECT_FALSE(c.isAlive(m));
  EXPECT_EQ(c.vertexCount(), nv);
  EXPECT_EQ(c.tetCount(), nt);
  EXPECT_TRUE(isValid(c));
  c.compact();
  EXPECT_EQ(c.vertexCapacity(), nv);
  EXPECT_EQ(c.tetCapacity(), nt);
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, CollapseRespectsTheBox) {
  Complex c = lattice(0.25);
  const Vertex corner = vertexAt(c, Vec3(0, 0, 0)), edge = vertexAt(c, Vec3(0.25, 0, 0));
  const Vertex inner = vertexAt(c, Vec3(0.25, 0.25, 0.25));
  CollapseParameters p;
  p.minQuality = 0.0;
  // A corner never moves; a box-edge vertex may move into the corner.
  EXPECT_FALSE(isCollapsePositionAllowed(c, corner, edge, c.position(edge)));
  EXPECT_TRUE(isCollapsePositionAllowed(c, edge, corner, c.position(corner)));
  EXPECT_FALSE(isCollapsePositionAllowed(c, edge, corner, 0.5 * (c.position(edge) + c.position(corner))));
  // An interior vertex may move onto the box, not the reverse.
  const Vertex face = vertexAt(c, Vec3(0.25, 0.25, 0));
  EXPECT_TRUE(isCollapsePositionAllowed(c, inner, face, c.position(face)));
  EXPECT_FALSE(isCollapsePositionAllowed(c, face, inner, c.position(inner)));
  EXPECT_TRUE(collapseEdge(c, edge, corner, c.position(corner), p));
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, LinkConditionRefusesJoiningBoxVerticesThroughTheInterior) {
  // One cube: every vertex is on the box, and the main diagonal runs through the interior.
  Complex c = buildLatticeComplex(unitBox(), 1.0, [](const Vec3&) { return Label(0); });
  const Vertex a = vertexAt(c, Vec3(0, 0, 0)), b = vertexAt(c, Vec3(1, 1, 1));
  ASSERT_TRUE(c.findTetWithEdge(a, b).isValid());
  EXPECT_FALSE(isCollapseLinkConditionOk(c, a, b));
  // A box edge of the cube passes the link test.
  const Vertex x = vertexAt(c, Vec3(1, 0, 0));
  EXPECT_TRUE(isCollapseLinkConditionOk(c, x, a));
}

TEST(MeshOperations, SafeCollapseKeepsTheInterface) {
  Complex c = lattice(0.25, [](const Vec3& p) { return p.x() < 0.5 ? Label(1) : Label(0); });
  const double volume1 = labelVolumes(c)[1];
  const Vertex u = vertexAt(c, Vec3(0.5, 0.5, 0.5)), v = vertexAt(c, Vec3(0.5, 0.75, 0.5));
  CollapseParameters safe;
  safe.minQuality = 0.05;
  // A flat interface: the collapse within the plane keeps each label's volume.
  ASSERT_TRUE(collapseEdge(c, u, v, c.position(v), safe));
  EXPECT_TRUE(isValid(c));
  EXPECT_NEAR(labelVolumes(c)[1], volume1, 1e-12);
  // Off the interface, an interface vertex may not be collapsed safely.
  const Vertex w = vertexAt(c, Vec3(0.5, 0.25, 0.5)), off = vertexAt(c, Vec3(0.75, 0.25, 0.5));
  EXPECT_LT(collapseQuality(c, w, off, c.position(off), safe), 0.0);
  CollapseParameters unsafe = safe;
  unsafe.preserveInterface = false;
  EXPECT_GT(collapseQuality(c, w, off, c.position(off), unsafe), 0.0);
}

TEST(MeshOperations, EdgeRemovalImprovesAFlattenedRing) {
  Complex c = lattice(0.25);
  // Squash the edge (a, b) by moving a towards b: its ring tetrahedra get poor.
  const Vertex a = vertexAt(c, Vec3(0.5, 0.5, 0.5)), b = vertexAt(c, Vec3(0.75, 0.75, 0.75));
  ASSERT_TRUE(c.findTetWithEdge(a, b).isValid());
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  ASSERT_TRUE(c.edgeRing(a, b, ring, rv));
  ASSERT_EQ(ring.size(), 6u);
  // Stretching the edge along its direction makes the ring's tetrahedra long and thin.
  c.setPosition(a, Vec3(0.4, 0.4, 0.4));
  c.setPosition(b, Vec3(0.85, 0.85, 0.85));
  ASSERT_TRUE(isValid(c));
  double before = 1.0;
  for (Tet t : ring) before = std::min(before, c.quality(t));
  const double after = edgeRemovalQuality(c, a, b);
  if (after > before) {
    EXPECT_TRUE(removeEdge(c, a, b));
    EXPECT_FALSE(c.findTetWithEdge(a, b).isValid());
    EXPECT_EQ(c.tetCount(), 6 * 64 - 6 + 2 * (6 - 2));
  } else {
    EXPECT_FALSE(removeEdge(c, a, b)) << "no improvement, no change";
  }
  EXPECT_TRUE(isValid(c));
}

// A lattice with its interior vertices jittered, so that no four vertices are coplanar
// by accident (the Kuhn lattice makes every 2-3 flip degenerate).
Complex jitteredLattice(double L, unsigned seed) {
  Complex c = lattice(L);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.15 * L, 0.15 * L);
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (!c.isBoxVertex(Vertex(v)))
      c.setPosition(Vertex(v), c.position(Vertex(v)) + Vec3(u(rng), u(rng), u(rng)));
  return c;
}

TEST(MeshOperations, Flip23ThenFlip32RoundTrip) {
  // A 2-3 flip on an interior face, then the 3-2 flip of the edge it created.
  Complex c = jitteredLattice(0.25, 3);
  ASSERT_TRUE(isValid(c));
  bool flipped = false;
  Vertex p, q;
  for (Index t = 0; t < c.tetCapacity() && !flipped; ++t)
    for (int i = 0; i < 4 && !flipped; ++i) {
      const Tet n = c.neighbour(Tet(t), i);
      if (!n.isValid()) continue;
      p = c.tetVertex(Tet(t), i);
      for (Index x : c.tetVertices(n))
        if (c.localIndex(Tet(t), Vertex(x)) < 0) q = Vertex(x);
      MultiFaceRemovalParameters mp;
      mp.grow = false;
      mp.minImprovement = -1.0;  // accept any valid result: this tests the mechanics
      const Index before = c.tetCount();
      if (removeMultiFace(c, Tet(t), i, mp)) {
        flipped = true;
        EXPECT_EQ(c.tetCount(), before + 1);
      }
    }
  ASSERT_TRUE(flipped);
  EXPECT_TRUE(isValid(c));
  // The new edge (p, q) has a ring of three; the 3-2 flip removes it again.
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  ASSERT_TRUE(c.edgeRing(p, q, ring, rv));
  EXPECT_EQ(ring.size(), 3u);
  EXPECT_EQ(rv.size(), 3u);
  EdgeRemovalParameters ep;
  ep.minImprovement = -1.0;
  EXPECT_TRUE(removeEdge(c, p, q, ep));
  EXPECT_FALSE(c.findTetWithEdge(p, q).isValid());
  EXPECT_EQ(c.tetCount(), 6 * 64);
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, FlipsRefuseInterfacesAndBoxFaces) {
  Complex c = lattice(0.5, [](const Vec3& p) { return p.x() < 0.5 ? Label(1) : Label(0); });
  for (Index t = 0; t < c.tetCapacity(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Tet n = c.neighbour(Tet(t), i);
      if (!n.isValid() || c.label(n) != c.label(Tet(t))) {
        EXPECT_FALSE(flip23(c, Tet(t), i));
      }
    }
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, MultiFaceRemovalGrowsOnlyWhenItHelps) {
  Complex c = lattice(0.25);
  long done = 0;
  for (Index t = 0; t < c.tetCapacity(); ++t)
    for (int i = 0; i < 4; ++i)
      if (c.isAlive(Tet(t)) && c.neighbour(Tet(t), i).isValid()) done += removeMultiFace(c, Tet(t), i);
  EXPECT_EQ(done, 0) << "the Kuhn lattice's worst tetrahedra cannot be improved by removal";
  EXPECT_TRUE(isValid(c));
}

TEST(MeshOperations, SmoothingImprovesADisplacedVertexAndLeavesTheInterface) {
  Complex c = lattice(0.25, [](const Vec3& p) { return p.x() < 0.5 ? Label(1) : Label(0); });
  const Vertex v = vertexAt(c, Vec3(0.75, 0.5, 0.5));
  c.setPosition(v, Vec3(0.7, 0.45, 0.55));
  std::vector<Tet> star;
  c.star(v, star);
  double before = 1.0;
  for (Tet t : star) before = std::min(before, c.quality(t));
  ASSERT_TRUE(smoothVertex(c, v));
  double after = 1.0;
  for (Tet t : star) after = std::min(after, c.quality(t));
  EXPECT_GT(after, before);
  const Vertex onInterface = vertexAt(c, Vec3(0.5, 0.5, 0.5));
  EXPECT_FALSE(smoothVertex(c, onInterface));
  const Vertex corner = vertexAt(c, Vec3(1, 1, 1));
  EXPECT_FALSE(smoothVertex(c, corner));
  EXPECT_TRUE(isValid(c));
}

}  // namespace
}  // namespace dsc::test
