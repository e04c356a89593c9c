// Interface fairing: noise on flat and curved sheets goes down, exact creases and
// junctions stay where they are, the complex stays valid, the labels are kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "MeshTestUtilities.h"
#include "dsc/Error.h"
#include "dsc/mesh/InterfaceFaces.h"
#include "dsc/mesh/InterfaceFairing.h"
#include "dsc/mesh/Measures.h"

namespace dsc::test {
namespace {

// Moves every sheet vertex (interface, not junction, not box) along its normal out of
// label 1 by a uniform random offset in [-amplitude, amplitude] (deterministic).
void jitterInterface(Complex& c, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  Destinations d(c);
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    const double u = static_cast<double>(rng()) / 4294967296.0;  // drawn for every index
    if (!c.isAlive(v) || !c.isInterface(v) || c.isJunction(v) || c.isBoxVertex(v)) continue;
    const Vec3 n = interfaceNormalOutOf(c, v, 1);
    d.set(v, c.position(v) + (2.0 * u - 1.0) * amplitude * n);
  }
  DeformParameters p;
  p.maxSubsteps = 20;
  deform(c, d, p);
}

// Mean of |phi| over the interface vertices.
double meanInterfaceDistance(const Complex& c, const std::function<double(const Vec3&)>& phi) {
  double sum = 0.0;
  long n = 0;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (!c.isAlive(v) || !c.isInterface(v)) continue;
    sum += std::abs(phi(c.position(v)));
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double boxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {  // signed, exact
  const Vec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const Vec3 q = (p - centre).cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(MeshFairing, NoisyPlaneGetsFlatter) {
  Complex c = makeComplex(1.0 / 16, [](const Vec3& p) { return p.z() > 0.5; });
  const double L = c.edgeLength();
  jitterInterface(c, 0.25 * L, 1);
  ASSERT_TRUE(isValid(c));
  auto phi = [](const Vec3& p) { return p.z() - 0.5; };
  const double before = meanInterfaceDistance(c, phi);
  ASSERT_GT(before, 0.05 * L);
  const auto volumes0 = labelVolumes(c);
  const InterfaceFairingStats s = fairInterface(c);
  ASSERT_TRUE(isValid(c));
  EXPECT_GT(s.movedVertices, 0);
  EXPECT_EQ(s.unfinished, 0);
  const double after = meanInterfaceDistance(c, phi);
  // One filtering pass removes a good part of white vertex noise.
  EXPECT_LT(after, 0.7 * before) << "before " << before << " after " << after;
  // The sheet is not pushed to one side: label 1 keeps its volume to a small fraction of
  // the jitter's volume scale (area 1 x amplitude).
  EXPECT_NEAR(labelVolumes(c)[1], volumes0[1], 0.02 * 0.25 * L);
}

TEST(MeshFairing, ExactCubeDoesNotMoveAndNoisyCubeKeepsItsEdges) {
  const Vec3 lo(0.25, 0.25, 0.25), hi(0.75, 0.75, 0.75);
  auto inCube = [&](const Vec3& p) { return (p.array() > lo.array()).all() && (p.array() < hi.array()).all(); };
  Complex exact = makeComplex(1.0 / 16, inCube);
  std::vector<Vec3> positions;
  for (Index v = 0; v < exact.vertexCapacity(); ++v) positions.push_back(exact.position(Vertex(v)));
  fairInterface(exact);
  ASSERT_TRUE(isValid(exact));
  double maxMove = 0.0;
  for (Index v = 0; v < exact.vertexCapacity(); ++v)
    maxMove = std::max(maxMove, (exact.position(Vertex(v)) - positions[static_cast<std::size_t>(v)]).norm());
  EXPECT_LT(maxMove, 1e-3 * exact.edgeLength()) << "flat faces and 90 degree creases are already fair";

  Complex noisy = makeComplex(1.0 / 16, inCube);
  jitterInterface(noisy, 0.2 * noisy.edgeLength(), 2);
  auto phi = [&](const Vec3& p) { return boxDistance(p, lo, hi); };
  const double before = meanInterfaceDistance(noisy, phi);
  fairInterface(noisy);
  ASSERT_TRUE(isValid(noisy));
  const double after = meanInterfaceDistance(noisy, phi);
  EXPECT_LT(after, 0.7 * before) << "before " << before << " after " << after;
  // Rounding the twelve edges would take volume: (1 - pi/4) r^2 per unit length.
  EXPECT_NEAR(labelVolumes(noisy)[1], 0.125, 0.01 * 0.125);
}

TEST(MeshFairing, NoisySphereGetsRounderWithoutShrinking) {
  const Vec3 centre(0.5, 0.5, 0.5);
  const double radius = 0.3;
  Complex c = makeComplex(1.0 / 20, [&](const Vec3& p) { return (p - centre).norm() < radius; });
  auto phi = [&](const Vec3& p) { return (p - centre).norm() - radius; };
  for (int k = 0; k < 4; ++k) stepTowards(c, phi, 0.5 * c.edgeLength());  // onto the sphere
  const double smooth = meanInterfaceDistance(c, phi);
  jitterInterface(c, 0.25 * c.edgeLength(), 3);
  const double before = meanInterfaceDistance(c, phi);
  const double volume0 = labelVolumes(c)[1];
  fairInterface(c);
  ASSERT_TRUE(isValid(c));
  const double after = meanInterfaceDistance(c, phi);
  EXPECT_LT(after, 0.75 * before) << "smooth " << smooth << " before " << before << " after " << after;
  // Shrinking by 0.05 L would take 4 pi r^2 * 0.05 L.
  EXPECT_NEAR(labelVolumes(c)[1], volume0, 4.0 * kPi * radius * radius * 0.05 * c.edgeLength());
}

TEST(MeshFairing, JunctionsTheirRingAndBoxVerticesStayLabelsAreKept) {
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 12, [](const Vec3& p) {
    if (p.x() < 0.5) return Label(0);
    return p.y() < 0.5 ? Label(1) : Label(2);
  });
  jitterInterface(c, 0.2 * c.edgeLength(), 4);
  ASSERT_TRUE(isValid(c));
  // What must not move: junction and box vertices on the interface, and every vertex of an
  // interface triangle that touches a junction vertex (the ring).
  std::vector<unsigned char> fixed(static_cast<std::size_t>(c.vertexCapacity()), 0);
  long sheet = 0;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (!c.isAlive(v) || !c.isInterface(v)) continue;
    fixed[static_cast<std::size_t>(vi)] = c.isJunction(v) || c.isBoxVertex(v);
    sheet += !fixed[static_cast<std::size_t>(vi)];
  }
  long ring = 0;
  forEachInterfaceFace(c, [&](Tet t, int i) {
    const auto& tv = c.tetVertices(t);
    const auto& f = kFaceVertex[i];
    bool touches = false;
    for (int k = 0; k < 3; ++k) touches |= c.isJunction(Vertex(tv[f[k]]));
    if (!touches) return;
    for (int k = 0; k < 3; ++k) {
      unsigned char& x = fixed[static_cast<std::size_t>(tv[f[k]])];
      ring += !x;
      x = 1;
    }
  });
  ASSERT_GT(ring, 0) << "the fixture has sheet vertices next to the junction line";
  std::vector<Vec3> before;
  for (Index v = 0; v < c.vertexCapacity(); ++v) before.push_back(c.position(Vertex(v)));
  std::vector<Label> labels;
  for (Index t = 0; t < c.tetCapacity(); ++t) labels.push_back(c.isAlive(Tet(t)) ? c.label(Tet(t)) : Label(255));
  const double junction0 = junctionLength(c);
  const InterfaceFairingStats s = fairInterface(c);
  ASSERT_TRUE(isValid(c));
  EXPECT_GT(s.movedVertices, 0);
  EXPECT_LT(s.movedVertices, sheet) << "the ring is not among the moved";
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    if (!fixed[static_cast<std::size_t>(v)]) continue;
    EXPECT_EQ(c.position(Vertex(v)), before[static_cast<std::size_t>(v)]) << "vertex " << v;
  }
  // Fairing moves vertices only; with nothing to repair no tetrahedron changes label.
  ASSERT_EQ(s.unfinished, 0);
  ASSERT_EQ(c.tetCapacity(), static_cast<Index>(labels.size()));
  std::vector<Label> labelsAfter;
  for (Index t = 0; t < c.tetCapacity(); ++t) labelsAfter.push_back(c.isAlive(Tet(t)) ? c.label(Tet(t)) : Label(255));
  EXPECT_EQ(labelsAfter, labels);
  EXPECT_NEAR(junctionLength(c), junction0, 1e-12);
  EXPECT_EQ(labelVolumes(c).size(), 3u);
}

