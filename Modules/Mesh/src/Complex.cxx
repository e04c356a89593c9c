#include "dsc/mesh/Complex.h"

#include <algorithm>
#include <numeric>
#include <type_traits>
#include <utility>

#include "dsc/Error.h"

namespace dsc {

namespace {

std::array<Index, 3> sortedKey(Index a, Index b, Index c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

// Sign of the permutation (p0, p1, p2, p3) of (0, 1, 2, 3): +1 even, -1 odd.
int permutationSign(int p0, int p1, int p2, int p3) {
  const int p[4] = {p0, p1, p2, p3};
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  return (inversions & 1) ? -1 : 1;
}

}  // namespace

Complex::Complex(const Box& box, double edgeLength) : box_(box), edgeLength_(edgeLength) {
  if (!(edgeLength > 0.0)) throw ParameterError("Complex: edge length must be positive");
  if (!((box.hi - box.lo).minCoeff() > 0.0)) throw ParameterError("Complex: empty box");
}

void Complex::setEdgeLength(double L) {
  if (!(L > 0.0)) throw ParameterError("Complex: edge length must be positive");
  edgeLength_ = L;
}

Vertex Complex::addVertex(const Vec3& p) {
  pos_.push_back(p);
  vtet_.push_back(kNoIndex);
  vbox_.push_back(boxMaskOf(p));
  vflags_.push_back(kAlive);
  vstamp_.push_back(0);
  vversion_.push_back(++version_);
  return Vertex(static_cast<Index>(pos_.size() - 1));
}

Tet Complex::addTet(const std::array<Index, 4>& v, Label label) {
  tv_.push_back(v);
  tn_.push_back({kNoIndex, kNoIndex, kNoIndex, kNoIndex});
  tlabel_.push_back(label);
  talive_.push_back(1);
  tfailed_.push_back(0);
  tfailedQuality_.push_back(0.0f);
  tstamp_.push_back(0);
  return Tet(static_cast<Index>(tv_.size() - 1));
}

std::uint8_t Complex::boxMaskOf(const Vec3& p) const {
  const double tol = 1e-9 * edgeLength_;
  std::uint8_t m = 0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(p[a] - box_.lo[a]) <= tol) m |= boxPlaneBit(a, false);
    if (std::abs(p[a] - box_.hi[a]) <= tol) m |= boxPlaneBit(a, true);
  }
  return m;
}

void Complex::buildAdjacency() {
  if (tv_.size() >= (std::size_t{1} << 30)) throw ParameterError("Complex: more than 2^30 tetrahedra");
  if (!matchFaces(tv_, pos_.size(), &talive_, tn_))
    throw InternalError("Complex: a face is shared by more than two tetrahedra");
  for (Index t = 0; t < tetCapacity(); ++t)
    if (talive_[t])
      for (Index v : tv_[t]) vtet_[v] = t;
  for (Index v = 0; v < vertexCapacity(); ++v) {
    if (!(vflags_[v] & kAlive)) continue;
    vbox_[v] = boxMaskOf(pos_[v]);
    if (vtet_[v] == kNoIndex) {
      vflags_[v] = 0;  // an unused vertex is dropped
      freeV_.push_back(v);
    } else {
      updateVertexFlags(Vertex(v));
    }
  }
}

std::uint32_t Complex::nextTetStamp() const {
  if (++tstampNow_ == 0) {  // wrapped: reset all stamps once every 2^32 queries
    std::fill(tstamp_.begin(), tstamp_.end(), 0u);
    tstampNow_ = 1;
  }
  return tstampNow_;
}

std::uint32_t Complex::nextVertexStamp() const {
  if (++vstampNow_ == 0) {
    std::fill(vstamp_.begin(), vstamp_.end(), 0u);
    vstampNow_ = 1;
  }
  return vstampNow_;
}

