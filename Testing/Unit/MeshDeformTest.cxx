// deform() end to end: growth, merging, pinching, vanishing, junctions and a fuzz run,
// with the validator after every call.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <set>

#include "MeshTestUtilities.h"
#include "dsc/Parallel.h"
#include "dsc/mesh/BlockPartition.h"
#include "dsc/mesh/Coarsening.h"
#include "dsc/mesh/Measures.h"

namespace dsc::test {
namespace {

const Vec3 kCentre(0.5, 0.5, 0.5);

double ballVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

TEST(MeshDeform, MaxStepInStarStopsAtTheLink) {
  Complex c = buildLatticeComplex(unitBox(), 0.5, [](const Vec3&) { return Label(0); });
  const Vertex v(13);  // the centre (0.5, 0.5, 0.5) of the 2x2x2 lattice
  // Towards a box corner the link is the far diagonal plane; along +x it is x = 1.
  EXPECT_NEAR(maxStepInStar(c, v, Vec3(1, 0, 0)), 0.5, 1e-12);
  EXPECT_NEAR(maxStepInStar(c, v, Vec3(0.5, 0.5, 0.5)), 1.0, 1e-12);
}

TEST(MeshDeform, BallGrowsRadiallyToTheRightVolume) {
  const double L = 1.0 / 40.0;
  double r = 0.2;
  Complex c = makeComplex(L, [&](const Vec3& p) { return (p - kCentre).norm() < r; });
  ASSERT_TRUE(isValid(c));
  while (r < 0.35 - 1e-12) {
    r = std::min(0.35, r + 0.5 * L);
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      const Vec3 dir = (c.position(v) - kCentre).normalized();
      d.set(v, kCentre + r * dir);
    }
    deform(c, d);
    ASSERT_TRUE(isValid(c)) << "at r = " << r;
  }
  // A few calls at the final radius let every vertex arrive.
  for (int k = 0; k < 3; ++k) {
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi)
      if (c.isAlive(Vertex(vi)) && c.isInterface(Vertex(vi)))
        d.set(Vertex(vi), kCentre + r * (c.position(Vertex(vi)) - kCentre).normalized());
    deform(c, d);
  }
  ASSERT_TRUE(isValid(c));
  const double v1 = labelVolumes(c)[1];
  EXPECT_NEAR(v1, ballVolume(0.35), 0.02 * ballVolume(0.35));
  EXPECT_EQ(componentsPerLabel(c)[1], 1);
}

TEST(MeshDeform, TwoBallsGrownIntoEachOtherMerge) {
  const double L = 1.0 / 24.0;
  const Vec3 a(0.3, 0.5, 0.5), b(0.7, 0.5, 0.5);
  Complex c = makeComplex(L, [&](const Vec3& p) {
    return (p - a).norm() < 0.15 || (p - b).norm() < 0.15;
  });
  ASSERT_EQ(componentsPerLabel(c)[1], 2);
  // Target: the union of two balls of radius 0.26 (they overlap by 0.12).
  auto phi = [&](const Vec3& p) { return std::min((p - a).norm(), (p - b).norm()) - 0.26; };
  for (int k = 0; k < 40; ++k) {
    stepTowards(c, phi, 0.5 * L);
    ASSERT_TRUE(isValid(c)) << "call " << k;
  }
  EXPECT_EQ(componentsPerLabel(c)[1], 1);
}

TEST(MeshDeform, DumbbellPinchedAtTheNeckSplits) {
  const double L = 1.0 / 24.0;
  const Vec3 a(0.28, 0.5, 0.5), b(0.72, 0.5, 0.5);
  auto inNeck = [&](const Vec3& p) {
    return p.x() > a.x() && p.x() < b.x() && std::hypot(p.y() - 0.5, p.z() - 0.5) < 0.09;
  };
  Complex c = makeComplex(L, [&](const Vec3& p) {
    return (p - a).norm() < 0.17 || (p - b).norm() < 0.17 || inNeck(p);
  });
  ASSERT_EQ(componentsPerLabel(c)[1], 1);
  // Target: the two balls alone; the neck must go.
  auto phi = [&](const Vec3& p) { return std::min((p - a).norm(), (p - b).norm()) - 0.17; };
  for (int k = 0; k < 40; ++k) {
    stepTowards(c, phi, 0.5 * L);
    ASSERT_TRUE(isValid(c)) << "call " << k;
  }
  EXPECT_EQ(componentsPerLabel(c)[1], 2);
}

TEST(MeshDeform, BallShrunkUntilItVanishes) {
  const double L = 1.0 / 20.0;
  double r = 0.2;
  Complex c = makeComplex(L, [&](const Vec3& p) { return (p - kCentre).norm() < r; });
  for (int k = 0; k < 80 && labelVolumes(c).size() > 1 && labelVolumes(c)[1] > 0.0; ++k) {
    r = std::max(0.0, r - 0.5 * L);
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      const Vec3 off = c.position(v) - kCentre;
      d.set(v, kCentre + (off.norm() > 1e-12 ? Vec3(r * off.normalized()) : Vec3::Zero()));
    }
    deform(c, d);
    ASSERT_TRUE(isValid(c)) << "call " << k;
  }
  const auto vol = labelVolumes(c);
  EXPECT_TRUE(vol.size() < 2 || vol[1] == 0.0) << "label 1 volume left: " << vol[1];
}

