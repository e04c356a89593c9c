// The best triangulation of an edge's ring polygon (Klincsek's dynamic programme), the
// heart of edge removal: the m tetrahedra around an edge (a, b) become, for each
// triangle of a triangulation of the ring r_0..r_(m-1), one tetrahedron with a and one
// with b; the programme finds the triangulation whose worst tetrahedron is best, under
// any quality the caller measures. Its inverse, the fan of tetrahedra around a new edge,
// is here too (2-3 flip, multi-face removal). Shared by the engine's operations and the
// FEM pass, so that both build their tetrahedra the same way.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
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
// Ties keep the smallest k. At most O(last^3) calls: a triangle is not measured where the
// sub-polygons beside it already keep the apex from beating the best so far. With a
// floor, only the sub-polygons whose best exceeds it are exact (and all of their
// triangulations); the others hold some value at or below it.
template <typename TriangleQuality>
void triangulateRing(int last, const TriangleQuality& triangleQuality, RingTriangulation& t,
                     double floor = -std::numeric_limits<double>::infinity()) {
  for (int len = 2; len <= last; ++len)
    for (int i = 0; i + len <= last; ++i) {
      const int j = i + len;
      t.best[i][j] = -std::numeric_limits<double>::infinity();
      t.split[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        double sides = std::numeric_limits<double>::infinity();
        if (k > i + 1) sides = t.best[i][k];
        if (j > k + 1) sides = std::min(sides, t.best[k][j]);
        if (sides <= std::max(t.best[i][j], floor)) continue;  // the apex k cannot win
        const double q = std::min(triangleQuality(i, k, j), sides);
        if (q > t.best[i][j]) {
          t.best[i][j] = q;
          t.split[i][j] = k;
        }
      }
    }
}

// Calls triangle(i, k, j) for every triangle of the best triangulation of polygon i..j
// (filled by triangulateRing): the triangle on chord (i, j) first, then those of i..k,
// then those of k..j. Each caller makes its two tetrahedra per triangle from it.
template <typename Triangle>
void forEachRingTriangle(const RingTriangulation& t, int i, int j, const Triangle& triangle) {
  if (j - i < 2) return;
  const int k = t.split[i][j];
  triangle(i, k, j);
  forEachRingTriangle(t, i, k, triangle);
  forEachRingTriangle(t, k, j, triangle);
}

// The tetrahedra (p, q, r_i, r_i+1) around a new edge (p, q) whose ring r_0..r_(m-1) is
// ordered so that they are positive: a 2-3 flip (m = 3) and multi-face removal.
template <typename Tetrahedron>
void forEachTetAroundEdge(int p, int q, const int* ring, std::size_t m, const Tetrahedron& tetrahedron) {
  for (std::size_t i = 0; i < m; ++i) tetrahedron(std::array<int, 4>{p, q, ring[i], ring[(i + 1) % m]});
}

}  // namespace dsc
