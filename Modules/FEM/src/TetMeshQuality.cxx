#include "dsc/fem/TetMeshQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dsc {

namespace {

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::array<double, 6> tetDihedralDegrees(const TetMesh& mesh, std::size_t t) {
  const double pi = std::acos(-1.0);
  std::array<Vec, 4> p;
  for (std::size_t k = 0; k < 4; ++k) p[k] = mesh.points[static_cast<std::size_t>(mesh.tets[t][k])];
  // The dihedral angle at edge (i, j) is the angle between (pj - pi) x (pk - pi) and
  // (pj - pi) x (pl - pi), k and l the other two corners.
  static const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  std::array<double, 6> angles{};
  for (std::size_t e = 0; e < 6; ++e) {
    const Vec& a = p[static_cast<std::size_t>(edges[e][0])];
    const Vec& b = p[static_cast<std::size_t>(edges[e][1])];
    const Vec& c = p[static_cast<std::size_t>(edges[e][2])];
    const Vec& d = p[static_cast<std::size_t>(edges[e][3])];
    const Vec ab = sub(b, a);
    const Vec n1 = cross(ab, sub(c, a));
    const Vec n2 = cross(ab, sub(d, a));
    const double l1 = std::sqrt(dot(n1, n1)), l2 = std::sqrt(dot(n2, n2));
    if (l1 > 0.0 && l2 > 0.0)  // the angle between the two half-planes at edge ab
      angles[e] = std::acos(std::clamp(dot(n1, n2) / (l1 * l2), -1.0, 1.0)) * 180.0 / pi;
  }
  return angles;
}

TetMeshQuality tetMeshQuality(const TetMesh& mesh) {
  TetMeshQuality q;
  q.tetrahedra = static_cast<long>(mesh.tets.size());
  if (mesh.tets.empty()) return q;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  double minVol = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    std::array<Vec, 4> p;
    for (std::size_t k = 0; k < 4; ++k) p[k] = mesh.points[static_cast<std::size_t>(mesh.tets[t][k])];
    const double vol = dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0;
    minVol = std::min(minVol, vol);
    const int label = t < mesh.labels.size() ? mesh.labels[t] : 0;
    if (label >= 0) {
      if (static_cast<std::size_t>(label) >= q.labelVolumes.size()) q.labelVolumes.resize(static_cast<std::size_t>(label) + 1, 0.0);
      q.labelVolumes[static_cast<std::size_t>(label)] += vol;
    }
    for (const double angle : tetDihedralDegrees(mesh, t)) {
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  }
  q.minDihedralDegrees = lo;
  q.maxDihedralDegrees = hi;
  q.minSignedVolume = minVol;
  return q;
}

}  // namespace dsc