int Complex::localIndex(Tet t, Vertex v) const {
  const auto& tv = tv_[t.idx()];
  for (int i = 0; i < 4; ++i)
    if (tv[i] == v.idx()) return i;
  return -1;
}

void Complex::setLabel(Tet t, Label l) {
  if (tlabel_[t.idx()] == l) return;
  tlabel_[t.idx()] = l;
  for (Index v : tv_[t.idx()]) {
    updateVertexFlags(Vertex(v));
    vversion_[v] = ++version_;
  }
}

bool Complex::failedImprovementStands(Tet t) const {
  const std::uint64_t at = tfailed_[t.idx()];
  if (at == 0) return false;
  for (Index x : tv_[t.idx()])
    if (neighbourhoodVersion(Vertex(x)) >= at) return false;
  return true;
}

std::uint64_t Complex::neighbourhoodVersion(Vertex v) const {
  star(v, scratchTets_);
  std::uint64_t latest = vversion_[v.idx()];
  for (Tet t : scratchTets_)
    for (Index w : tv_[t.idx()]) latest = std::max(latest, vversion_[w]);
  return latest;
}

void Complex::setAllLabels(const std::vector<Label>& labels) {
  if (labels.size() != tv_.size()) throw InternalError("setAllLabels: one label per tetrahedron slot");
  for (Index t = 0; t < tetCapacity(); ++t)
    if (talive_[t]) tlabel_[t] = labels[t];
  for (Index v = 0; v < vertexCapacity(); ++v)
    if (vflags_[v] & kAlive) {
      updateVertexFlags(Vertex(v));
      vversion_[v] = ++version_;
    }
}

double Complex::quality(Tet t) const {
  const auto& v = tv_[t.idx()];
  return tetQuality(pos_[v[0]], pos_[v[1]], pos_[v[2]], pos_[v[3]]);
}

double Complex::volume(Tet t) const {
  const auto& v = tv_[t.idx()];
  return tetVolume(pos_[v[0]], pos_[v[1]], pos_[v[2]], pos_[v[3]]);
}

Vec3 Complex::barycentre(Tet t) const {
  const auto& v = tv_[t.idx()];
  return 0.25 * (pos_[v[0]] + pos_[v[1]] + pos_[v[2]] + pos_[v[3]]);
}

void Complex::star(Vertex v, std::vector<Tet>& out) const {
  out.clear();
  const Index seed = vtet_[v.idx()];
  if (seed == kNoIndex) return;
  const std::uint32_t s = nextTetStamp();
  out.push_back(Tet(seed));
  tstamp_[seed] = s;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Index t = out[k].idx();
    for (int i = 0; i < 4; ++i) {
      if (tv_[t][i] == v.idx()) continue;  // the face opposite v does not contain v
      const Index n = tn_[t][i];
      if (n >= 0 && tstamp_[n] != s) {
        tstamp_[n] = s;
        out.push_back(Tet(n));
      }
    }
  }
}

void Complex::adjacentVertices(Vertex v, std::vector<Vertex>& out) const {
  starAndNeighbours(v, scratchTets_, out);
}

void Complex::starAndNeighbours(Vertex v, std::vector<Tet>& st, std::vector<Vertex>& out) const {
  out.clear();
  star(v, st);
  const std::uint32_t s = nextVertexStamp();
  vstamp_[v.idx()] = s;
  for (Tet t : st)
    for (Index w : tv_[t.idx()])
      if (vstamp_[w] != s) {
        vstamp_[w] = s;
        out.push_back(Vertex(w));
      }
}

Tet Complex::findTetWithEdge(Vertex a, Vertex b) const {
  star(a, scratchTets_);
  for (Tet t : scratchTets_)
    if (localIndex(t, b) >= 0) return t;
  return Tet();
}

