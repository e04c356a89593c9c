#include "dsc/mesh/EdgeRemoval.h"

#include <algorithm>

namespace dsc {

namespace {

constexpr int kMaxRing = 12;

// The dynamic programme over sub-polygons r[i..j] (Klincsek): best[i][j] is the best
// worst quality of the tetrahedra built on a triangulation of r[i..j], split[i][j] the
// apex k of the triangle on the chord (i, j).
struct RemovalPlan {
  int m = 0;
  double best[kMaxRing][kMaxRing];
  int split[kMaxRing][kMaxRing];
  double worstOld = 1.0;
  Label label = 0;
};

bool planEdgeRemoval(const Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p,
                     Tet seed, std::vector<Tet>& ring, std::vector<Vertex>& rv,
                     RemovalPlan& plan) {
  if (!c.edgeRing(a, b, ring, rv, seed)) return false;
  const int m = static_cast<int>(ring.size());
  if (rv.size() != ring.size() || m < 3 || m > std::min(p.maxRing, kMaxRing)) return false;
  plan.m = m;
  plan.label = c.label(ring[0]);
  plan.worstOld = 1.0;
  for (Tet t : ring) {
    if (c.label(t) != plan.label) return false;
    plan.worstOld = std::min(plan.worstOld, c.quality(t));
  }
  const Vec3& pa = c.position(a);
  const Vec3& pb = c.position(b);
  auto pos = [&](int i) -> const Vec3& { return c.position(rv[i]); };
  for (int len = 2; len < m; ++len)
    for (int i = 0; i + len < m; ++i) {
      const int j = i + len;
      plan.best[i][j] = -2.0;
      plan.split[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        double q = std::min(tetQuality(pa, pos(i), pos(k), pos(j)),
                            tetQuality(pb, pos(i), pos(j), pos(k)));
        if (k > i + 1) q = std::min(q, plan.best[i][k]);
        if (j > k + 1) q = std::min(q, plan.best[k][j]);
        if (q > plan.best[i][j]) {
          plan.best[i][j] = q;
          plan.split[i][j] = k;
        }
      }
    }
  return true;
}

void emitTriangulation(const RemovalPlan& plan, int i, int j, Vertex a, Vertex b,
                       const std::vector<Vertex>& rv, std::vector<TetSpec>& out) {
  if (j - i < 2) return;
  const int k = plan.split[i][j];
  out.push_back({{a.idx(), rv[i].idx(), rv[k].idx(), rv[j].idx()}, plan.label});
  out.push_back({{b.idx(), rv[i].idx(), rv[j].idx(), rv[k].idx()}, plan.label});
  emitTriangulation(plan, i, k, a, b, rv, out);
  emitTriangulation(plan, k, j, a, b, rv, out);
}

struct RemovalScratch {
  std::vector<Tet> ring;
  std::vector<Vertex> rv;
  std::vector<TetSpec> fresh;
  RemovalPlan plan;
};

RemovalScratch& scratch() {
  static thread_local RemovalScratch s;
  return s;
}

}  // namespace

double edgeRemovalQuality(const Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p,
                          Tet seed) {
  RemovalScratch& s = scratch();
  if (!planEdgeRemoval(c, a, b, p, seed, s.ring, s.rv, s.plan)) return -1.0;
  return s.plan.best[0][s.plan.m - 1];
}

bool removeEdge(Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p, Tet seed) {
  RemovalScratch& s = scratch();
  if (!planEdgeRemoval(c, a, b, p, seed, s.ring, s.rv, s.plan)) return false;
  if (!(s.plan.best[0][s.plan.m - 1] > s.plan.worstOld + p.minImprovement)) return false;
  s.fresh.clear();
  emitTriangulation(s.plan, 0, s.plan.m - 1, a, b, s.rv, s.fresh);
  c.replaceTets(s.ring, s.fresh, nullptr, /*keepFlags=*/true);  // one label, same vertices
  return true;
}

}  // namespace dsc
