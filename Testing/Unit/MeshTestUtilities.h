// Fixtures for the engine tests, built in code: lattices over the unit box with shapes
// labelled in, and drivers that move the interface towards an implicit target shape.
#pragma once

#include <gtest/gtest.h>

#include <functional>

#include "dsc/mesh/Complex.h"
#include "dsc/mesh/Deform.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/mesh/Validator.h"

namespace dsc::test {

inline Box unitBox() { return Box{Vec3::Zero(), Vec3::Ones()}; }

// A unit-box lattice with label 1 where inside(p) holds, 0 elsewhere.
inline Complex makeComplex(double edgeLength, const std::function<bool(const Vec3&)>& inside) {
  return buildLatticeComplex(unitBox(), edgeLength,
                             [&](const Vec3& p) { return inside(p) ? Label(1) : Label(0); });
}

inline ::testing::AssertionResult isValid(const Complex& c) {
  const ValidationReport r = validateComplex(c);
  if (r.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.violationCount << " violations:\n" << r.summary();
}

// Area-weighted normal of the interface at v, pointing out of `inside`'s region.
inline Vec3 interfaceNormalOutOf(const Complex& c, Vertex v, Label inside) {
  std::vector<Tet> star;
  c.star(v, star);
  Vec3 n = Vec3::Zero();
  for (Tet t : star) {
    if (c.label(t) != inside) continue;
    for (int i = 0; i < 4; ++i) {
      if (c.tetVertex(t, i) == v || !c.isInterfaceFace(t, i)) continue;
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      n += triangleAreaNormal(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                              c.position(Vertex(tv[f[2]])));
    }
  }
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

// One deform call moving each interface vertex of `inside` along its normal towards the
// zero set of phi (negative inside the target), by at most `step`. Returns the stats.
inline DeformStats stepTowards(Complex& c, const std::function<double(const Vec3&)>& phi,
                               double step, Label inside = 1) {
  Destinations d(c);
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (!c.isAlive(v) || !c.isInterface(v)) continue;
    const Vec3 n = interfaceNormalOutOf(c, v, inside);
    if (n.isZero()) continue;
    const double f = phi(c.position(v));
    const double move = std::clamp(-f, -step, step);
    d.set(v, c.position(v) + move * n);
  }
  return deform(c, d);
}

}  // namespace dsc::test