bool Complex::edgeRing(Vertex a, Vertex b, std::vector<Tet>& tets, std::vector<Vertex>& ring,
                       Tet seed) const {
  tets.clear();
  ring.clear();
  if (!seed.isValid()) seed = findTetWithEdge(a, b);
  if (!seed.isValid()) return false;

  // Orders the two vertices of t other than a, b so that (a, b, c, d) is positive.
  auto others = [&](Index t, int& lc, int& ld) {
    const int la = localIndex(Tet(t), a), lb = localIndex(Tet(t), b);
    int o[2], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != la && i != lb) o[n++] = i;
    lc = o[0];
    ld = o[1];
    if (permutationSign(la, lb, lc, ld) < 0) std::swap(lc, ld);
  };

  const Index t0 = seed.idx();
  int lc, ld;
  others(t0, lc, ld);
  tets.push_back(Tet(t0));
  ring.push_back(Vertex(tv_[t0][lc]));
  ring.push_back(Vertex(tv_[t0][ld]));
  Index t = t0;
  for (;;) {
    const Index nt = tn_[t][lc];  // across face (a, b, d)
    if (nt == t0) {
      ring.pop_back();  // back at the start: the last vertex repeats the first
      return true;
    }
    if (nt == kNoIndex) break;
    const Vertex d = ring.back();
    others(nt, lc, ld);
    // In nt the pair is (d, e): lc must be d's slot.
    if (tv_[nt][lc] != d.idx()) std::swap(lc, ld);
    tets.push_back(Tet(nt));
    ring.push_back(Vertex(tv_[nt][ld]));
    t = nt;
  }
  // Open fan: walk backwards from the seed across face (a, b, c0).
  std::vector<Tet> backTets;
  std::vector<Vertex> backRing;
  others(t0, lc, ld);
  t = t0;
  for (;;) {
    const Index pt = tn_[t][ld];  // across face (a, b, c)
    if (pt == kNoIndex) break;
    const Vertex c = Vertex(tv_[t][lc]);
    others(pt, lc, ld);
    if (tv_[pt][ld] != c.idx()) std::swap(lc, ld);  // in pt the pair is (x, c)
    backTets.push_back(Tet(pt));
    backRing.push_back(Vertex(tv_[pt][lc]));
    t = pt;
  }
  if (!backTets.empty()) {
    std::reverse(backTets.begin(), backTets.end());
    std::reverse(backRing.begin(), backRing.end());
    tets.insert(tets.begin(), backTets.begin(), backTets.end());
    ring.insert(ring.begin(), backRing.begin(), backRing.end());
  }
  return true;
}

int Complex::interfaceFaceCountAroundEdge(Vertex a, Vertex b, Tet seed) const {
  static thread_local std::vector<Tet> tets;
  static thread_local std::vector<Vertex> ring;
  if (!edgeRing(a, b, tets, ring, seed)) return 0;
  int count = 0;
  const bool closed = tets.size() == ring.size();
  for (std::size_t i = 0; i + 1 < tets.size(); ++i)
    count += label(tets[i]) != label(tets[i + 1]);
  if (closed && tets.size() > 1) count += label(tets.back()) != label(tets.front());
  return count;
}

