#include "dsc/fem/SliverRemoval.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "dsc/Error.h"
#include "dsc/mesh/FaceMatching.h"
#include "dsc/mesh/Geometry.h"
#include "dsc/mesh/RingTriangulation.h"

namespace dsc {

namespace {

using Point = std::array<double, 3>;
using Tetra = std::array<int, 4>;
constexpr double kDegree = kPi / 180.0;

Vec3 vec(const Point& p) { return {p[0], p[1], p[2]}; }
double orient(const Point& a, const Point& b, const Point& c, const Point& d) {
  return orient3d(vec(a), vec(b), vec(c), vec(d));
}
std::array<double, 6> dihedralAngles(const std::array<Point, 4>& p) {
  return tetDihedralAngles(vec(p[0]), vec(p[1]), vec(p[2]), vec(p[3]));
}
double squaredDistance(const Point& a, const Point& b) { return (vec(a) - vec(b)).squaredNorm(); }

// Smallest and largest dihedral angle (radians) of a tetrahedron.
void dihedralRange(const std::array<Point, 4>& p, double& lo, double& hi) {
  const std::array<double, 6> a = dihedralAngles(p);
  const auto [l, h] = std::minmax_element(a.begin(), a.end());
  lo = *l;
  hi = *h;
}

// Per tetrahedron, bit i set when its face i is constrained: used by one tetrahedron
// only (the boundary) or by two of different labels (an interface). From the engine's
// face table.
std::vector<std::uint8_t> constrainedFaces(const TetMesh& m) {
  std::vector<std::array<Index, 4>> across;
  if (!matchFaces(m.tets, m.points.size(), nullptr, across))
    throw ParameterError("removeSlivers: a face is shared by more than two tetrahedra");
  std::vector<std::uint8_t> mask(m.tets.size(), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index n = across[t][static_cast<std::size_t>(i)];
      if (n == kNoIndex || m.labels[static_cast<std::size_t>(n)] != m.labels[t])
        mask[t] = static_cast<std::uint8_t>(mask[t] | (1u << i));
    }
  return mask;
}

// Forced in the sense of SliverRemovalStats: an angle below the bound at an edge whose
// two faces in t are both constrained.
bool isForced(const TetMesh& m, const std::vector<std::uint8_t>& constrained, std::size_t t, double minAngle) {
  std::array<Point, 4> p;
  for (std::size_t k = 0; k < 4; ++k) p[k] = m.points[static_cast<std::size_t>(m.tets[t][k])];
  const std::array<double, 6> angles = dihedralAngles(p);
  for (std::size_t e = 0; e < 6; ++e)
    if (angles[e] < minAngle && (constrained[t] >> kTetEdgeCorners[e][2] & 1u) &&
        (constrained[t] >> kTetEdgeCorners[e][3] & 1u))
      return true;
  return false;
}

class SliverRemover {
 public:
  SliverRemover(TetMesh& m, const SliverRemovalParameters& p)
      : m_(m), p_(p), alive_(m.tets.size(), 1), stars_(m.points.size()), pinned_(m.points.size(), 0) {
    minAngle_ = p.minDihedralDegrees * kDegree;
    maxAngle_ = p.maxDihedralDegrees * kDegree;
    for (std::size_t t = 0; t < m_.tets.size(); ++t)
      for (const int v : m_.tets[t]) stars_[static_cast<std::size_t>(v)].push_back(static_cast<int>(t));
    pinConstrainedVertices();
  }

  SliverRemovalStats run() {
    SliverRemovalStats s;
    s.badBefore = static_cast<long>(badTets(1.0).size());
    for (int pass = 0; pass < p_.maxPasses; ++pass) {
      const std::vector<int> bad = badTets(p_.targetMargin);
      if (bad.empty()) break;
      ++s.passes;
      bool changed = false;
      for (const int t : bad)
        if (alive_[static_cast<std::size_t>(t)] && quality(t) < p_.targetMargin) changed |= improve(t, s);
      if (!changed) break;
    }
    compact();
    s.badAfter = static_cast<long>(badTets(1.0).size());
    return s;
  }

