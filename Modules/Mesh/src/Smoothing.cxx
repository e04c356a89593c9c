#include "dsc/mesh/Smoothing.h"

#include <algorithm>

namespace dsc {

namespace {

double worstStarQuality(const Complex& c, const std::vector<Tet>& star, Vertex v,
                        const Vec3& at) {
  double worst = 1.0;
  for (Tet t : star) {
    const auto& tv = c.tetVertices(t);
    Vec3 q[4];
    for (int k = 0; k < 4; ++k) q[k] = tv[k] == v.idx() ? at : c.position(Vertex(tv[k]));
    worst = std::min(worst, tetQuality(q[0], q[1], q[2], q[3]));
  }
  return worst;
}

}  // namespace

bool smoothVertex(Complex& c, Vertex v) {
  if (c.isInterface(v)) return false;
  const std::uint8_t fixed = fixedAxes(c.boxMask(v));
  if (fixed == 7) return false;  // a corner
  static thread_local std::vector<Vertex> nbrs;
  static thread_local std::vector<Tet> star;
  c.starAndNeighbours(v, star, nbrs);
  if (nbrs.empty()) return false;
  Vec3 centroid = Vec3::Zero();
  for (Vertex w : nbrs) centroid += c.position(w);
  centroid /= static_cast<double>(nbrs.size());
  const Vec3 p0 = c.position(v);
  Vec3 step = centroid - p0;
  for (int a = 0; a < 3; ++a)
    if (fixed & (1 << a)) step[a] = 0.0;
  if (step.squaredNorm() < 1e-24 * c.edgeLength() * c.edgeLength()) return false;
  const double before = worstStarQuality(c, star, v, p0);
  for (double f = 1.0; f > 0.1; f *= 0.5) {
    const Vec3 at = p0 + f * step;
    if (worstStarQuality(c, star, v, at) > before) {
      c.setPosition(v, at);
      return true;
    }
  }
  return false;
}

}  // namespace dsc
