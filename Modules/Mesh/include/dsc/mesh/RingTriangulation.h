// The best triangulation of an edge's ring polygon (Klincsek's dynamic programme), the
// heart of edge removal: the m tetrahedra around an edge (a, b) become, for each
// triangle of a triangulation of the ring r_0..r_(m-1), one tetrahedron with a and one
// with b; the programme finds the triangulation whose worst tetrahedron is best, under
// any quality the caller measures. Shared by the engine's removeEdge and the FEM pass.
#pragma once

#include <algorithm>
#include <limits>

namespace dsc {

// Largest polygon: ring vertices 0..kMaxRingPolygon-1 (a ring of 12, closed).
inline constexpr int kMaxRingPolygon = 13;

struct RingTriangulation {
  // best[i][j]: the best worst quality over the triangulations of polygon i..j (j > i + 1);
  // split[i][j]: the apex k of the triangle on the chord (i, j) in that triangulation.
  double best[kMaxRingPolygon][kMaxRingPolygon];
  int split[kMaxRingPolygon][kMaxRingPolygon];
};

// Fills t for every sub-polygon i..j of 0..last (last < kMaxRingPolygon) from
// triangleQuality(i, k, j), the worse quality of the two tetrahedra on triangle (i, k, j).
// Ties keep the smallest k. O(last^3) calls.
template <typename TriangleQuality>
void triangulateRing(int last, const TriangleQuality& triangleQuality, RingTriangulation& t) {
  for (int len = 2; len <= last; ++len)
    for (int i = 0; i + len <= last; ++i) {
      const int j = i + len;
      t.best[i][j] = -std::numeric_limits<double>::infinity();
      t.split[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        double q = triangleQuality(i, k, j);
        if (k > i + 1) q = std::min(q, t.best[i][k]);
        if (j > k + 1) q = std::min(q, t.best[k][j]);
        if (q > t.best[i][j]) {
          t.best[i][j] = q;
          t.split[i][j] = k;
        }
      }
    }
}

}  // namespace dsc
