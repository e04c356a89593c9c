#include "dsc/phantom/Shapes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dsc {
namespace {

constexpr double kPi = 3.14159265358979323846;

double norm(const Point3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double distance(const Ball& b, const Point3& p) {
  return norm({p[0] - b.centre[0], p[1] - b.centre[1], p[2] - b.centre[2]}) - b.radius;
}

double distance(const Cuboid& b, const Point3& p) {
  Point3 q{};
  Point3 outside{};
  for (int a = 0; a < 3; ++a) {
    q[a] = std::abs(p[a] - b.centre[a]) - b.halfSize[a];
    outside[a] = std::max(q[a], 0.0);
  }
  const double inside = std::min(std::max({q[0], q[1], q[2]}), 0.0);
  return norm(outside) + inside;
}

double distance(const Torus& t, const Point3& p) {
  const Point3 q{p[0] - t.centre[0], p[1] - t.centre[1], p[2] - t.centre[2]};
  const double h = q[0] * t.axis[0] + q[1] * t.axis[1] + q[2] * t.axis[2];
  const double radial = norm({q[0] - h * t.axis[0], q[1] - h * t.axis[1], q[2] - h * t.axis[2]});
  return std::hypot(radial - t.majorRadius, h) - t.minorRadius;
}

std::ostream& operator<<(std::ostream& os, const Point3& p) {
  return os << "(" << p[0] << "," << p[1] << "," << p[2] << ")";
}

}  // namespace

double signedDistance(const Shape& shape, const Point3& p) {
  return std::visit([&p](const auto& s) { return distance(s, p); }, shape);
}

ShapeBounds shapeBounds(const Shape& shape) {
  struct Visitor {
    ShapeBounds around(const Point3& c, const Point3& half) const {
      return {{c[0] - half[0], c[1] - half[1], c[2] - half[2]}, {c[0] + half[0], c[1] + half[1], c[2] + half[2]}};
    }
    ShapeBounds operator()(const Ball& b) const { return around(b.centre, {b.radius, b.radius, b.radius}); }
    ShapeBounds operator()(const Cuboid& b) const { return around(b.centre, b.halfSize); }
    ShapeBounds operator()(const Torus& t) const {
      const double r = t.majorRadius + t.minorRadius;
      return around(t.centre, {r, r, r});
    }
  };
  return std::visit(Visitor{}, shape);
}

double shapeVolume(const Shape& shape) {
  struct Visitor {
    double operator()(const Ball& b) const { return 4.0 / 3.0 * kPi * b.radius * b.radius * b.radius; }
    double operator()(const Cuboid& b) const { return 8.0 * b.halfSize[0] * b.halfSize[1] * b.halfSize[2]; }
    double operator()(const Torus& t) const {
      return 2.0 * kPi * kPi * t.majorRadius * t.minorRadius * t.minorRadius;
    }
  };
  return std::visit(Visitor{}, shape);
}

std::string describe(const Shape& shape) {
  std::ostringstream os;
  struct Visitor {
    std::ostringstream& os;
    void operator()(const Ball& b) const { os << "ball centre " << b.centre << " radius " << b.radius; }
    void operator()(const Cuboid& b) const { os << "box centre " << b.centre << " half size " << b.halfSize; }
    void operator()(const Torus& t) const {
      os << "torus centre " << t.centre << " axis " << t.axis << " radii " << t.majorRadius << ","
         << t.minorRadius;
    }
  };
  std::visit(Visitor{os}, shape);
  return os.str();
}

}  // namespace dsc
