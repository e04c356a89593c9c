// Analytic solids the phantoms are made of, with exact signed distance functions.
// Coordinates are millimetres in the phantom's local frame (see Phantom.h).
#pragma once

#include <array>
#include <string>
#include <variant>

namespace dsc {

using Point3 = std::array<double, 3>;

struct Ball {
  Point3 centre{0, 0, 0};
  double radius = 1.0;
};

// Axis-aligned (in the local frame) box; a thin box is a slab.
struct Cuboid {
  Point3 centre{0, 0, 0};
  Point3 halfSize{1, 1, 1};
};

// Ring torus: tube of radius minorRadius around a circle of radius majorRadius
// (majorRadius > minorRadius) centred at `centre`, in the plane normal to the unit `axis`.
struct Torus {
  Point3 centre{0, 0, 0};
  Point3 axis{0, 0, 1};
  double majorRadius = 2.0;
  double minorRadius = 1.0;
};

using Shape = std::variant<Ball, Cuboid, Torus>;

// Exact Euclidean signed distance to the shape's surface: negative inside, 0 on it.
double signedDistance(const Shape& shape, const Point3& p);

// An axis-aligned box (local frame) that contains the shape; loose for a tilted torus.
struct ShapeBounds {
  Point3 lo{0, 0, 0}, hi{0, 0, 0};
};
ShapeBounds shapeBounds(const Shape& shape);

// Exact volume in mm^3 (4/3 pi r^3, 8 hx hy hz, 2 pi^2 R r^2).
double shapeVolume(const Shape& shape);

// One line, e.g. "ball centre (30,50,42) radius 14".
std::string describe(const Shape& shape);

}  // namespace dsc
