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

// A bright ball (0.8) in a dark box (0.2), with noise.
FloatVolume ballImage() {
  FloatVolume v;
  v.geometry.size = {20, 20, 20};
  v.voxels.resize(v.geometry.voxelCount());
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i)
        v.voxels[v.linearIndex(i, j, k)] = std::hypot(i - 9.5, j - 9.5, k - 9.5) < 6.0 ? 0.8f : 0.2f;
  addGaussianNoise(v, 0.01, 3);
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

TEST(Relabelling, SweepsAsDefinedAndLeavesTheFlagsOfTheNewLabels) {
  DataTerm data = DataTerm::intensity(ImageField(ballImage()), 2);
  data.setMeans({0.2, 0.8});
  // A ball too large: as its outer tetrahedra go dark, vertices further in join the
  // interface and tetrahedra later in the sweep become candidates.
  Complex c = buildLatticeComplex(data.grid().box(), 2.0, [](const Vec3& x) {
    return Label((x - Vec3(10, 10, 10)).norm() < 9.0 ? 1 : 0);
  });
  Complex expected = c;
  RelabelParameters p;
  p.alpha = 0.1;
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

}  // namespace
}  // namespace dsc
