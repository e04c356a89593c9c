#include "dsc/segmentation/TriangleQuadrature.h"

#include <algorithm>
#include <cmath>

namespace dsc {

namespace {

std::vector<QuadraturePoint> makeRule(int degree) {
  std::vector<QuadraturePoint> r;
  auto orbit3 = [&](double a, double b, double w) {  // (a, b, b) and its permutations
    r.push_back({{a, b, b}, w});
    r.push_back({{b, a, b}, w});
    r.push_back({{b, b, a}, w});
  };
  switch (degree) {
    case 1:
      r.push_back({{1.0 / 3, 1.0 / 3, 1.0 / 3}, 1.0});
      break;
    case 2:
      orbit3(2.0 / 3, 1.0 / 6, 1.0 / 3);
      break;
    case 4:
      orbit3(0.108103018168070, 0.445948490915965, 0.223381589678011);
      orbit3(0.816847572980459, 0.091576213509771, 0.109951743655322);
      break;
    default:  // 5
      r.push_back({{1.0 / 3, 1.0 / 3, 1.0 / 3}, 0.225});
      orbit3(0.059715871789770, 0.470142064105115, 0.132394152788506);
      orbit3(0.797426985353087, 0.101286507323456, 0.125939180544827);
      break;
  }
  return r;
}

}  // namespace

const std::vector<QuadraturePoint>& triangleRule(int degree) {
  static const std::vector<QuadraturePoint> rules[4] = {makeRule(1), makeRule(2), makeRule(4),
                                                        makeRule(5)};
  if (degree <= 1) return rules[0];
  if (degree == 2) return rules[1];
  if (degree <= 4) return rules[2];
  return rules[3];
}

namespace {

// n^2 congruent sub-triangles with the 7-point rule each.
void appendSubdivided(int n, std::vector<QuadraturePoint>& out) {
  const auto& rule = triangleRule(5);
  const double w = 1.0 / (n * n);
  // Sub-triangle corners on the barycentric grid with step 1/n: upward (i, j), (i+1, j),
  // (i, j+1) and downward (i+1, j), (i+1, j+1), (i, j+1), in (xi1, xi2) coordinates.
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j)
      for (int down = 0; down < 2; ++down) {
        if (down && i + j + 1 >= n) continue;
        double c[3][2];
        if (!down) {
          c[0][0] = i; c[0][1] = j;
          c[1][0] = i + 1; c[1][1] = j;
          c[2][0] = i; c[2][1] = j + 1;
        } else {
          c[0][0] = i + 1; c[0][1] = j;
          c[1][0] = i + 1; c[1][1] = j + 1;
          c[2][0] = i; c[2][1] = j + 1;
        }
        for (const auto& q : rule) {
          const double u = (q.xi[0] * c[0][0] + q.xi[1] * c[1][0] + q.xi[2] * c[2][0]) / n;
          const double v = (q.xi[0] * c[0][1] + q.xi[1] * c[1][1] + q.xi[2] * c[2][1]) / n;
          out.push_back({{1.0 - u - v, u, v}, q.w * w});
        }
      }
}

}  // namespace

const std::vector<QuadraturePoint>& quadratureRuleForArea(double area, std::vector<QuadraturePoint>& scratch) {
  // The integrand (the image, trilinear between voxel centres, times the hat functions)
  // varies on the voxel scale, so the rule is chosen by sample density, not by degree.
  const double wanted = kQuadraturePointsPerVoxelArea * area;
  if (wanted <= 1.0) return triangleRule(1);
  if (wanted <= 3.0) return triangleRule(2);
  if (wanted <= 6.0) return triangleRule(4);
  const int n = std::min(64, static_cast<int>(std::ceil(std::sqrt(wanted / 7.0))));
  // The subdivisions of the triangles a mesh has (edges up to a few voxel lengths) are
  // made once; larger ones at each call, in `scratch`.
  constexpr int kKept = 16;
  if (n <= kKept) {
    static const std::vector<std::vector<QuadraturePoint>> kept = [] {
      std::vector<std::vector<QuadraturePoint>> r(kKept + 1);
      for (int k = 1; k <= kKept; ++k) appendSubdivided(k, r[static_cast<std::size_t>(k)]);
      return r;
    }();
    return kept[static_cast<std::size_t>(n)];
  }
  scratch.clear();
  appendSubdivided(n, scratch);
  return scratch;
}

void quadratureForArea(double area, std::vector<QuadraturePoint>& out) {
  std::vector<QuadraturePoint> scratch;
  const std::vector<QuadraturePoint>& rule = quadratureRuleForArea(area, scratch);
  out.insert(out.end(), rule.begin(), rule.end());
}

}  // namespace dsc
