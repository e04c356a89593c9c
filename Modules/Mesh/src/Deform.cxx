#include "dsc/mesh/Deform.h"

#include "dsc/mesh/StarQuality.h"

#include <algorithm>
#include <limits>

namespace dsc {

namespace {

double maxStepAmong(const Complex& c, const std::vector<Tet>& star, Vertex v, const Vec3& dir) {
  double tmax = std::numeric_limits<double>::infinity();
  const Vec3& p = c.position(v);
  for (Tet t : star) {
    const auto& tv = c.tetVertices(t);
    const int lv = c.localIndex(t, v);
    Vec3 q0[4], q1[4];
    for (int k = 0; k < 4; ++k) {
      q0[k] = k == lv ? p : c.position(Vertex(tv[k]));
      q1[k] = k == lv ? Vec3(p + dir) : q0[k];
    }
    // The signed volume is affine in t: V(t) = V0 + t (V1 - V0).
    const double v0 = orient3d(q0[0], q0[1], q0[2], q0[3]);
    const double dv = orient3d(q1[0], q1[1], q1[2], q1[3]) - v0;
    if (dv < 0.0) tmax = std::min(tmax, -v0 / dv);
  }
  return std::max(tmax, 0.0);
}

// Whether an interface edge at v is longer than sqrt(limit2) (limit2 = 0: never).
bool hasLongInterfaceEdge(const Complex& c, const std::vector<Tet>& star, Vertex v, double limit2) {
  if (limit2 <= 0.0 || !c.isInterface(v)) return false;
  const Vec3& p = c.position(v);
  for (Tet t : star)
    for (Index w : c.tetVertices(t))
      if (w != v.idx() && c.isInterface(Vertex(w)) && (c.position(Vertex(w)) - p).squaredNorm() > limit2)
        return true;
  return false;
}

}  // namespace

double maxStepInStar(const Complex& c, Vertex v, const Vec3& dir) {
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  return maxStepAmong(c, star, v, dir);
}

DeformStats deform(Complex& c, Destinations& d, const DeformParameters& p) {
  DeformStats s;
  d.fit(c);
  const double L = c.edgeLength();
  const double arrive = p.arrivalTolerance * L;
  const Box& box = c.box();
  static thread_local std::vector<Vertex> moved, blocked;
  static thread_local std::vector<Tet> star;
  const RepairParameters& rp = p.repair;
  const double goodQuality =
      std::max({rp.lowQuality, rp.degenerateQuality, rp.smooth ? rp.smoothBelowQuality : 0.0});
  const double longEdge2 = rp.keepInterface ? 0.0 : rp.longInterfaceEdge * rp.longInterfaceEdge * L * L;

  for (int step = 0; step < p.maxSubsteps; ++step) {
    moved.clear();
    blocked.clear();
    long stillActive = 0;
    for (Index vi = 0; vi < static_cast<Index>(d.active.size()); ++vi) {
      if (!d.active[vi]) continue;
      const Vertex v(vi);
      if (vi >= c.vertexCapacity() || !c.isAlive(v) || (!p.moveNonInterface && !c.isInterface(v))) {
        d.active[vi] = 0;
        continue;
      }
      const Vec3& pos = c.position(v);
      // Destination inside the box and on the vertex's own box planes.
      Vec3 target = d.target[vi].cwiseMax(box.lo).cwiseMin(box.hi);
      const std::uint8_t fixed = fixedAxes(c.boxMask(v));
      for (int a = 0; a < 3; ++a)
        if (fixed & (1 << a)) target[a] = pos[a];
      const Vec3 dir = target - pos;
      const double l = dir.norm();
      if (l <= arrive) {
        d.active[vi] = 0;
        ++s.arrived;
        continue;
      }
      ++stillActive;
      c.star(v, star);
      const double t = maxStepAmong(c, star, v, dir);
      double move = std::min(l, p.linkFraction * (t * l - arrive));
      if (!(move > 0.0)) {
        blocked.push_back(v);  // its star needs repair before it can go on
        continue;
      }
      // Never below the quality floor: back off by halves.
      for (int tries = 0; tries < 6; ++tries, move *= 0.5) {
        const Vec3 at = pos + dir * (move / l);
        const double worst = worstStarQualityAt(c, star, v, at);
        if (worst > p.repair.minQuality) {
          c.setPosition(v, at);
          // A star that stays good needs no repair: of the tetrahedra the move changed,
          // none is below a repair threshold and no interface edge became too long.
          if (worst < goodQuality || hasLongInterfaceEdge(c, star, v, longEdge2)) moved.push_back(v);
          ++s.moves;
          break;
        }
        if (tries == 5) blocked.push_back(v);
      }
    }
    s.substeps = step + 1;
    if (stillActive == 0) break;
    moved.insert(moved.end(), blocked.begin(), blocked.end());
    if (!moved.empty()) s.repair += repairAround(c, moved, p.repair);
    d.fit(c);
    if (p.afterSubstep && !p.afterSubstep()) break;
  }
  s.unfinished = std::count(d.active.begin(), d.active.end(), 1);
  return s;
}

}  // namespace dsc
