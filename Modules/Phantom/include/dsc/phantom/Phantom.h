// A phantom: analytic shapes painted in order into a background of phase 0, placed in
// physical (LPS mm) space by a rigid frame. It answers "which phase is at this point"
// and "how far is this point from the surface of phase k", the ground truth that
// segmentations are measured against.
#pragma once

#include <array>
#include <vector>

#include "dsc/phantom/Shapes.h"

namespace dsc {

struct PaintedShape {
  Shape shape;  // in local coordinates
  int phase;    // 0 .. phaseCount-1
};

class Phantom {
 public:
  // local = direction^T * (world - origin); direction (row-major, columns = local axes)
  // must be orthonormal (ParameterError otherwise). phaseCount in [2, 255].
  Phantom(const Point3& origin, const std::array<double, 9>& direction, int phaseCount);

  // Paints `shape` with `phase` over everything added before. O(1).
  void addShape(const Shape& shape, int phase);

  int phaseCount() const { return phaseCount_; }
  const std::vector<PaintedShape>& shapes() const { return shapes_; }

  Point3 toLocal(const Point3& world) const;
  Point3 toWorld(const Point3& local) const;

  // Phase of the last shape containing the point (signed distance < 0), else 0. A point
  // exactly on a surface belongs to the outside. O(#shapes).
  int labelAt(const Point3& world) const;
  // The same at a local point, among the shapes `candidates` only (increasing indices into
  // shapes(), e.g. those whose bounds meet a region): the rasteriser's fast path.
  int labelAmong(const Point3& local, const std::vector<int>& candidates) const;

  // Signed distance to the boundary of the region of `phase` (negative inside), by
  // constructive solid geometry over the painting order: shape s of that phase unites
  // (min), a later shape of another phase subtracts (max with -d). The sign and the zero
  // set are exact; |value| equals the Euclidean distance near a single primitive's
  // surface and is a lower bound of it near junctions (edges where surfaces meet). mm.
  double signedDistance(const Point3& world, int phase) const;

 private:
  Point3 origin_;
  std::array<double, 9> direction_;
  int phaseCount_;
  std::vector<PaintedShape> shapes_;
};

}  // namespace dsc
