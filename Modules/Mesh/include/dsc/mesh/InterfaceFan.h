// The interface triangles around one vertex (its fan), summed once: the area normal,
// the area gradient, the lumped area and the neighbours. Curvature-based coarsening, the
// repair's flat-interface rule and tangential smoothing all read it.
#pragma once

#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

struct InterfaceFan {
  Vec3 areaNormal = Vec3::Zero();    // sum of the triangles' area normals (orientation kept)
  Vec3 areaGradient = Vec3::Zero();  // gradient of the fan's area at v
  double lumpedArea = 0.0;           // a third of the fan's area
  Vec3 neighbourSum = Vec3::Zero();  // the other two corners of every triangle, summed
  int neighbourCount = 0;            // how many were summed (each neighbour twice)
};

// `star` must be the star of v. Each interface triangle is taken once (from the side of
// the smaller label). O(|star|).
InterfaceFan interfaceFan(const Complex& c, Vertex v, const std::vector<Tet>& star);

// |mean curvature| at an interface vertex from the area gradient of its interface
// triangles: |grad area| / (2 * lumped area). 0 for vertices off the interface.
double interfaceMeanCurvature(const Complex& c, Vertex v);

}  // namespace dsc
