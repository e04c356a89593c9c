#include "dsc/mesh/Geometry.h"

#include <algorithm>

namespace dsc {

std::array<double, 6> tetDihedralAngles(const Vec3& a, const Vec3& b, const Vec3& c,
                                        const Vec3& d) {
  const Vec3* p[4] = {&a, &b, &c, &d};
  std::array<double, 6> out{};
  for (int e = 0; e < 6; ++e) {
    const Vec3& pi = *p[kTetEdgeCorners[e][0]];
    const Vec3 edge = *p[kTetEdgeCorners[e][1]] - pi;
    // The normals of the two faces at the edge, both taken perpendicular to it, enclose
    // the interior angle between the half-planes towards the two other vertices.
    const Vec3 n1 = edge.cross(*p[kTetEdgeCorners[e][2]] - pi);
    const Vec3 n2 = edge.cross(*p[kTetEdgeCorners[e][3]] - pi);
    const double den = n1.norm() * n2.norm();
    const double cs = den > 0.0 ? std::clamp(n1.dot(n2) / den, -1.0, 1.0) : 1.0;
    out[e] = std::acos(cs);
  }
  return out;
}

double triangleMinAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3* p[3] = {&a, &b, &c};
  double best = kPi;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = *p[(i + 1) % 3] - *p[i];
    const Vec3 w = *p[(i + 2) % 3] - *p[i];
    const double den = u.norm() * w.norm();
    if (den <= 0.0) return 0.0;
    best = std::min(best, std::acos(std::clamp(u.dot(w) / den, -1.0, 1.0)));
  }
  return best;
}

}  // namespace dsc
