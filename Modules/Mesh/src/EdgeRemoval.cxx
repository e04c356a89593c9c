#include "dsc/mesh/EdgeRemoval.h"

#include <algorithm>
#include <limits>

#include "dsc/mesh/RingTriangulation.h"

namespace dsc {

namespace {

constexpr int kMaxRing = kMaxRingPolygon - 1;

// The ring is stored rotated and closed (r[m] = r[0]) for the dynamic programme
// (RingTriangulation.h); a ring of two labels is split by the chord (0, cut) into one
// polygon per label, so each label keeps its region and the (flat) interface its plane.
struct RemovalPlan {
  int m = 0;
  int cut = 0;  // 0: one label, polygon 0..m-1; else polygons 0..cut and cut..m
  RingTriangulation t;
  double worstOld = 1.0;
  Label label = 0, otherLabel = 0;
  std::vector<Vertex> r;  // rotated ring, m + 1 entries
  double quality() const {
    if (cut == 0) return t.best[0][m - 1];
    return std::min(t.best[0][cut], t.best[cut][m]);
  }
};

// toBeat: only a plan better than the ring's worst tetrahedron (by p.minImprovement) is
// wanted, and the plan's quality is exact only if it is one.
bool planEdgeRemoval(const Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p,
                     Tet seed, std::vector<Tet>& ring, std::vector<Vertex>& rv,
                     RemovalPlan& plan, bool toBeat) {
  if (!c.edgeRing(a, b, ring, rv, seed)) return false;
  const int m = static_cast<int>(ring.size());
  if (rv.size() != ring.size() || m < 3 || m > std::min(p.maxRing, kMaxRing)) return false;
  plan.m = m;
  plan.worstOld = 1.0;
  // Ring tet k is (a, b, r_k, r_k+1); a label change at r_k lies between tets k-1 and k.
  int changes = 0, first = 0, second = 0;
  for (int k = 0; k < m; ++k) {
    plan.worstOld = std::min(plan.worstOld, c.quality(ring[k]));
    if (c.label(ring[(k + m - 1) % m]) != c.label(ring[k])) {
      (changes == 0 ? first : second) = k;
      ++changes;
    }
  }
  if (changes != 0 && changes != 2) return false;
  if (changes == 2) {
    if (!(p.flatInterfaceCosine > 0.0)) return false;
    // The two interface faces (a, b, r_first) and (a, b, r_second) must be coplanar.
    const Vec3 n1 = triangleAreaNormal(c.position(a), c.position(b), c.position(rv[first]));
    const Vec3 n2 = triangleAreaNormal(c.position(a), c.position(b), c.position(rv[second]));
    const double d = n1.norm() * n2.norm();
    if (!(d > 0.0) || std::abs(n1.dot(n2)) < p.flatInterfaceCosine * d) return false;
  }
  plan.r.resize(m + 1);
  for (int k = 0; k <= m; ++k) plan.r[k] = rv[(first + k) % m];
  plan.cut = changes == 2 ? (second - first + m) % m : 0;
  plan.label = c.label(ring[first]);
  plan.otherLabel = changes == 2 ? c.label(ring[second]) : plan.label;
  if (changes == 2 && (plan.cut < 2 || m - plan.cut < 2)) return false;  // a side would vanish

  const Vec3& pa = c.position(a);
  const Vec3& pb = c.position(b);
  auto pos = [&](int i) -> const Vec3& { return c.position(plan.r[i]); };
  triangulateRing(
      changes == 2 ? m : m - 1,
      [&](int i, int k, int j) {
        return std::min(tetQuality(pa, pos(i), pos(k), pos(j)), tetQuality(pb, pos(i), pos(j), pos(k)));
      },
      plan.t, toBeat ? plan.worstOld + p.minImprovement : -std::numeric_limits<double>::infinity());
  return true;
}

void emitTriangulation(const RemovalPlan& plan, int i, int j, Label label, Vertex a, Vertex b,
                       std::vector<TetSpec>& out) {
  const auto& r = plan.r;
  forEachRingTriangle(plan.t, i, j, [&](int x, int k, int y) {
    out.push_back({{a.idx(), r[x].idx(), r[k].idx(), r[y].idx()}, label});
    out.push_back({{b.idx(), r[x].idx(), r[y].idx(), r[k].idx()}, label});
  });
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
  if (!planEdgeRemoval(c, a, b, p, seed, s.ring, s.rv, s.plan, false)) return -1.0;
  return s.plan.quality();
}

bool removeEdge(Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p, Tet seed) {
  RemovalScratch& s = scratch();
  if (!planEdgeRemoval(c, a, b, p, seed, s.ring, s.rv, s.plan, true)) return false;
  const double q = s.plan.quality();
  if (!(q > s.plan.worstOld + p.minImprovement) || !(q > 0.0)) return false;  // never invert
  s.fresh.clear();
  if (s.plan.cut == 0) {
    emitTriangulation(s.plan, 0, s.plan.m - 1, s.plan.label, a, b, s.fresh);
  } else {
    emitTriangulation(s.plan, 0, s.plan.cut, s.plan.label, a, b, s.fresh);
    emitTriangulation(s.plan, s.plan.cut, s.plan.m, s.plan.otherLabel, a, b, s.fresh);
  }
  // One label and the same vertices keep every flag; across an interface, recompute.
  c.replaceTets(s.ring, s.fresh, nullptr,
                s.plan.cut == 0 ? Complex::FlagUpdate::None : Complex::FlagUpdate::All);
  return true;
}

}  // namespace dsc