TEST(MeshDeform, MovingAJunctionKeepsThreeValidPhases) {
  const double L = 1.0 / 20.0;
  // A ball split into two phases by the plane x = 0.5: a circular triple line.
  Complex c = buildLatticeComplex(unitBox(), L, [&](const Vec3& p) {
    if ((p - kCentre).norm() >= 0.3) return Label(0);
    return p.x() < 0.5 ? Label(1) : Label(2);
  });
  ASSERT_GT(junctionLength(c), 0.0);
  // Move the dividing plane to x = 0.6 and keep the sphere where it is.
  for (int k = 0; k < 10; ++k) {
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      Vec3 p = c.position(v);
      // Only the 1|2 interface carries the plane; the junction moves with it along the
      // sphere.
      std::vector<Tet> star;
      c.star(v, star);
      bool has1 = false, has2 = false, has0 = false;
      for (Tet t : star) {
        has0 |= c.label(t) == 0;
        has1 |= c.label(t) == 1;
        has2 |= c.label(t) == 2;
      }
      if (!(has1 && has2)) continue;
      p.x() = std::min(0.6, p.x() + 0.25 * L);
      if (has0) p = kCentre + 0.3 * (p - kCentre).normalized();  // stay on the sphere
      d.set(v, p);
    }
    deform(c, d);
    ASSERT_TRUE(isValid(c)) << "call " << k;
  }
  const auto comps = componentsPerLabel(c);
  ASSERT_EQ(comps.size(), 3u);
  EXPECT_EQ(comps[1], 1);
  EXPECT_EQ(comps[2], 1);
  const auto vol = labelVolumes(c);
  EXPECT_GT(vol[1], vol[2]) << "the plane moved towards phase 2";
  EXPECT_GT(junctionLength(c), 0.0);
  for (const JunctionEdge& e : junctionEdges(c)) EXPECT_EQ(e.interfaceFaces, 3);
}

TEST(MeshDeform, FuzzRandomDestinationsKeepTheComplexValid) {
  const double L = 1.0 / 6.0;
  Complex c = buildLatticeComplex(unitBox(), L, [&](const Vec3& p) {
    if ((p - Vec3(0.4, 0.5, 0.5)).norm() < 0.3) return Label(1);
    return p.z() > 0.7 ? Label(2) : Label(0);
  });
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> coin(0, 7);  // an eighth of the interface per call
  long topologyOps = 0;
  for (int call = 0; call < 2000; ++call) {
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v) || coin(rng) != 0) continue;
      const Vec3 off(unit(rng), unit(rng), unit(rng));
      d.set(v, c.position(v) + 2.0 * L * off);
    }
    const DeformStats s = deform(c, d);
    topologyOps += s.repair.collapses + s.repair.splits;
    ASSERT_TRUE(isValid(c)) << "call " << call;
    if (call % 500 == 499) c.compact();
  }
  EXPECT_GT(topologyOps, 0) << "the fuzz should exercise collapses and splits";
}

TEST(MeshDeform, DeterministicForTheSameInput) {
  auto run = []() {
    const double L = 1.0 / 10.0;
    Complex c = makeComplex(L, [&](const Vec3& p) { return (p - kCentre).norm() < 0.25; });
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int call = 0; call < 20; ++call) {
      Destinations d(c);
      for (Index vi = 0; vi < c.vertexCapacity(); ++vi)
        if (c.isAlive(Vertex(vi)) && c.isInterface(Vertex(vi)))
          d.set(Vertex(vi),
                c.position(Vertex(vi)) + 0.5 * L * Vec3(unit(rng), unit(rng), unit(rng)));
      deform(c, d);
    }
    c.compact();
    return c;
  };
  const Complex a = run(), b = run();
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.tetCount(), b.tetCount());
  for (Index v = 0; v < a.vertexCapacity(); ++v)
    EXPECT_EQ(a.position(Vertex(v)), b.position(Vertex(v)));
  for (Index t = 0; t < a.tetCapacity(); ++t) {
    EXPECT_EQ(a.tetVertices(Tet(t)), b.tetVertices(Tet(t)));
    EXPECT_EQ(a.label(Tet(t)), b.label(Tet(t)));
  }
}

