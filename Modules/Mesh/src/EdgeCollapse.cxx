#include "dsc/mesh/EdgeCollapse.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace dsc {

namespace {

using Pair = std::pair<Index, Index>;
using Triple = std::array<Index, 3>;

Pair sortedPair(Index a, Index b) { return a < b ? Pair(a, b) : Pair(b, a); }

Triple sortedTriple(Index a, Index b, Index c) {
  Triple t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

// Scratch shared by the link test; reused to avoid allocation per call.
struct LinkScratch {
  std::vector<Tet> su, sv;
  std::vector<Index> vu, vv, ringV;
  std::vector<Pair> eu, ev, ringE, bu, bv, common;
  std::vector<Triple> fu, fv, bfu, bfv;
};

LinkScratch& scratch() {
  static thread_local LinkScratch s;
  return s;
}

template <class T>
void sortUnique(std::vector<T>& x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
}

template <class T>
std::size_t intersectionSize(const std::vector<T>& a, const std::vector<T>& b) {
  std::size_t n = 0;
  for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();) {
    if (*i < *j) ++i;
    else if (*j < *i) ++j;
    else { ++n; ++i; ++j; }
  }
  return n;
}

// Link of x (not containing y) in star `s`: vertices, edges, triangles; plus the box
// part: boundary-edge neighbours of x and boundary faces containing x (without y).
void collectLink(const Complex& c, Index x, Index y, const std::vector<Tet>& s,
                 std::vector<Index>& verts, std::vector<Pair>& edges, std::vector<Triple>& tris,
                 std::vector<Pair>& boundaryEdges, std::vector<Triple>& boundaryFaces) {
  verts.clear();
  edges.clear();
  tris.clear();
  boundaryEdges.clear();
  boundaryFaces.clear();
  for (Tet t : s) {
    const auto& tv = c.tetVertices(t);
    const int lx = c.localIndex(t, Vertex(x));
    const auto& f = kFaceVertex[lx];
    const Index a = tv[f[0]], b = tv[f[1]], d = tv[f[2]];
    for (Index w : {a, b, d})
      if (w != y) verts.push_back(w);
    if (a != y && b != y) edges.push_back(sortedPair(a, b));
    if (b != y && d != y) edges.push_back(sortedPair(b, d));
    if (d != y && a != y) edges.push_back(sortedPair(d, a));
    if (a != y && b != y && d != y) tris.push_back(sortedTriple(a, b, d));
    // Box faces of t that contain x: (x, p, q) -> link edge (p, q) with the virtual vertex.
    for (int i = 0; i < 4; ++i) {
      if (i == lx || c.neighbour(t, i).isValid()) continue;
      Index pq[2], n = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i && j != lx) pq[n++] = tv[j];
      for (Index w : pq)
        if (w != y) boundaryEdges.push_back(sortedPair(w, -1));
      if (pq[0] != y && pq[1] != y) boundaryFaces.push_back(sortedTriple(pq[0], pq[1], -1));
    }
  }
  sortUnique(verts);
  sortUnique(edges);
  sortUnique(tris);
  sortUnique(boundaryEdges);
  sortUnique(boundaryFaces);
}

}  // namespace

