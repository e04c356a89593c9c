// The relabelling sweep: each tetrahedron near the interface takes the label of lowest
// data plus area energy, in index order, every decision seeing the labels and the
// interface as the earlier ones left them; afterwards the vertex flags are those of the
// new labels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "MeshTestUtilities.h"
#include "dsc/mesh/FaceMatching.h"
#include "dsc/mesh/Geometry.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/phantom/GaussianNoise.h"
#include "dsc/segmentation/Relabelling.h"

namespace dsc {
namespace {

// A bright ball (0.8) in a dark box (0.2) of n^3 voxels, with noise of this variance.
FloatVolume ballImage(int n, double variance) {
  FloatVolume v;
  v.geometry.size = {n, n, n};
  v.voxels.resize(v.geometry.voxelCount());
  const double centre = 0.5 * (n - 1), radius = 0.3 * n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v.voxels[v.linearIndex(i, j, k)] = std::hypot(i - centre, j - centre, k - centre) < radius ? 0.8f : 0.2f;
  addGaussianNoise(v, variance, 3);
  return v;
}

// The sweep by its definition, flags updated at every change.
void relabelByDefinition(Complex& c, const DataTerm& data, double alpha) {
  std::vector<Vec3> pts;
  std::vector<double> k(2);
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    bool near = false;
    for (Index v : c.tetVertices(t)) near = near || c.isInterface(Vertex(v));
    if (!near) continue;
    tetSamplePoints(c, t, data.grid().voxelVolume(), pts);
    double cost[2] = {0.0, 0.0};
    for (const Vec3& x : pts) {
      data.costs(x, k.data());
      cost[0] += k[0];
      cost[1] += k[1];
    }
    for (double& e : cost) e *= c.volume(t) / data.grid().voxelVolume() / static_cast<double>(pts.size());
    for (int i = 0; i < 4; ++i) {
      const Tet n = c.neighbour(t, i);
      if (!n.isValid()) continue;
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      const double a = triangleArea(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                                    c.position(Vertex(tv[f[2]])));
      for (int l = 0; l < 2; ++l)
        if (c.label(n) != l) cost[l] += alpha * a;
    }
    int best = c.label(t);
    for (int l = 0; l < 2; ++l)
      if (cost[l] < cost[best] - 1e-12) best = l;
    c.setLabel(t, static_cast<Label>(best));
  }
}

// relabelTets against the definition on a ball's lattice of edge `edge`, the lattice's
// ball too large by `grow` voxel lengths: as its outer tetrahedra go dark, vertices
// further in join the interface and tetrahedra later in the sweep become candidates.
// The image's noise has this variance, the area this weight.
void expectSweepAsDefined(int n, double edge, double grow, double variance = 0.01, double alpha = 0.1) {
  DataTerm data = DataTerm::intensity(ImageField(ballImage(n, variance)), 2);
  data.setMeans({0.2, 0.8});
  const Vec3 centre = Vec3::Constant(0.5 * n);
  const double radius = 0.3 * n + grow;
  Complex c = buildLatticeComplex(data.grid().box(), edge, [&](const Vec3& x) {
    return Label((x - centre).norm() < radius ? 1 : 0);
  });
  Complex expected = c;
  RelabelParameters p;
  p.alpha = alpha;
  const long changed = relabelTets(c, data, p);
  relabelByDefinition(expected, data, p.alpha);
  EXPECT_GT(changed, 100);
  long differing = 0;
  for (Index t = 0; t < c.tetCapacity(); ++t) differing += c.label(Tet(t)) != expected.label(Tet(t));
  EXPECT_EQ(differing, 0);
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    ASSERT_EQ(c.isInterface(Vertex(v)), expected.isInterface(Vertex(v))) << v;
    ASSERT_EQ(c.isJunction(Vertex(v)), expected.isJunction(Vertex(v))) << v;
  }
  EXPECT_TRUE(test::isValid(c));
}

TEST(Relabelling, SweepsAsDefinedAndLeavesTheFlagsOfTheNewLabels) { expectSweepAsDefined(20, 2.0, 3.0); }

// The sweep precomputes its costs a range of tetrahedra at a time: on a mesh of several
// ranges (384,000 tetrahedra) it still decides as one sweep in index order.
TEST(Relabelling, AMeshOfManyRangesSweepsAsOne) { expectSweepAsDefined(64, 1.6, 2.0); }

// Strong noise and a weak area term: the labels flip back and forth within a vertex's
// star during one sweep, and each later decision sees the interface they left.
TEST(Relabelling, FlipsWithinOneStarAreSeenByTheLaterDecisions) { expectSweepAsDefined(24, 1.2, 2.0, 0.3, 0.01); }

}  // namespace
}  // namespace dsc
