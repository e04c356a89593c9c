#include "dsc/phantom/Phantom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dsc/Error.h"
#include "dsc/image/Volume.h"

namespace dsc {

Phantom::Phantom(const Point3& origin, const std::array<double, 9>& direction, int phaseCount)
    : origin_(origin), direction_(direction), phaseCount_(phaseCount) {
  if (phaseCount < 2 || phaseCount > 255) {
    throw ParameterError("a phantom needs 2..255 phases, got " + std::to_string(phaseCount));
  }
  if (!isOrthonormal(direction, 1e-6))  // within rounding
    throw ParameterError("the direction matrix must be orthonormal (a rotation or reflection)");
}

void Phantom::addShape(const Shape& shape, int phase) {
  if (phase < 0 || phase >= phaseCount_) {
    throw ParameterError("shape phase " + std::to_string(phase) + " outside 0.." + std::to_string(phaseCount_ - 1));
  }
  shapes_.push_back({shape, phase});
}

Point3 Phantom::toLocal(const Point3& world) const {
  const Point3 d{world[0] - origin_[0], world[1] - origin_[1], world[2] - origin_[2]};
  Point3 local{};
  for (int c = 0; c < 3; ++c) {
    local[c] = direction_[0 * 3 + c] * d[0] + direction_[1 * 3 + c] * d[1] + direction_[2 * 3 + c] * d[2];
  }
  return local;
}

Point3 Phantom::toWorld(const Point3& local) const {
  Point3 world{};
  for (int r = 0; r < 3; ++r) {
    world[r] = origin_[r] + direction_[r * 3 + 0] * local[0] + direction_[r * 3 + 1] * local[1] +
               direction_[r * 3 + 2] * local[2];
  }
  return world;
}

int Phantom::labelAmong(const Point3& local, const std::vector<int>& candidates) const {
  for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
    const PaintedShape& s = shapes_[static_cast<std::size_t>(*it)];
    if (dsc::signedDistance(s.shape, local) < 0.0) return s.phase;
  }
  return 0;
}

int Phantom::labelAt(const Point3& world) const {
  const Point3 p = toLocal(world);
  for (auto it = shapes_.rbegin(); it != shapes_.rend(); ++it) {
    if (dsc::signedDistance(it->shape, p) < 0.0) return it->phase;
  }
  return 0;
}

double Phantom::signedDistance(const Point3& world, int phase) const {
  if (phase < 0 || phase >= phaseCount_) {
    throw ParameterError("phase " + std::to_string(phase) + " outside 0.." + std::to_string(phaseCount_ - 1));
  }
  const Point3 p = toLocal(world);
  const double inf = std::numeric_limits<double>::infinity();
  double d = phase == 0 ? -inf : inf;  // before painting, space is all background
  for (const PaintedShape& s : shapes_) {
    const double ds = dsc::signedDistance(s.shape, p);
    d = s.phase == phase ? std::min(d, ds) : std::max(d, -ds);
  }
  return d;
}

}  // namespace dsc
