#include "dsc/mesh/Smoothing.h"

#include "dsc/mesh/StarQuality.h"

#include <algorithm>

namespace dsc {

namespace {

// Moves v by the largest of step, step/2, step/4, step/8 that raises the worst quality
// of its star above its current worst. Returns true if it moved.
bool moveIfBetter(Complex& c, const std::vector<Tet>& star, Vertex v, const Vec3& step) {
  const Vec3 p0 = c.position(v);
  const double before = worstStarQualityAt(c, star, v, p0);
  for (double f = 1.0; f > 0.1; f *= 0.5) {
    const Vec3 at = p0 + f * step;
    if (worstStarQualityAt(c, star, v, at) > before) {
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
  // Interface neighbours and the interface normal, from the interface faces around v.
  Vec3 normal = Vec3::Zero(), centroid = Vec3::Zero(), curvature = Vec3::Zero();
  double area = 0.0;
  int count = 0;
  for (Tet t : star)
    for (int i = 0; i < 4; ++i) {
      if (c.tetVertex(t, i) == v || !c.isInterfaceFace(t, i)) continue;
      if (c.label(t) > c.label(c.neighbour(t, i))) continue;  // each face once
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      // The face with v first, orientation kept: its area gradient at v.
      int k0 = 0;
      while (tv[f[k0]] != v.idx()) ++k0;
      const Vec3& q1 = c.position(Vertex(tv[f[(k0 + 1) % 3]]));
      const Vec3& q2 = c.position(Vertex(tv[f[(k0 + 2) % 3]]));
      const Vec3 an = triangleAreaNormal(c.position(v), q1, q2);
      normal += an;
      const double alen = an.norm();
      if (alen > 0.0) {
        curvature += 0.5 * (an / alen).cross(q2 - q1);
        area += alen / 6.0;
      }
      for (int k = 0; k < 3; ++k)
        if (tv[f[k]] != v.idx()) {
          centroid += c.position(Vertex(tv[f[k]]));
          ++count;
        }
    }
  const double nn = normal.norm();
  if (count == 0 || nn <= 0.0) return false;
  normal /= nn;
  const Vec3 p0 = c.position(v);
  Vec3 step = centroid / count - p0;  // each neighbour counted twice: the mean is right
  step -= step.dot(normal) * normal;
  // Sliding by d moves the interface off its surface by about H d^2 / 2 (H the mean
  // curvature, |area gradient| / 2 lumped area): keep that below 1 % of L.
  double cap = maxStep * c.edgeLength();
  const double h = curvature.norm() / (2.0 * area);
  if (h > 0.0) cap = std::min(cap, std::sqrt(0.02 * c.edgeLength() / h));
  const double len = step.norm();
  if (len < 1e-12 * c.edgeLength()) return false;
  if (len > cap) step *= cap / len;
  return moveIfBetter(c, star, v, step);
}

}  // namespace dsc