std::uint8_t Complex::computeVertexFlags(Vertex v) const {
  std::vector<Tet>& st = scratchStar_;
  star(v, st);
  if (st.empty()) return 0;
  std::uint8_t flags = kAlive;
  const Label l0 = label(st[0]);
  bool mixed = false;
  for (Tet t : st) mixed |= label(t) != l0;
  if (!mixed) return flags;
  flags |= kInterface;

  // Same-label components of the star, connected through faces that contain v.
  const std::uint32_t s = nextTetStamp();
  int components = 0;
  std::vector<Index>& stack = scratchStack_;
  for (Tet t0 : st) {
    if (tstamp_[t0.idx()] == s) continue;
    ++components;
    stack.assign(1, t0.idx());
    tstamp_[t0.idx()] = s;
    while (!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        if (tv_[t][i] == v.idx()) continue;
        const Index n = tn_[t][i];
        if (n >= 0 && tstamp_[n] != s && tlabel_[n] == tlabel_[t]) {
          tstamp_[n] = s;
          stack.push_back(n);
        }
      }
    }
  }
  if (components >= 3) return flags | kJunction;

  // Junction edges from v: count interface faces per edge (each face is seen from both
  // of its tetrahedra, so an edge with k interface faces collects 2k).
  std::vector<std::pair<Index, int>>& counts = scratchCounts_;
  counts.clear();
  for (Tet t : st) {
    const int lv = localIndex(t, v);
    for (int i = 0; i < 4; ++i) {
      if (i == lv || !isInterfaceFace(t, i)) continue;
      for (int j = 0; j < 4; ++j) {
        if (j == i || j == lv) continue;
        const Index x = tv_[t.idx()][j];
        auto it = std::find_if(counts.begin(), counts.end(),
                               [x](const std::pair<Index, int>& c) { return c.first == x; });
        if (it == counts.end())
          counts.emplace_back(x, 1);
        else if (++it->second >= 6)
          return flags | kJunction;
      }
    }
  }
  return flags;
}

void Complex::updateVertexFlags(Vertex v) {
  vflags_[v.idx()] = computeVertexFlags(v);
}

Index Complex::allocTet() {
  if (!freeT_.empty()) {
    const Index t = freeT_.back();
    freeT_.pop_back();
    tfailed_[t] = 0;
    return t;
  }
  addTet({kNoIndex, kNoIndex, kNoIndex, kNoIndex}, 0);
  return tetCapacity() - 1;
}