namespace {

// The link condition on stars already in s.su and s.sv.
bool linkConditionOnStars(const Complex& c, Vertex u, Vertex v, LinkScratch& s) {
  collectLink(c, u.idx(), v.idx(), s.su, s.vu, s.eu, s.fu, s.bu, s.bfu);
  collectLink(c, v.idx(), u.idx(), s.sv, s.vv, s.ev, s.fv, s.bv, s.bfv);

  // Lk(uv): the ring vertices and the edges opposite uv in each tetrahedron around it.
  s.ringV.clear();
  s.ringE.clear();
  bool uvOnBox = false;
  for (Tet t : s.su) {
    const int lv = c.localIndex(t, v);
    if (lv < 0) continue;
    const int lu = c.localIndex(t, u);
    Index o[2], n = 0;
    for (int j = 0; j < 4; ++j)
      if (j != lu && j != lv) o[n++] = c.tetVertices(t)[j];
    s.ringV.push_back(o[0]);
    s.ringV.push_back(o[1]);
    s.ringE.push_back(sortedPair(o[0], o[1]));
    // A box face of t containing u and v makes uv a box edge.
    for (int i = 0; i < 4; ++i)
      if (i != lu && i != lv && !c.neighbour(t, i).isValid()) uvOnBox = true;
  }
  sortUnique(s.ringV);
  sortUnique(s.ringE);

  // Vertices: every common link vertex must be a ring vertex.
  if (intersectionSize(s.vu, s.vv) != s.ringV.size()) return false;
  // Edges: every common link edge must be opposite uv in a tetrahedron around uv.
  if (intersectionSize(s.eu, s.ev) != s.ringE.size()) return false;
  // Triangles: none in both links (that would be a tetrahedron (u,x,y,z)+(v,x,y,z) pinch).
  if (intersectionSize(s.fu, s.fv) != 0) return false;

  // The virtual vertex: both on the box requires uv on the box ...
  const bool uBox = !s.bu.empty(), vBox = !s.bv.empty();
  if (uBox && vBox) {
    if (!uvOnBox) return false;
    // ... common virtual edges (x, w) need the box triangle (u, v, x) ...
    std::size_t ringBoxEdges = 0;
    for (Tet t : s.su) {
      const int lu = c.localIndex(t, u), lv = c.localIndex(t, v);
      if (lv < 0) continue;
      for (int i = 0; i < 4; ++i)
        if (i != lu && i != lv && !c.neighbour(t, i).isValid()) ++ringBoxEdges;
    }
    if (intersectionSize(s.bu, s.bv) != ringBoxEdges) return false;
    // ... and no virtual triangle (x, y, w) in both links.
    if (intersectionSize(s.bfu, s.bfv) != 0) return false;
  }
  return true;
}

}  // namespace

bool isCollapseLinkConditionOk(const Complex& c, Vertex u, Vertex v) {
  LinkScratch& s = scratch();
  c.star(u, s.su);
  c.star(v, s.sv);
  return linkConditionOnStars(c, u, v, s);
}

bool isCollapsePositionAllowed(const Complex& c, Vertex u, Vertex v, const Vec3& at) {
  const std::uint8_t mu = c.boxMask(u), mv = c.boxMask(v);
  const std::uint8_t need = mu | mv;  // both must stay on all their planes
  if (need == 0) return true;
  return (c.boxMaskOf(at) & need) == need;
}

namespace {

// Interface rules of a safe collapse: see CollapseParameters::preserveInterface.
bool keepsInterface(const Complex& c, Vertex u, Vertex v, const Vec3& at,
                    const CollapseParameters& p, const std::vector<Tet>& su) {
  if (!c.isInterface(u)) return !c.isInterface(v) || at == c.position(v);
  if (c.isJunction(u) || at != c.position(v) || !c.isInterface(v)) return false;
  if (c.interfaceFaceCountAroundEdge(u, v) != 2) return false;
  Vec3 n0 = Vec3::Zero();
  for (Tet t : su) {
    const int lu = c.localIndex(t, u);
    for (int i = 0; i < 4; ++i) {
      if (i == lu || !c.isInterfaceFace(t, i)) continue;
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      Vec3 n = triangleAreaNormal(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                                  c.position(Vertex(tv[f[2]])));
      const double len = n.norm();
      if (len <= 0.0) return false;
      n /= len;
      if (c.label(t) > c.label(c.neighbour(t, i))) n = -n;  // orient from low to high label
      if (n0.isZero()) n0 = n;
      else if (std::abs(n.dot(n0)) < p.flatCosine) return false;
      // The face after the collapse, with u at v's position.
      if (p.minInterfaceAngleRadians > 0.0 && c.localIndex(t, v) < 0) {
        Vec3 q[3];
        for (int k = 0; k < 3; ++k) {
          const Vertex w(tv[f[k]]);
          q[k] = w == u ? at : c.position(w);
        }
        if (triangleMinAngle(q[0], q[1], q[2]) < p.minInterfaceAngleRadians) return false;
      }
    }
  }
  return true;
}

}  // namespace

