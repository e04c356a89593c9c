// The final quality pass and the interface-aware edge removal it relies on: labels,
// volumes and the voxel labelling stay, the worst elements improve, the complex stays
// valid.
#include <gtest/gtest.h>

#include "MeshTestUtilities.h"
#include "dsc/Parallel.h"
#include "dsc/mesh/EdgeRemoval.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Repair.h"
#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc::test {
namespace {

TEST(MeshQualityPass, EdgeRemovalAcrossAFlatInterfaceKeepsBothRegions) {
  Complex c = buildLatticeComplex(unitBox(), 0.25, [](const Vec3& p) {
    return p.x() < 0.5 ? Label(1) : Label(0);  // the lattice plane x = 0.5
  });
  const auto volumes = labelVolumes(c);
  long removed = 0;
  for (Index a = 0; a < c.vertexCapacity(); ++a) {
    if (!c.isAlive(Vertex(a)) || !c.isInterface(Vertex(a))) continue;
    std::vector<Vertex> nbrs;
    c.adjacentVertices(Vertex(a), nbrs);
    for (Vertex b : nbrs) {
      if (!c.isInterface(b) || c.interfaceFaceCountAroundEdge(Vertex(a), b) != 2) continue;
      EdgeRemovalParameters p;
      p.minImprovement = -1.0;  // the mechanics: any valid result
      if (removeEdge(c, Vertex(a), b, p)) {
        ++removed;
        ASSERT_TRUE(isValid(c));
        break;
      }
    }
  }
  EXPECT_GT(removed, 0);
  const auto after = labelVolumes(c);
  EXPECT_NEAR(after[0], volumes[0], 1e-12);
  EXPECT_NEAR(after[1], volumes[1], 1e-12);
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (c.isAlive(Vertex(v)) && c.isInterface(Vertex(v))) {
      EXPECT_NEAR(c.position(Vertex(v)).x(), 0.5, 1e-12);
    }
  // A bent interface is refused.
  EdgeRemovalParameters strict;
  strict.flatInterfaceCosine = 0.0;
  for (Index a = 0; a < c.vertexCapacity(); ++a) {
    if (!c.isAlive(Vertex(a)) || !c.isInterface(Vertex(a))) continue;
    std::vector<Vertex> nbrs;
    c.adjacentVertices(Vertex(a), nbrs);
    for (Vertex b : nbrs)
      if (c.isInterface(b)) {
        EXPECT_LT(edgeRemovalQuality(c, Vertex(a), b, strict), 0.0);
      }
  }
}

// A ball grown and jiggled by deform: it leaves poor tetrahedra around its interface.
Complex jiggledBall() {
  const Vec3 centre(0.5, 0.5, 0.5);
  Complex c = makeComplex(1.0 / 16, [&](const Vec3& p) { return (p - centre).norm() < 0.25; });
  for (int k = 0; k < 6; ++k) {
    Destinations d(c);
    const double r = 0.25 + 0.02 * k;
    for (Index v = 0; v < c.vertexCapacity(); ++v)
      if (c.isAlive(Vertex(v)) && c.isInterface(Vertex(v))) {
        const Vec3 off = c.position(Vertex(v)) - centre;
        d.set(Vertex(v), centre + (r + 0.01 * std::sin(37.0 * off.x())) * off.normalized());
      }
    deform(c, d);
  }
  return c;
}

TEST(MeshQualityPass, ImprovesTheWorstElementsAndKeepsTheSegmentation) {
  Complex c = jiggledBall();
  ASSERT_TRUE(isValid(c));
  const VoxelGrid grid{{40, 40, 40}, {1.0 / 40, 1.0 / 40, 1.0 / 40}};
  // The grid's box is [-s/2, (n - 1/2) s]: shift the complex's frame by s/2 for labelling.
  auto voxelLabels = [&](const Complex& m) {
    Complex shifted = m;
    for (Index v = 0; v < shifted.vertexCapacity(); ++v)
      if (shifted.isAlive(Vertex(v)))
        shifted.setPosition(Vertex(v), shifted.position(Vertex(v)) - Vec3::Constant(0.5 / 40));
    VoxelLabelling out;
    labelVoxels(shifted, grid, out);
    return out.labels;
  };
  const auto before = voxelLabels(c);
  const auto volumes = labelVolumes(c);
  const QualityStats q0 = qualityStats(c);
  improveQuality(c);
  ASSERT_TRUE(isValid(c));
  const QualityStats q1 = qualityStats(c);
  EXPECT_GE(q1.minQuality, q0.minQuality);
  EXPECT_GE(q1.minDihedral, q0.minDihedral - 1e-9);
  const auto after = voxelLabels(c);
  long differ = 0;
  for (std::size_t k = 0; k < before.size(); ++k) differ += before[k] != after[k];
  EXPECT_LT(static_cast<double>(differ) / before.size(), 0.001);
  const auto v1 = labelVolumes(c);
  for (std::size_t k = 0; k < volumes.size(); ++k) EXPECT_NEAR(v1[k], volumes[k], 0.005 * volumes[k]);
}

// The pass in blocks of 3 L (about 5 per axis, so that most vertices are some block's):
// valid, no worse than before, the labels' volumes kept, and bit-identical on 1, 2 and 4
// threads.
TEST(MeshQualityPass, InBlocksOnSeveralThreadsIsValidAndIdentical) {
  const Complex start = jiggledBall();
  const auto volumes = labelVolumes(start);
  const QualityStats q0 = qualityStats(start);
  auto run = [&](int threads) {
    Complex c = start;
    withThreads(threads, [&] { improveQuality(c, 3, 3.0); });
    return c;
  };
  const Complex one = run(1);
  ASSERT_TRUE(isValid(one));
  const QualityStats q1 = qualityStats(one);
  EXPECT_GE(q1.minQuality, q0.minQuality);
  EXPECT_GT(q1.meanQuality, q0.meanQuality);
  const auto v1 = labelVolumes(one);
  for (std::size_t k = 0; k < volumes.size(); ++k) EXPECT_NEAR(v1[k], volumes[k], 0.005 * volumes[k]);
  for (int threads : {2, 4}) {
    const Complex many = run(threads);
    ASSERT_TRUE(isValid(many)) << threads << " threads";
    ASSERT_EQ(one.tetCapacity(), many.tetCapacity()) << threads << " threads";
    ASSERT_EQ(one.vertexCapacity(), many.vertexCapacity()) << threads << " threads";
    for (Index v = 0; v < one.vertexCapacity(); ++v) {
      ASSERT_EQ(one.isAlive(Vertex(v)), many.isAlive(Vertex(v))) << threads << " threads";
      if (!one.isAlive(Vertex(v))) continue;
      ASSERT_EQ(one.position(Vertex(v)), many.position(Vertex(v))) << threads << " threads";
    }
    for (Index t = 0; t < one.tetCapacity(); ++t) {
      ASSERT_EQ(one.isAlive(Tet(t)), many.isAlive(Tet(t))) << threads << " threads";
      if (!one.isAlive(Tet(t))) continue;
      ASSERT_EQ(one.tetVertices(Tet(t)), many.tetVertices(Tet(t))) << threads << " threads";
      ASSERT_EQ(one.label(Tet(t)), many.label(Tet(t))) << threads << " threads";
    }
  }
}

}  // namespace

// The pass calls alive within and after each of its repairs; a false ends it after the
// repair with a valid complex, and a pass told to go on ends as the one without a callback.
TEST(MeshQualityPass, CallsAliveAndStopsWhenTold) {
  const Complex start = jiggledBall();
  Complex plain = start, told = start, stopped = start;
  improveQuality(plain, 3, 3.0);
  int calls = 0;
  improveQuality(told, 3, 3.0, [&] { return ++calls > 0; });
  EXPECT_GE(calls, 2);
  EXPECT_EQ(told.tetCount(), plain.tetCount());
  for (Index v = 0; v < plain.vertexCapacity(); ++v) {
    if (plain.isAlive(Vertex(v))) {
      ASSERT_EQ(told.position(Vertex(v)), plain.position(Vertex(v)));
    }
  }
  int stops = 0;
  improveQuality(stopped, 3, 3.0, [&] { return ++stops < 0; });
  EXPECT_GE(stops, 1);
  EXPECT_LT(stops, calls) << "ended after its first repair";
  ASSERT_TRUE(isValid(stopped));
}

}  // namespace dsc::test