void Complex::replaceTets(const std::vector<Tet>& old, const std::vector<TetSpec>& fresh,
                          std::vector<Tet>* created, FlagUpdate flags) {
  // 1. The cavity's boundary faces and who lies across them.
  const std::uint32_t s = nextTetStamp();
  for (Tet t : old) tstamp_[t.idx()] = s;
  boundaryFaces_.clear();
  for (Tet t : old) {
    for (int i = 0; i < 4; ++i) {
      const Index n = tn_[t.idx()][i];
      if (n >= 0 && tstamp_[n] == s) continue;
      int back = -1;
      if (n >= 0)
        for (int j = 0; j < 4; ++j)
          if (tn_[n][j] == t.idx()) back = j;
      const auto& f = kFaceVertex[i];
      const auto& tv = tv_[t.idx()];
      boundaryFaces_.push_back({sortedKey(tv[f[0]], tv[f[1]], tv[f[2]]), n, back});
    }
  }
  auto byKey = [](const FaceRecord& x, const FaceRecord& y) { return x.key < y.key; };
  std::sort(boundaryFaces_.begin(), boundaryFaces_.end(), byKey);

  // 2. Match the new tetrahedra's faces among themselves and against the boundary,
  //    before anything changes, so a malformed request leaves the complex untouched.
  newFaces_.clear();
  for (std::size_t k = 0; k < fresh.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const auto& f = kFaceVertex[i];
      const auto& v = fresh[k].v;
      newFaces_.push_back({sortedKey(v[f[0]], v[f[1]], v[f[2]]), static_cast<Index>(k), i});
    }
  std::sort(newFaces_.begin(), newFaces_.end(), byKey);
  // Box faces of the cavity may be re-triangulated (a split or collapse on the box), so
  // an unmatched new face is accepted when its three vertices share a box plane; every
  // inner boundary face must be matched exactly.
  auto onBoxPlane = [&](const std::array<Index, 3>& key) {
    return (vbox_[key[0]] & vbox_[key[1]] & vbox_[key[2]]) != 0;
  };
  std::size_t matchedInner = 0, innerBoundary = 0;
  for (const FaceRecord& f : boundaryFaces_) innerBoundary += f.tet >= 0;
  for (std::size_t k = 0; k < newFaces_.size();) {
    if (k + 1 < newFaces_.size() && newFaces_[k + 1].key == newFaces_[k].key) {
      if (k + 2 < newFaces_.size() && newFaces_[k + 2].key == newFaces_[k].key)
        throw InternalError("replaceTets: a new face is shared by three tetrahedra");
      k += 2;
      continue;
    }
    const auto it =
        std::lower_bound(boundaryFaces_.begin(), boundaryFaces_.end(), newFaces_[k], byKey);
    if (it != boundaryFaces_.end() && it->key == newFaces_[k].key) {
      matchedInner += it->tet >= 0;
    } else if (!onBoxPlane(newFaces_[k].key)) {
      throw InternalError("replaceTets: the new tetrahedra do not fill the cavity");
    }
    ++k;
  }
  if (matchedInner != innerBoundary)
    throw InternalError("replaceTets: the new tetrahedra leave a hole in the cavity");

  // 3. Commit: reuse the old slots first, in order, so results are deterministic.
  newSlots_.clear();
  for (std::size_t k = 0; k < fresh.size(); ++k)
    newSlots_.push_back(k < old.size() ? old[k].idx() : allocTet());
  for (std::size_t k = fresh.size(); k < old.size(); ++k) {
    talive_[old[k].idx()] = 0;
    freeT_.push_back(old[k].idx());
  }
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    const Index t = newSlots_[k];
    tv_[t] = fresh[k].v;
    tlabel_[t] = fresh[k].label;
    talive_[t] = 1;
    tn_[t] = {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  }
  for (std::size_t k = 0; k < newFaces_.size();) {
    const FaceRecord& f = newFaces_[k];
    const Index t = newSlots_[f.tet];
    if (k + 1 < newFaces_.size() && newFaces_[k + 1].key == f.key) {
      const Index u = newSlots_[newFaces_[k + 1].tet];
      tn_[t][f.face] = u;
      tn_[u][newFaces_[k + 1].face] = t;
      k += 2;
      continue;
    }
    const auto it = std::lower_bound(boundaryFaces_.begin(), boundaryFaces_.end(), f, byKey);
    if (it != boundaryFaces_.end() && it->key == f.key) {
      tn_[t][f.face] = it->tet;
      if (it->tet >= 0) tn_[it->tet][it->face] = t;
    }  // else a new box face: no neighbour
    ++k;
  }

  // 4. Back-references and flags of every vertex whose star changed.
  ++version_;
  for (Index t : newSlots_)
    for (Index v : tv_[t]) {
      vtet_[v] = t;
      vversion_[v] = version_;
    }
  if (flags != FlagUpdate::None) {
    const std::uint32_t vs = nextVertexStamp();
    for (Index t : newSlots_)
      for (Index v : tv_[t])
        if (vstamp_[v] != vs) {
          vstamp_[v] = vs;
          if (flags == FlagUpdate::All || (vflags_[v] & kInterface)) updateVertexFlags(Vertex(v));
        }
  }
  if (created)
    for (Index t : newSlots_) created->push_back(Tet(t));
}

void Complex::removeVertex(Vertex v) {
  vflags_[v.idx()] = 0;
  vtet_[v.idx()] = kNoIndex;
  freeV_.push_back(v.idx());
}