namespace {

// Worst quality of the new star of v, or -1 when a position or interface rule refuses
// or when it would not exceed `beat` (a better option's). Cheap checks first; the link
// condition (which sorts) is the caller's, last.
double geometricCollapseQuality(const Complex& c, Vertex u, Vertex v, const Vec3& at,
                                const CollapseParameters& p, const LinkScratch& s,
                                double beat = -std::numeric_limits<double>::infinity()) {
  if (!isCollapsePositionAllowed(c, u, v, at)) return -1.0;
  // Refused at the first new tetrahedron below the bounds: most tried collapses are.
  double worst = 1.0;
  auto acceptable = [&](Tet t) {
    const auto& tv = c.tetVertices(t);
    Vec3 q[4];
    for (int k = 0; k < 4; ++k) {
      const Vertex w(tv[k]);
      q[k] = (w == u || w == v) ? at : c.position(w);
    }
    worst = std::min(worst, tetQuality(q[0], q[1], q[2], q[3]));
    return !(worst < p.minQuality) && worst > beat;
  };
  for (Tet t : s.su)
    if (c.localIndex(t, v) < 0 && !acceptable(t)) return -1.0;
  if (at != c.position(v))
    for (Tet t : s.sv)
      if (c.localIndex(t, u) < 0 && !acceptable(t)) return -1.0;
  if (worst < p.minQuality) return -1.0;
  if (p.preserveInterface && !keepsInterface(c, u, v, at, p, s.su)) return -1.0;
  return worst;
}

}  // namespace

double collapseQuality(const Complex& c, Vertex u, Vertex v, const Vec3& at,
                       const CollapseParameters& p) {
  if (u == v) return -1.0;
  LinkScratch& s = scratch();
  c.star(u, s.su);
  c.star(v, s.sv);
  const double q = geometricCollapseQuality(c, u, v, at, p, s);
  if (q < 0.0 || !linkConditionOnStars(c, u, v, s)) return -1.0;
  return q;
}

namespace {

// Performs a collapse already accepted, with the stars of u and v in s.su and s.sv.
void commitCollapse(Complex& c, Vertex u, Vertex v, const Vec3& at, LinkScratch& s) {
  static thread_local std::vector<Tet> old;
  static thread_local std::vector<TetSpec> fresh;
  old = s.su;
  if (at != c.position(v))
    for (Tet t : s.sv)
      if (c.localIndex(t, u) < 0) old.push_back(t);
  fresh.clear();
  for (Tet t : old) {
    if (c.localIndex(t, u) >= 0 && c.localIndex(t, v) >= 0) continue;  // vanishes
    TetSpec ts{c.tetVertices(t), c.label(t)};
    for (Index& w : ts.v)
      if (w == u.idx()) w = v.idx();
    fresh.push_back(ts);
  }
  c.relocate(v, at);
  // Off the interface a vertex's star can only lose labels, so it stays off; v may gain
  // u's interface, so it is updated in any case (by replaceTets if it was on it).
  const bool vOnInterface = c.isInterface(v);
  c.replaceTets(old, fresh, nullptr, Complex::FlagUpdate::InterfaceOnly);
  if (!vOnInterface) c.updateVertexFlags(v);
  c.removeVertex(u);
}

}  // namespace

bool collapseEdge(Complex& c, Vertex u, Vertex v, const Vec3& at, const CollapseParameters& p) {
  if (collapseQuality(c, u, v, at, p) < 0.0) return false;  // fills the stars
  commitCollapse(c, u, v, at, scratch());
  return true;
}

Vertex collapseEdgeBest(Complex& c, Vertex a, Vertex b, const CollapseParameters& p) {
  if (a == b) return Vertex();
  const Vec3 pa = c.position(a), pb = c.position(b), mid = 0.5 * (pa + pb);
  struct Option {
    Vertex u, v;
    Vec3 at;
  };
  const Option options[3] = {{a, b, pb}, {b, a, pa}, {a, b, mid}};
  LinkScratch& s = scratch();
  double best = -1.0;
  int pick = -1;
  // The stars once; the option that keeps a swaps the roles of the two.
  static thread_local std::vector<Tet> starA, starB;
  c.star(a, starA);
  c.star(b, starB);
  for (int i = 0; i < 3; ++i) {
    s.su = options[i].u == a ? starA : starB;
    s.sv = options[i].u == a ? starB : starA;
    const double q = geometricCollapseQuality(c, options[i].u, options[i].v, options[i].at, p, s, best);
    if (q > best) {
      best = q;
      pick = i;
    }
  }
  if (pick < 0) return Vertex();
  // The link condition is symmetric in a and b: one test serves every option.
  const Option& o = options[pick];
  s.su = o.u == a ? starA : starB;
  s.sv = o.u == a ? starB : starA;
  if (!linkConditionOnStars(c, o.u, o.v, s)) return Vertex();
  commitCollapse(c, o.u, o.v, o.at, s);
  return o.v;
}

}  // namespace dsc