 private:
  static constexpr double kEps = 1e-4;  // smallest accepted gain in quality

  // --- geometry ---
  // Quality as in SliverRemovalParameters for a positive tetrahedron; below -1 for an
  // inverted or flat one, the lower the more inverted (so that a search started where
  // some new tetrahedron is inverted can climb out).
  double qualityOf(const std::array<Point, 4>& p) const {
    const double o = orient(p[0], p[1], p[2], p[3]);
    if (!(o > 0.0)) {
      double l2 = 0.0;
      for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j) l2 += squaredDistance(p[i], p[j]);
      l2 /= 6.0;
      return l2 > 0.0 && std::isfinite(o) ? -1.0 + o / (l2 * std::sqrt(l2)) : -2.0;
    }
    double lo = 0.0, hi = 0.0;
    dihedralRange(p, lo, hi);
    return std::min(lo / minAngle_, (kPi - hi) / (kPi - maxAngle_));
  }
  double qualityOf(const Tetra& t) const {
    return qualityOf({pt(t[0]), pt(t[1]), pt(t[2]), pt(t[3])});
  }
  double quality(int t) const { return qualityOf(m_.tets[static_cast<std::size_t>(t)]); }
  const Point& pt(int v) const { return m_.points[static_cast<std::size_t>(v)]; }

  // Live tetrahedra of quality below `bound`, worst first.
  std::vector<int> badTets(double bound) const {
    std::vector<std::pair<double, int>> bad;
    for (std::size_t t = 0; t < m_.tets.size(); ++t)
      if (alive_[t]) {
        const double q = quality(static_cast<int>(t));
        if (q < bound) bad.push_back({q, static_cast<int>(t)});
      }
    std::sort(bad.begin(), bad.end());
    std::vector<int> out;
    for (const auto& b : bad) out.push_back(b.second);
    return out;
  }

  // --- topology ---
  bool has(int t, int v) const {
    const Tetra& q = m_.tets[static_cast<std::size_t>(t)];
    return q[0] == v || q[1] == v || q[2] == v || q[3] == v;
  }
  int label(int t) const { return m_.labels[static_cast<std::size_t>(t)]; }
  // The tetrahedron across face i of t, or -1.
  int neighbour(int t, int i) const {
    const Tetra& q = m_.tets[static_cast<std::size_t>(t)];
    const int a = q[static_cast<std::size_t>(kFaceVertex[i][0])], b = q[static_cast<std::size_t>(kFaceVertex[i][1])],
              c = q[static_cast<std::size_t>(kFaceVertex[i][2])];
    for (const int u : stars_[static_cast<std::size_t>(a)])
      if (u != t && has(u, b) && has(u, c)) return u;
    return -1;
  }
  // The tetrahedron across face i of t if the face is free, else -1. A face is free
  // when a tetrahedron of the same label lies across it; the operations keep every
  // constrained face and add none, so this is the input's constraint.
  int freeNeighbour(int t, int i) const {
    const int u = neighbour(t, i);
    return u >= 0 && label(u) == label(t) ? u : -1;
  }

  void removeTet(int t) {
    alive_[static_cast<std::size_t>(t)] = 0;
    for (const int v : m_.tets[static_cast<std::size_t>(t)]) {
      auto& s = stars_[static_cast<std::size_t>(v)];
      s.erase(std::find(s.begin(), s.end(), t));
    }
  }
  void addTet(const Tetra& q, int l) {
    const int t = static_cast<int>(m_.tets.size());
    m_.tets.push_back(q);
    m_.labels.push_back(l);
    alive_.push_back(1);
    for (const int v : q) stars_[static_cast<std::size_t>(v)].push_back(t);
  }
  int addPoint(const Point& x) {
    m_.points.push_back(x);
    stars_.emplace_back();
    pinned_.push_back(0);
    return static_cast<int>(m_.points.size()) - 1;
  }

