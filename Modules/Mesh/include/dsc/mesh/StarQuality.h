// The worst tetrahedron quality of a vertex's star were the vertex elsewhere: the test
// every vertex move (deformation, smoothing) must pass before it is made.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

// `star` must be the star of v. O(|star|). With a floor, it stops as soon as the worst
// so far is at or below it and returns that: enough for a caller that only asks whether
// the worst lies above the floor, which most tried positions do not.
inline double worstStarQualityAt(const Complex& c, const std::vector<Tet>& star, Vertex v,
                                 const Vec3& at,
                                 double floor = -std::numeric_limits<double>::infinity()) {
  double worst = 1.0;
  for (Tet t : star) {
    const auto& tv = c.tetVertices(t);
    Vec3 q[4];
    for (int k = 0; k < 4; ++k) q[k] = tv[k] == v.idx() ? at : c.position(Vertex(tv[k]));
    worst = std::min(worst, tetQuality(q[0], q[1], q[2], q[3]));
    if (worst <= floor) break;
  }
  return worst;
}

}  // namespace dsc
