#include "dsc/mesh/Smoothing.h"

#include "dsc/mesh/InterfaceFan.h"
#include "dsc/mesh/StarQuality.h"

#include <algorithm>

namespace dsc {

namespace {

// Moves v by the largest of step, step/2, step/4, step/8 that raises the worst quality
// of its star above its current worst. Returns true if it moved.
bool moveIfBetter(Complex& c, const std::vector<Tet>& star, Vertex v, const Vec3& step) {
  const Vec3 p0 = c.position(v);
  // The worst tetrahedron first: a try that fails mostly fails there, and the test
  // stops at the first failure (the minimum does not depend on the order).
  static thread_local std::vector<Tet> ordered;
  ordered = star;
  double before = 1.0;
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    const double q = c.quality(ordered[k]);
    if (q < before) {
      before = q;
      std::swap(ordered[0], ordered[k]);
    }
  }
  for (double f = 1.0; f > 0.1; f *= 0.5) {
    const Vec3 at = p0 + f * step;
    if (worstStarQualityAt(c, ordered, v, at, before) > before) {
      c.setPosition(v, at);
      return true;
    }
  }
  return false;
}

}  // namespace

bool smoothVertex(Complex& c, Vertex v) {
  if (c.isInterface(v)) return false;
  const std::uint8_t fixed = fixedAxes(c.boxMask(v));
  if (fixed == 7) return false;  // a corner
  static thread_local std::vector<Vertex> nbrs;
  static thread_local std::vector<Tet> star;
  c.starAndNeighbours(v, star, nbrs);
  if (nbrs.empty()) return false;
  Vec3 centroid = Vec3::Zero();
  for (Vertex w : nbrs) centroid += c.position(w);
  centroid /= static_cast<double>(nbrs.size());
  const Vec3 p0 = c.position(v);
  Vec3 step = centroid - p0;
  for (int a = 0; a < 3; ++a)
    if (fixed & (1 << a)) step[a] = 0.0;
  if (step.squaredNorm() < 1e-24 * c.edgeLength() * c.edgeLength()) return false;
  return moveIfBetter(c, star, v, step);
}

bool smoothInterfaceVertexTangentially(Complex& c, Vertex v, double maxStep) {
  if (!c.isInterface(v) || c.isJunction(v) || c.isBoxVertex(v)) return false;
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  const InterfaceFan fan = interfaceFan(c, v, star);
  Vec3 normal = fan.areaNormal;
  const int count = fan.neighbourCount;
  const double nn = normal.norm();
  if (count == 0 || nn <= 0.0) return false;
  normal /= nn;
  const Vec3 p0 = c.position(v);
  Vec3 step = fan.neighbourSum / count - p0;  // each neighbour counted twice: the mean is right
  step -= step.dot(normal) * normal;
  // Sliding by d moves the interface off its surface by about H d^2 / 2 (H the mean
  // curvature, |area gradient| / 2 lumped area): keep that below 1 % of L.
  double cap = maxStep * c.edgeLength();
  const double h = fan.areaGradient.norm() / (2.0 * fan.lumpedArea);
  if (h > 0.0) cap = std::min(cap, std::sqrt(0.02 * c.edgeLength() / h));
  const double len = step.norm();
  if (len < 1e-12 * c.edgeLength()) return false;
  if (len > cap) step *= cap / len;
  return moveIfBetter(c, star, v, step);
}

}  // namespace dsc