  // --- candidates: each evaluates to the new worst quality and can be applied ---
  struct Candidate {
    enum Kind { None, EdgeRemoval, FaceFlip, Cone } kind = None;
    double worst = -std::numeric_limits<double>::infinity();
    std::vector<int> old;              // tetrahedra replaced
    std::vector<Tetra> fresh;          // new tetrahedra; -1 stands for the cone's apex
    Point apex{};
    int movedVertex = -1;              // Cone over a free vertex's star: that vertex moves
  };

  void consider(Candidate&& c, Candidate& best) const {
    if (c.worst > best.worst) best = std::move(c);
  }

  double worstOf(const std::vector<int>& tets) const {
    double w = std::numeric_limits<double>::infinity();
    for (const int t : tets) w = std::min(w, quality(t));
    return w;
  }

  // Edge (a, b) of t: its ring, if it lies inside one phase; the best triangulation.
  Candidate edgeRemoval(int t, int a, int b) const {
    Candidate c;
    std::vector<int> ring;
    std::unordered_map<int, int> next;
    for (const int u : stars_[static_cast<std::size_t>(a)]) {
      if (!has(u, b)) continue;
      if (label(u) != label(t)) return c;
      c.old.push_back(u);
      int x = -1, y = -1;
      for (const int v : m_.tets[static_cast<std::size_t>(u)])
        if (v != a && v != b) (x < 0 ? x : y) = v;
      if (orient(pt(a), pt(b), pt(x), pt(y)) < 0.0) std::swap(x, y);
      next[x] = y;
    }
    const std::size_t m = c.old.size();
    if (m < 3 || static_cast<int>(m) > p_.maxRing || next.size() != m) return c;
    ring.push_back(next.begin()->first);
    while (ring.size() <= m) {
      const auto it = next.find(ring.back());
      if (it == next.end()) return c;  // an open fan: the edge is on the boundary
      if (it->second == ring.front()) break;
      ring.push_back(it->second);
    }
    if (ring.size() != m) return c;
    // A closed ring of one label: every face around the edge is free.
    // The engine's programme over the ring polygon, under this pass's quality; the two
    // tetrahedra on triangle (i, k, j) of the ring.
    const auto tetsOn = [&](int i, int k, int j) {
      const int x = ring[static_cast<std::size_t>(i)], y = ring[static_cast<std::size_t>(k)],
                z = ring[static_cast<std::size_t>(j)];
      return std::array<Tetra, 2>{Tetra{x, y, z, b}, Tetra{y, x, z, a}};
    };
    RingTriangulation& rt = ringScratch_;
    const int last = static_cast<int>(m) - 1;
    triangulateRing(
        last,
        [&](int i, int k, int j) {
          const std::array<Tetra, 2> q = tetsOn(i, k, j);
          return std::min(qualityOf(q[0]), qualityOf(q[1]));
        },
        rt);
    const double worst = rt.best[0][last];
    if (!(worst > 0.0)) return c;
    c.kind = Candidate::EdgeRemoval;
    c.worst = worst;
    forEachRingTriangle(rt, 0, last, [&](int i, int k, int j) {
      for (const Tetra& q : tetsOn(i, k, j)) c.fresh.push_back(q);
    });
    return c;
  }

  // The 2-3 flip of face i of t.
  Candidate faceFlip(int t, int i) const {
    Candidate c;
    const int u = freeNeighbour(t, i);
    if (u < 0) return c;
    const Tetra& q = m_.tets[static_cast<std::size_t>(t)];
    const int a = q[static_cast<std::size_t>(i)];
    int b = -1;
    for (const int v : m_.tets[static_cast<std::size_t>(u)])
      if (!has(t, v)) b = v;
    // The face as seen from a, outward: counter-clockwise about the direction a -> b.
    const int x = q[static_cast<std::size_t>(kFaceVertex[i][0])], y = q[static_cast<std::size_t>(kFaceVertex[i][1])],
              z = q[static_cast<std::size_t>(kFaceVertex[i][2])];
    c.kind = Candidate::FaceFlip;
    c.old = {t, u};
    const int face[3] = {x, y, z};
    forEachTetAroundEdge(a, b, face, 3, [&](const Tetra& f) { c.fresh.push_back(f); });
    c.worst = std::numeric_limits<double>::infinity();
    for (const Tetra& f : c.fresh) c.worst = std::min(c.worst, qualityOf(f));
    return c;
  }

