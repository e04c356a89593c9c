// Geometric measures of points, triangles and tetrahedra. Free functions, no state.
// Orientation convention: a tetrahedron (p0, p1, p2, p3) is positive when
// det[p1 - p0, p2 - p0, p3 - p0] > 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace dsc {

using Vec3 = Eigen::Vector3d;
inline constexpr double kPi = 3.14159265358979323846;

// Six times the signed volume of (a, b, c, d).
inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a));
}

inline double tetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3d(a, b, c, d) / 6.0;
}

// Volume-length ratio 6*sqrt(2)*V / l_rms^3: 1 for the regular tetrahedron, 0 when flat,
// negative when inverted. Scale-invariant.
inline double tetQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double l2 = ((a - b).squaredNorm() + (a - c).squaredNorm() + (a - d).squaredNorm() +
                     (b - c).squaredNorm() + (b - d).squaredNorm() + (c - d).squaredNorm()) /
                    6.0;
  if (l2 <= 0.0) return 0.0;
  return 6.0 * std::sqrt(2.0) * tetVolume(a, b, c, d) / (l2 * std::sqrt(l2));
}

// The six edges of a tetrahedron in the order of tetDihedralAngles: corners (i, j) of
// the edge, then the other two (k, l); the edge's two faces are those opposite k and l.
inline constexpr int kTetEdgeCorners[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                              {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

// The six dihedral angles (radians) of a tetrahedron, at edges 01, 02, 03, 12, 13, 23.
std::array<double, 6> tetDihedralAngles(const Vec3& a, const Vec3& b, const Vec3& c,
                                        const Vec3& d);

// Area-weighted normal (length = 2 * area) of triangle (a, b, c), right-hand rule.
inline Vec3 triangleAreaNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}

inline double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * triangleAreaNormal(a, b, c).norm();
}

// Smallest interior angle (radians) of a triangle; 0 for a degenerate one.
double triangleMinAngle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace dsc