// Blocks far smaller than usual, so that many of them move, split, collapse and flip at
// once, right next to each other: the complex stays valid after every call and comes out
// the same bit for bit on 1, 2 and 4 threads.
TEST(MeshDeform, BlocksOnSeveralThreadsKeepTheComplexValidAndIdentical) {
  auto run = [](int threads, long& inBlocks, long& topologyOps) {
    Complex c;
    withThreads(threads, [&] {
      const double L = 1.0 / 14.0;
      c = buildLatticeComplex(unitBox(), L, [&](const Vec3& p) {
        if ((p - Vec3(0.4, 0.5, 0.5)).norm() < 0.3) return Label(1);
        return p.z() > 0.75 ? Label(2) : Label(0);
      });
      DeformParameters dp;
      dp.blockSide = 3.0;
      dp.minBlockCandidates = 1;
      std::mt19937_64 rng(99);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      for (int call = 0; call < 20; ++call) {
        Destinations d(c);
        for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
          const Vertex v(vi);
          if (c.isAlive(v) && c.isInterface(v))
            d.set(v, c.position(v) + 0.5 * L * Vec3(unit(rng), unit(rng), unit(rng)));
        }
        const DeformStats s = deform(c, d, dp);
        inBlocks += s.moves - s.serialMoves;
        topologyOps += s.repair.collapses + s.repair.splits + s.repair.edgeRemovals;
        ASSERT_TRUE(isValid(c)) << threads << " threads, call " << call;
        if (call % 10 == 9) c.compact();
      }
    });
    c.compact();
    return c;
  };
  long inBlocks = 0, topologyOps = 0;
  const Complex one = run(1, inBlocks, topologyOps);
  EXPECT_GT(inBlocks, 0) << "blocks should make moves";
  EXPECT_GT(topologyOps, 0);
  for (int threads : {2, 4}) {
    long unused = 0;
    const Complex many = run(threads, unused, unused);
    ASSERT_EQ(one.vertexCount(), many.vertexCount()) << threads << " threads";
    ASSERT_EQ(one.tetCount(), many.tetCount()) << threads << " threads";
    for (Index v = 0; v < one.vertexCapacity(); ++v)
      ASSERT_EQ(one.position(Vertex(v)), many.position(Vertex(v))) << threads << " threads";
    for (Index t = 0; t < one.tetCapacity(); ++t) {
      ASSERT_EQ(one.tetVertices(Tet(t)), many.tetVertices(Tet(t))) << threads << " threads";
      ASSERT_EQ(one.label(Tet(t)), many.label(Tet(t))) << threads << " threads";
    }
  }
}

// The blocks along an axis: the whole number nearest extent / side, but two where that
// is one on an axis at least one side long (so that a small volume's grid has blocks to
// run side by side), one on a shorter axis; a shifted grid has one more.
TEST(MeshDeform, BlockCountsPerAxis) {
  Complex c = makeComplex(1.0 / 10.0, [&](const Vec3& p) { return (p - kCentre).norm() < 0.25; });
  BlockPartition partition;
  const struct {
    double side, shift;
    int blocks;
  } cases[] = {{2.0, 0.0, 1}, {1.0, 0.0, 8}, {0.8, 0.0, 8}, {0.7, 0.0, 8}, {0.4, 0.0, 27},
               {0.8, 0.5, 27}, {2.0, 0.5, 8}};
  for (const auto& k : cases) {
    partition.assign(c, k.side, k.shift);
    EXPECT_EQ(partition.blockCount(), k.blocks) << "side " << k.side << ", shift " << k.shift;
  }
  // Two halves along each axis at side 0.8: the octants' vertices in eight blocks.
  partition.assign(c, 0.8, 0.0);
  std::set<int> owners;
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    const Vec3& p = c.position(Vertex(v));
    if (c.isAlive(Vertex(v)) && ((p.array() - 0.5).abs() > 0.2).all()) owners.insert(partition.owner(Vertex(v)));
  }
  EXPECT_EQ(owners.size(), 8u);
}

// A block side far below an edge (or not a length at all) is no error: the grids keep at
// most 64 blocks per axis, nearly every vertex is left to the serial pass, and the
// deformation and the coarsening end valid.
TEST(MeshDeform, AbsurdBlockSidesStayBoundedAndValid) {
  for (double side : {1e-12, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    Complex c = makeComplex(1.0 / 10.0, [&](const Vec3& p) { return (p - kCentre).norm() < 0.25; });
    DeformParameters dp;
    dp.blockSide = side;
    dp.minBlockCandidates = 1;
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi)
      if (c.isAlive(Vertex(vi)) && c.isInterface(Vertex(vi)))
        d.set(Vertex(vi), kCentre + 0.3 * (c.position(Vertex(vi)) - kCentre).normalized());
    const DeformStats s = deform(c, d, dp);
    EXPECT_GT(s.moves, 0) << "side " << side;
    ASSERT_TRUE(isValid(c)) << "side " << side;
    CoarseningParameters cp;
    cp.blockSide = side;
    cp.minBlockVertices = 1;
    coarsen(c, cp);
    ASSERT_TRUE(isValid(c)) << "side " << side;
  }
}

}  // namespace
}  // namespace dsc::test