  // Re-coning of the cavity `tets` (one label) from one point, placed by a pattern
  // search. movedVertex >= 0: the cavity is that free vertex's star.
  Candidate cone(std::vector<int> tets, int movedVertex, const std::vector<Point>& starts) const {
    Candidate c;
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    std::vector<Tetra> shell;  // boundary faces as tetrahedra with slot -1 for the apex
    std::unordered_set<int> kept;
    double size = 0.0;
    for (const int t : tets)
      for (int i = 0; i < 4; ++i) {
        const int u = neighbour(t, i);
        if (u >= 0 && std::binary_search(tets.begin(), tets.end(), u)) {
          if (label(u) != label(t)) return c;  // an interface inside the cavity
          continue;
        }
        const Tetra& q = m_.tets[static_cast<std::size_t>(t)];
        Tetra fresh = q;
        fresh[static_cast<std::size_t>(i)] = -1;
        shell.push_back(fresh);
        const auto corner = [&](int k) { return q[static_cast<std::size_t>(kFaceVertex[i][k])]; };
        for (int k = 0; k < 3; ++k) kept.insert(corner(k));
        size += std::sqrt(squaredDistance(pt(corner(0)), pt(corner(1))));
      }
    // Vertices inside the cavity disappear: only free ones may.
    for (const int t : tets)
      for (const int v : m_.tets[static_cast<std::size_t>(t)])
        if (!kept.count(v) && pinned_[static_cast<std::size_t>(v)]) return c;
    size /= static_cast<double>(shell.size());

    const auto eval = [&](const Point& x, double floor) {
      double w = std::numeric_limits<double>::infinity();
      for (const Tetra& q : shell) {
        std::array<Point, 4> p;
        for (std::size_t k = 0; k < 4; ++k) p[k] = q[k] < 0 ? x : pt(q[k]);
        w = std::min(w, qualityOf(p));
        if (w <= floor) return w;  // cannot beat the best so far
      }
      return w;
    };
    static const std::vector<Point> dirs = [] {
      std::vector<Point> d;
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int k = -1; k <= 1; ++k)
            if (i || j || k) {
              const double l = std::sqrt(double(i * i + j * j + k * k));
              d.push_back({i / l, j / l, k / l});
            }
      return d;
    }();
    double bestValue = -std::numeric_limits<double>::infinity();
    Point bestPoint{};
    for (const Point& s : starts) {
      Point x = s;
      double value = eval(x, -std::numeric_limits<double>::infinity());
      double step = 0.25 * size;
      for (int iter = 0; iter < 400 && step > 1e-4 * size; ++iter) {
        Point next = x;
        double nextValue = value;
        for (const Point& d : dirs) {
          const Point y{x[0] + step * d[0], x[1] + step * d[1], x[2] + step * d[2]};
          const double v = eval(y, nextValue);
          if (v > nextValue) {
            nextValue = v;
            next = y;
          }
        }
        if (nextValue > value) {
          x = next;
          value = nextValue;
        } else {
          step *= 0.5;
        }
      }
      if (value > bestValue) {
        bestValue = value;
        bestPoint = x;
      }
    }
    if (!(bestValue > 0.0)) return c;
    c.kind = Candidate::Cone;
    c.worst = bestValue;
    c.old = std::move(tets);
    c.fresh = std::move(shell);
    c.apex = bestPoint;
    c.movedVertex = movedVertex;
    return c;
  }