namespace {

// Interleaves the low 10 bits of x, y and z (x in the lowest position).
std::uint32_t interleave3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  auto spread = [](std::uint32_t a) {
    a &= 0x3ffu;
    a = (a | (a << 16)) & 0x030000ffu;
    a = (a | (a << 8)) & 0x0300f00fu;
    a = (a | (a << 4)) & 0x030c30c3u;
    a = (a | (a << 2)) & 0x09249249u;
    return a;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

std::uint32_t mortonCode(const Box& box, const Vec3& p) {
  std::uint32_t q[3];
  for (int a = 0; a < 3; ++a) {
    const double ext = box.hi[a] - box.lo[a];
    const double f = ext > 0.0 ? (p[a] - box.lo[a]) / ext : 0.0;
    q[a] = static_cast<std::uint32_t>(std::clamp(f, 0.0, 1.0) * 1023.0);
  }
  return interleave3(q[0], q[1], q[2]);
}

// New index of every alive element: in index order, or sorted by key (ties by index).
void assignOrder(std::vector<Index>& map, const std::vector<std::pair<std::uint32_t, Index>>& keyed) {
  Index next = 0;
  for (const auto& k : keyed) map[k.second] = next++;
}

}  // namespace

std::vector<Index> Complex::compact(Order order) {
  std::vector<Index> vmap(pos_.size(), kNoIndex), tmap(tv_.size(), kNoIndex);
  std::vector<std::pair<std::uint32_t, Index>> keyed;
  keyed.reserve(std::max(pos_.size(), tv_.size()));
  const bool spatial = order == Order::Spatial;
  for (Index v = 0; v < vertexCapacity(); ++v)
    if (vflags_[v] & kAlive) keyed.emplace_back(spatial ? mortonCode(box_, pos_[v]) : 0u, v);
  if (spatial) std::sort(keyed.begin(), keyed.end());
  assignOrder(vmap, keyed);
  const Index nv = static_cast<Index>(keyed.size());
  keyed.clear();
  for (Index t = 0; t < tetCapacity(); ++t) {
    if (!talive_[t]) continue;
    std::uint32_t code = 0;
    if (spatial) {
      const auto& v = tv_[t];
      code = mortonCode(box_, 0.25 * (pos_[v[0]] + pos_[v[1]] + pos_[v[2]] + pos_[v[3]]));
    }
    keyed.emplace_back(code, t);
  }
  if (spatial) std::sort(keyed.begin(), keyed.end());
  assignOrder(tmap, keyed);
  const Index nt = static_cast<Index>(keyed.size());

  keyed = {};  // released before the fresh arrays are made

  // Scatter into fresh arrays (a permutation cannot be applied in place in one sweep),
  // one array at a time: at most one fresh array lives beside the old ones, which bounds
  // the peak memory of a large mesh's compaction.
  auto permute = [](auto& array, const std::vector<Index>& map, Index size, auto&& valueAt) {
    std::remove_reference_t<decltype(array)> fresh(static_cast<std::size_t>(size));
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] != kNoIndex) fresh[static_cast<std::size_t>(map[i])] = valueAt(static_cast<Index>(i));
    array.swap(fresh);
  };
  permute(pos_, vmap, nv, [&](Index v) { return pos_[v]; });
  permute(vtet_, vmap, nv, [&](Index v) { return tmap[vtet_[v]]; });
  permute(vbox_, vmap, nv, [&](Index v) { return vbox_[v]; });
  permute(vflags_, vmap, nv, [&](Index v) { return vflags_[v]; });
  permute(vversion_, vmap, nv, [&](Index v) { return vversion_[v]; });
  permute(tv_, tmap, nt, [&](Index t) {
    std::array<Index, 4> q;
    for (int i = 0; i < 4; ++i) q[i] = vmap[tv_[t][i]];
    return q;
  });
  permute(tn_, tmap, nt, [&](Index t) {
    std::array<Index, 4> q;
    for (int i = 0; i < 4; ++i) q[i] = tn_[t][i] >= 0 ? tmap[tn_[t][i]] : kNoIndex;
    return q;
  });
  permute(tlabel_, tmap, nt, [&](Index t) { return tlabel_[t]; });
  vstamp_.assign(nv, 0);
  talive_.assign(nt, 1);
  tstamp_.assign(nt, 0);
  freeV_.clear();
  freeT_.clear();
  tfailed_.assign(nt, 0);
  tfailedQuality_.assign(nt, 0.0f);
  tstampNow_ = vstampNow_ = 0;
  return vmap;
}

}  // namespace dsc
