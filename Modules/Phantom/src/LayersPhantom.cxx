#include "dsc/phantom/LayersPhantom.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dsc {

namespace {

constexpr double kLayerAt[4] = {-0.31, -0.125, 0.0625, 0.25};  // times the smallest side

Point3 normalised(const Point3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

Phantom makeLayersPhantom(const PhantomParameters& p) {
  validate(p);
  const double voxel = std::min({p.spacing[0], p.spacing[1], p.spacing[2]});
  const int side = std::min({p.size[0], p.size[1], p.size[2]});
  // The phantom's local frame: x, y in the layers' plane, z along their normal, all in the
  // frame of the image's axes (mm); the origin at the box centre.
  const Point3 n = normalised(Point3{1.0, 0.3, 0.2});
  const Point3 u = normalised(cross(Point3{0.0, 0.0, 1.0}, n));
  const Point3 v = cross(n, u);
  const Point3 local[3] = {u, v, n};
  const auto& d = p.direction;  // row-major, columns = the image's axes
  std::array<double, 9> direction{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      direction[static_cast<std::size_t>(3 * r + c)] =
          d[static_cast<std::size_t>(3 * r)] * local[c][0] + d[static_cast<std::size_t>(3 * r + 1)] * local[c][1] +
          d[static_cast<std::size_t>(3 * r + 2)] * local[c][2];
  Point3 centre{};
  for (int r = 0; r < 3; ++r) {
    centre[r] = p.origin[static_cast<std::size_t>(r)];
    for (int a = 0; a < 3; ++a)
      centre[r] += d[static_cast<std::size_t>(3 * r + a)] * 0.5 * (p.size[static_cast<std::size_t>(a)] - 1) *
                   p.spacing[static_cast<std::size_t>(a)];
  }
  Phantom phantom(centre, direction, 3);
  // Each plane paints everything beyond it (a half-space as a box far larger than the
  // image): 0 | layer | 2 | layer | 0 | layer | 2 | layer | 0.
  const double far = 8.0 * std::max({p.size[0] * p.spacing[0], p.size[1] * p.spacing[1], p.size[2] * p.spacing[2]});
  auto beyond = [&](double z, int phase) {
    phantom.addShape(Cuboid{Point3{0.0, 0.0, 0.5 * (z + far)}, Point3{far, far, 0.5 * (far - z)}}, phase);
  };
  for (int k = 0; k < 4; ++k) {
    const double start = kLayerAt[k] * side * voxel;
    beyond(start, 1);
    beyond(start + kLayerThickness[k] * voxel, k % 2 == 0 ? 2 : 0);
  }
  return phantom;
}

}  // namespace dsc