  // Tetrahedra reachable from t through free faces that contain all of `through`
  // (vertices; empty: any free face), at most `limit` of them.
  std::vector<int> grow(int t, const std::vector<int>& through, std::size_t limit, int rings) const {
    std::vector<int> out{t};
    std::unordered_set<int> seen{t};
    std::size_t begin = 0;
    for (int r = 0; r < rings; ++r) {
      const std::size_t end = out.size();
      for (std::size_t k = begin; k < end; ++k)
        for (int i = 0; i < 4; ++i) {
          const int u0 = out[k];
          bool ok = true;
          for (const int v : through) ok = ok && m_.tets[static_cast<std::size_t>(u0)][static_cast<std::size_t>(i)] != v;
          if (!ok) continue;
          const int u = freeNeighbour(u0, i);
          if (u >= 0 && seen.insert(u).second && out.size() < limit) out.push_back(u);
        }
      begin = end;
    }
    return out;
  }

  Point centroid(const std::vector<int>& tets) const {
    Point c{0, 0, 0};
    double n = 0;
    for (const int t : tets)
      for (const int v : m_.tets[static_cast<std::size_t>(t)]) {
        for (std::size_t d = 0; d < 3; ++d) c[d] += pt(v)[d];
        ++n;
      }
    for (auto& x : c) x /= n;
    return c;
  }

  bool improve(int t, SliverRemovalStats& s) {
    const Tetra q = m_.tets[static_cast<std::size_t>(t)];
    Candidate best;
    // Edge removals and face flips.
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) consider(edgeRemoval(t, q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(j)]), best);
    for (int i = 0; i < 4; ++i) consider(faceFlip(t, i), best);
    // Moving a free vertex.
    for (const int v : q)
      if (!pinned_[static_cast<std::size_t>(v)]) {
        const auto& st = stars_[static_cast<std::size_t>(v)];
        consider(cone(st, v, {pt(v), centroid(st)}), best);
      }
    if (p_.insertSteinerPoints) {
      const Point mid = centroid({t});
      // The tetrahedra around each vertex of t on its side, and around each edge.
      for (const int v : q) {
        const auto cav = grow(t, {v}, 64, 12);
        consider(cone(cav, -1, {centroid(cav), mid}), best);
      }
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const auto cav = grow(t, {q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(j)]}, 32, 12);
          consider(cone(cav, -1, {centroid(cav), mid}), best);
        }
      for (const int rings : {1, 2}) {
        const auto cav = grow(t, {}, 64, rings);
        consider(cone(cav, -1, {centroid(cav), mid}), best);
      }
    }
    if (best.kind == Candidate::None || !(best.worst > worstOf(best.old) + kEps)) return false;
    apply(best, s);
    return true;
  }

  void apply(const Candidate& c, SliverRemovalStats& s) {
    const int l = label(c.old.front());
    for (const int t : c.old) removeTet(t);
    int apex = -1;
    if (c.kind == Candidate::Cone) {
      if (c.movedVertex >= 0) {
        apex = c.movedVertex;
        m_.points[static_cast<std::size_t>(apex)] = c.apex;
        ++s.smoothed;
      } else {
        apex = addPoint(c.apex);
        ++s.steinerPoints;
      }
    } else if (c.kind == Candidate::EdgeRemoval) {
      ++s.edgeRemovals;
    } else {
      ++s.faceFlips;
    }
    for (Tetra q : c.fresh) {
      for (int& v : q)
        if (v < 0) v = apex;
      addTet(q, l);
    }
  }

  // Drops dead tetrahedra and unused points.
  void compact() {
    std::vector<int> index(m_.points.size(), -1);
    TetMesh out;
    out.phases = m_.phases;
    for (std::size_t t = 0; t < m_.tets.size(); ++t) {
      if (!alive_[t]) continue;
      Tetra q = m_.tets[t];
      for (int& v : q) {
        int& i = index[static_cast<std::size_t>(v)];
        if (i < 0) {
          i = static_cast<int>(out.points.size());
          out.points.push_back(m_.points[static_cast<std::size_t>(v)]);
        }
        v = i;
      }
      out.tets.push_back(q);
      out.labels.push_back(m_.labels[t]);
    }
    m_ = std::move(out);
    alive_.assign(m_.tets.size(), 1);
    stars_.assign(m_.points.size(), {});
    for (std::size_t t = 0; t < m_.tets.size(); ++t)
      for (const int v : m_.tets[t]) stars_[static_cast<std::size_t>(v)].push_back(static_cast<int>(t));
    pinned_.assign(m_.points.size(), 0);
    pinConstrainedVertices();
  }

  // No vertex on a constrained face may move or disappear.
  void pinConstrainedVertices() {
    const std::vector<std::uint8_t> constrained = constrainedFaces(m_);
    for (std::size_t t = 0; t < m_.tets.size(); ++t)
      for (int i = 0; i < 4; ++i)
        if (constrained[t] >> i & 1u)
          for (const int k : kFaceVertex[i]) pinned_[static_cast<std::size_t>(m_.tets[t][static_cast<std::size_t>(k)])] = 1;
  }

  TetMesh& m_;
  SliverRemovalParameters p_;
  mutable RingTriangulation ringScratch_;  // edge removal's programme
  std::vector<char> alive_;
  std::vector<std::vector<int>> stars_;
  std::vector<char> pinned_;
  double minAngle_ = 0.0, maxAngle_ = 0.0;
};