TEST(MeshFairing, RejectsBadParameters) {
  Complex c = makeComplex(1.0 / 6, [](const Vec3& p) { return p.z() > 0.5; });
  for (auto bad : {+[](InterfaceFairingParameters& p) { p.normalRange = 0.0; },
                   +[](InterfaceFairingParameters& p) { p.spatialScale = -1.0; },
                   +[](InterfaceFairingParameters& p) { p.normalIterations = -1; },
                   +[](InterfaceFairingParameters& p) { p.maxDisplacement = -0.1; },
                   +[](InterfaceFairingParameters& p) { p.minQuality = 1.0; },
                   +[](InterfaceFairingParameters& p) { p.normalRange = std::nan(""); }}) {
    InterfaceFairingParameters p;
    bad(p);
    EXPECT_THROW(fairInterface(c, p), ParameterError);
  }
  EXPECT_TRUE(isValid(c));
}

// The fairing's own quality floor: with it, no tetrahedron ends below the floor that was
// not already below it; without it (floor 0) the same moves go lower.
TEST(MeshFairing, KeepsItsQualityFloor) {
  auto worstAfter = [](double floor, double& worstBefore) {
    Complex c = makeComplex(1.0 / 14, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
    jitterInterface(c, 0.3 * c.edgeLength(), 9);
    auto worst = [&] {
      double q = 1.0;
      for (Index t = 0; t < c.tetCapacity(); ++t)
        if (c.isAlive(Tet(t))) q = std::min(q, c.quality(Tet(t)));
      return q;
    };
    worstBefore = worst();
    InterfaceFairingParameters p;
    p.minQuality = floor;
    fairInterface(c, p);
    EXPECT_TRUE(isValid(c));
    return worst();
  };
  double before = 0.0;
  const double floor = 0.35;
  const double without = worstAfter(0.0, before);
  ASSERT_LT(without, std::min(before, floor)) << "the test needs moves that go below the floor";
  EXPECT_GE(worstAfter(floor, before), std::min(before, floor));
}

TEST(MeshFairing, Deterministic) {
  auto run = [] {
    Complex c = makeComplex(1.0 / 14, [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0.5)).norm() < 0.3; });
    jitterInterface(c, 0.25 * c.edgeLength(), 5);
    fairInterface(c);
    std::vector<Vec3> out;
    for (Index v = 0; v < c.vertexCapacity(); ++v) out.push_back(c.position(Vertex(v)));
    return out;
  };
  EXPECT_EQ(run(), run());
}

TEST(MeshFairing, NoInterfaceIsANoOp) {
  Complex c = makeComplex(1.0 / 6, [](const Vec3&) { return false; });
  const InterfaceFairingStats s = fairInterface(c);
  EXPECT_EQ(s.triangles, 0);
  EXPECT_EQ(s.movedVertices, 0);
  EXPECT_TRUE(isValid(c));
}

}  // namespace
}  // namespace dsc::test