long countForced(const TetMesh& m, const std::vector<std::uint8_t>& constrained, double minAngle) {
  long n = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) n += isForced(m, constrained, t, minAngle);
  return n;
}

double minDihedralDegrees(const TetMesh& m, const std::vector<std::uint8_t>* constrained, double minAngle,
                          bool skipForced) {
  double lo = 180.0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (skipForced && isForced(m, *constrained, t, minAngle)) continue;
    std::array<Point, 4> p;
    for (std::size_t k = 0; k < 4; ++k) p[k] = m.points[static_cast<std::size_t>(m.tets[t][k])];
    double a = 0.0, b = 0.0;
    dihedralRange(p, a, b);
    lo = std::min(lo, a / kDegree);
  }
  return lo;
}

}  // namespace

SliverRemovalStats removeSlivers(TetMesh& mesh, const SliverRemovalParameters& p) {
  if (!(p.minDihedralDegrees > 0.0 && p.minDihedralDegrees < 70.0))
    throw ParameterError("removeSlivers: the minimum dihedral angle must be in (0, 70) degrees");
  if (!(p.maxDihedralDegrees > 90.0 && p.maxDihedralDegrees < 180.0))
    throw ParameterError("removeSlivers: the maximum dihedral angle must be in (90, 180) degrees");
  if (p.maxPasses < 0 || p.maxRing < 3 || p.maxRing >= kMaxRingPolygon ||
      !(p.targetMargin >= 1.0 && p.targetMargin <= 2.0))
    throw ParameterError("removeSlivers: maxPasses >= 0, maxRing in 3.." + std::to_string(kMaxRingPolygon - 1) +
                         " and targetMargin in [1, 2] needed");
  if (mesh.labels.size() != mesh.tets.size()) throw ParameterError("removeSlivers: one label per tetrahedron needed");
  const double minAngle = p.minDihedralDegrees * kDegree;
  const double before = minDihedralDegrees(mesh, nullptr, minAngle, false);
  SliverRemover remover(mesh, p);
  SliverRemovalStats s = remover.run();  // the operation counts; the angles below
  s.minDihedralBefore = before;
  s.minDihedralAfter = minDihedralDegrees(mesh, nullptr, minAngle, false);
  const std::vector<std::uint8_t> constrained = constrainedFaces(mesh);
  s.minDihedralUnforced = minDihedralDegrees(mesh, &constrained, minAngle, true);
  s.forcedAfter = countForced(mesh, constrained, minAngle);
  return s;
}

long countForcedTetrahedra(const TetMesh& mesh, double minDihedralDegrees) {
  return countForced(mesh, constrainedFaces(mesh), minDihedralDegrees * kDegree);
}

}  // namespace dsc
