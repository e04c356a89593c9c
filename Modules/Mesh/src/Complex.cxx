#include "dsc/mesh/Complex.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>

#include "dsc/Error.h"
#include "dsc/HugePages.h"
#include "dsc/Parallel.h"
#include "VisitedSet.h"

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

// A face of the cavity or of the new tetrahedra in replaceTets(), by its sorted vertices.
struct FaceRecord {
  std::array<Index, 3> key;
  Index tet;
  int face;
};

// The arena of this thread's operations, and the complex it belongs to.
thread_local Complex::Arena* tArena = nullptr;
thread_local const Complex* tArenaOwner = nullptr;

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
  std::vector<Index>* spare = &spareV_;
  if (tArenaOwner == this) {
    if (tArena->vertices.empty()) throw InternalError("Complex: the arena has no vertex slot left");
    spare = &tArena->vertices;
  }
  if (!spare->empty()) {  // a slot that was never alive: no consumer holds data for it
    const Index v = spare->back();
    spare->pop_back();
    pos_[v] = p;
    vtet_[v] = kNoIndex;
    vbox_[v] = boxMaskOf(p);
    vflags_[v] = kAlive;
    vversion_[v] = version_.next();
    return Vertex(v);
  }
  reserveVertices(pos_.size() + 1);
  pos_.push_back(p);
  vtet_.push_back(kNoIndex);
  vbox_.push_back(boxMaskOf(p));
  vflags_.push_back(kAlive);
  vversion_.push_back(version_.next());
  return Vertex(static_cast<Index>(pos_.size() - 1));
}

namespace {

// A vector outgrowing its capacity doubles it. The element arrays grow by a quarter
// instead: the first deformation after a compaction takes its slots at the ends, and
// doubled arrays of tens of millions of tetrahedra would hold as many empty slots again
// (beside the old arrays while they are copied). The new storage is on huge pages: the
// copy touches all of it on this thread.
template <class Array>
void reserveGrowth(Array& a, std::size_t needed) {
  if (needed > a.capacity()) reserveOnHugePages(a, std::max(needed, a.capacity() + a.capacity() / 4 + 256));
}

}  // namespace

void Complex::reserveTets(std::size_t n) {
  reserveGrowth(tv_, n);
  reserveGrowth(tn_, n);
  reserveGrowth(tlabel_, n);
  reserveGrowth(talive_, n);
  reserveGrowth(tfailed_, n);
  reserveGrowth(tfailedQuality_, n);
}

void Complex::reserveVertices(std::size_t n) {
  reserveGrowth(pos_, n);
  reserveGrowth(vtet_, n);
  reserveGrowth(vbox_, n);
  reserveGrowth(vflags_, n);
  reserveGrowth(vversion_, n);
}

Tet Complex::addTet(const std::array<Index, 4>& v, Label label) {
  reserveTets(tv_.size() + 1);
  tv_.push_back(v);
  tn_.push_back({kNoIndex, kNoIndex, kNoIndex, kNoIndex});
  tlabel_.push_back(label);
  talive_.push_back(1);
  tfailed_.push_back(0);
  tfailedQuality_.push_back(0.0f);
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
  layout_.renew();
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

int Complex::localIndex(Tet t, Vertex v) const {
  const auto& tv = tv_[t.idx()];
  for (int i = 0; i < 4; ++i)
    if (tv[i] == v.idx()) return i;
  return -1;
}

void Complex::setLabel(Tet t, Label l) {
  if (tlabel_[t.idx()] == l) return;
  setLabelKeepingFlags(t, l);
  for (Index v : tv_[t.idx()]) updateVertexFlags(Vertex(v));
}

void Complex::setLabelKeepingFlags(Tet t, Label l) {
  if (tlabel_[t.idx()] == l) return;
  tlabel_[t.idx()] = l;
  for (Index v : tv_[t.idx()]) {
    const std::uint64_t before = vversion_[v];
    vversion_[v] = version_.next();
    keepRememberedStar(Vertex(v), before);  // a label changes no tetrahedron
  }
}

bool Complex::hasMixedStar(Vertex v) const {
  static thread_local std::vector<Tet> st;
  star(v, st);
  for (Tet t : st)
    if (tlabel_[t.idx()] != tlabel_[st[0].idx()]) return true;
  return false;
}

bool Complex::failedImprovementStands(Tet t) const {
  const std::uint64_t at = tfailed_[t.idx()];
  if (at == 0) return false;
  for (Index x : tv_[t.idx()])
    if (neighbourhoodVersion(Vertex(x)) >= at) return false;
  return true;
}

std::uint64_t Complex::neighbourhoodVersion(Vertex v) const {
  static thread_local std::vector<Tet> st;
  star(v, st);
  std::uint64_t latest = vversion_[v.idx()];
  for (Tet t : st)
    for (Index w : tv_[t.idx()]) latest = std::max(latest, vversion_[w]);
  return latest;
}

void Complex::setAllLabels(const std::vector<Label>& labels) {
  if (labels.size() != tv_.size()) throw InternalError("setAllLabels: one label per tetrahedron slot");
  for (Index t = 0; t < tetCapacity(); ++t)
    if (talive_[t]) tlabel_[t] = labels[t];
  // The versions in index order, then the flags on all threads (each vertex reads its
  // star and writes its own).
  for (Index v = 0; v < vertexCapacity(); ++v)
    if (vflags_[v] & kAlive) vversion_[v] = version_.next();
  parallelFor(static_cast<std::size_t>(vertexCapacity()), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
      if (vflags_[v] & kAlive) updateVertexFlags(Vertex(static_cast<Index>(v)));
  });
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

std::uint64_t Complex::LayoutStamp::fresh() {
  static std::atomic<std::uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

namespace {

constexpr std::size_t kSmallStar = 48;  // stars up to this size are walked on the stack and remembered

// The stars this thread walked last, one per slot of a table indexed by the vertex: the
// repairs ask for the same few stars again and again between changes. A star is valid
// while its vertex's version (bumped by every change of the star) and the complex's
// layout stamp are those it was walked at, and it then equals what the walk gives, in
// the same order. A move or a relabelling bumps the version but changes no tetrahedron:
// keepRememberedStar carries the star over.
struct StarMemo {
  static constexpr std::size_t kSlots = 16384;  // 3.5 MB per thread
  struct Slot {
    std::uint64_t layout = 0, version = 0;
    Index vertex = kNoIndex;
    std::uint32_t size = 0;
    Tet tets[kSmallStar];
    // Whether this is v's star as walked at that version of v and layout of the complex.
    bool holds(Index v, std::uint64_t atVersion, std::uint64_t atLayout) const {
      return vertex == v && version == atVersion && layout == atLayout;
    }
  };
  std::vector<Slot> slots = std::vector<Slot>(kSlots);
  Slot& at(Index v) { return slots[static_cast<std::size_t>(v) & (kSlots - 1)]; }
};

// The star of v from `seed` into `out`, in walkStar's order (breadth first, neighbours in
// face order), by a traversal that uses the thread's VisitedSet. It stops at the first
// tetrahedron t of that order with stop(t), and returns it; kNoIndex once the whole
// star is listed.
template <class Stop>
Index walkStarUntil(Index v, Index seed, const std::vector<std::array<Index, 4>>& tv,
                    const std::vector<std::array<Index, 4>>& tn, std::vector<Tet>& out, const Stop& stop) {
  static thread_local VisitedSet seen;
  seen.clear();
  out.assign(1, Tet(seed));
  seen.insert(seed);
  if (stop(seed)) return seed;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Index t = out[k].idx();
    for (int i = 0; i < 4; ++i) {
      if (tv[t][i] == v) continue;  // the face opposite v does not contain v
      const Index n = tn[t][i];
      if (n < 0 || !seen.insert(n)) continue;
      out.push_back(Tet(n));
      if (stop(n)) return n;
    }
  }
  return kNoIndex;
}

// The star of a vertex with more tetrahedra than Complex::star's stack table takes.
[[gnu::noinline]] void largeStar(Index v, Index seed, const std::vector<std::array<Index, 4>>& tv,
                                 const std::vector<std::array<Index, 4>>& tn, std::vector<Tet>& out) {
  walkStarUntil(v, seed, tv, tn, out, [](Index) { return false; });
}

StarMemo& threadStarMemo() {
  static thread_local StarMemo memo;
  return memo;
}

}  // namespace

void Complex::keepRememberedStar(Vertex v, std::uint64_t before) const {
  StarMemo::Slot& remembered = threadStarMemo().at(v.idx());
  if (remembered.holds(v.idx(), before, layout_.value())) remembered.version = vversion_[v.idx()];
}

void Complex::star(Vertex v, std::vector<Tet>& out) const {
  StarMemo::Slot& remembered = threadStarMemo().at(v.idx());
  const std::uint64_t version = vversion_[v.idx()];
  if (remembered.holds(v.idx(), version, layout_.value()) && vtet_[v.idx()] != kNoIndex) {
    out.assign(remembered.tets, remembered.tets + remembered.size);
    return;
  }
  walkStar(v, out);
  if (out.empty() || out.size() > kSmallStar) return;
  remembered.layout = layout_.value();
  remembered.version = version;
  remembered.vertex = v.idx();
  remembered.size = static_cast<std::uint32_t>(out.size());
  std::copy(out.begin(), out.end(), remembered.tets);
}

void Complex::walkStar(Vertex v, std::vector<Tet>& out) const {
  out.clear();
  const Index seed = vtet_[v.idx()];
  if (seed == kNoIndex) return;
  // Most stars have at most kSmallStar tetrahedra: a table on the stack holds them (half
  // full at most), and largeStar takes the others.
  constexpr std::size_t kSlots = 128;
  Index table[kSlots];
  std::fill(table, table + kSlots, kNoIndex);
  out.push_back(Tet(seed));
  table[(indexHash(seed) >> 9) & (kSlots - 1)] = seed;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Index t = out[k].idx();
    for (int i = 0; i < 4; ++i) {
      // The face opposite v does not contain v; its neighbour slot is not read (another
      // block may be writing it).
      if (tv_[t][i] == v.idx()) continue;
      const Index n = tn_[t][i];
      if (n < 0) continue;
      std::size_t h = (indexHash(n) >> 9) & (kSlots - 1);
      while (table[h] != kNoIndex && table[h] != n) h = (h + 1) & (kSlots - 1);
      if (table[h] == n) continue;
      if (out.size() == kSmallStar) return largeStar(v.idx(), seed, tv_, tn_, out);
      table[h] = n;
      out.push_back(Tet(n));
      // n is read after the tetrahedra before it in the list: its two rows load meanwhile.
      __builtin_prefetch(&tv_[n]);
      __builtin_prefetch(&tn_[n]);
    }
  }
}

void Complex::adjacentVertices(Vertex v, std::vector<Vertex>& out) const {
  static thread_local std::vector<Tet> st;
  starAndNeighbours(v, st, out);
}

void Complex::starAndNeighbours(Vertex v, std::vector<Tet>& st, std::vector<Vertex>& out) const {
  out.clear();
  star(v, st);
  static thread_local VisitedSet seen;
  seen.clear();
  seen.insert(v.idx());
  for (Tet t : st)
    for (Index w : tv_[t.idx()])
      if (seen.insert(w)) out.push_back(Vertex(w));
}

// The first tetrahedron of a's star, in the order star() lists it, that holds b. A
// remembered star is scanned; otherwise the walk stops there (a's star is about to
// change in most callers, so it is not remembered).
Tet Complex::findTetWithEdge(Vertex a, Vertex b) const {
  const StarMemo::Slot& remembered = threadStarMemo().at(a.idx());
  const Index seed = vtet_[a.idx()];
  if (seed == kNoIndex) return Tet();
  if (remembered.holds(a.idx(), vversion_[a.idx()], layout_.value())) {
    for (std::uint32_t k = 0; k < remembered.size; ++k)
      if (localIndex(remembered.tets[k], b) >= 0) return remembered.tets[k];
    return Tet();
  }
  static thread_local std::vector<Tet> walked;
  return Tet(walkStarUntil(a.idx(), seed, tv_, tn_, walked, [&](Index t) { return localIndex(Tet(t), b) >= 0; }));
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
  static thread_local std::vector<Tet> st;
  star(v, st);
  if (st.empty()) return 0;
  std::uint8_t flags = kAlive;
  const Label l0 = label(st[0]);
  bool mixed = false;
  for (Tet t : st) mixed |= label(t) != l0;
  if (!mixed) return flags;
  flags |= kInterface;

  // Same-label components of the star, connected through faces that contain v.
  static thread_local VisitedSet seen;
  seen.clear();
  int components = 0;
  static thread_local std::vector<Index> stack;
  for (Tet t0 : st) {
    if (!seen.insert(t0.idx())) continue;
    ++components;
    stack.assign(1, t0.idx());
    while (!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        if (tv_[t][i] == v.idx()) continue;
        const Index n = tn_[t][i];
        if (n >= 0 && tlabel_[n] == tlabel_[t] && seen.insert(n)) stack.push_back(n);
      }
    }
  }
  if (components >= 3) return flags | kJunction;

  // Junction edges from v: count interface faces per edge (each face is seen from both
  // of its tetrahedra, so an edge with k interface faces collects 2k).
  static thread_local std::vector<std::pair<Index, int>> counts;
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

void Complex::updateVertexFlags(const std::vector<Vertex>& vertices) {
  parallelFor(vertices.size(), 1024, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) updateVertexFlags(vertices[k]);
  });
}

Index Complex::allocTet() {
  std::vector<Index>& free = tArenaOwner == this ? tArena->tets : freeT_;
  if (!free.empty()) {
    const Index t = free.back();
    free.pop_back();
    tfailed_[t] = 0;
    return t;
  }
  if (tArenaOwner == this) throw InternalError("Complex: the arena has no tetrahedron slot left");
  addTet({kNoIndex, kNoIndex, kNoIndex, kNoIndex}, 0);
  return tetCapacity() - 1;
}

void Complex::freeTet(Index t) {
  talive_[t] = 0;
  (tArenaOwner == this ? tArena->tets : freeT_).push_back(t);
}

void Complex::fillArena(Arena& a, Index tets, Index vertices) {
  while (static_cast<Index>(a.tets.size()) < tets && !freeT_.empty()) {
    a.tets.push_back(freeT_.back());
    freeT_.pop_back();
  }
  if (static_cast<Index>(a.tets.size()) < tets)
    reserveTets(tv_.size() + static_cast<std::size_t>(tets) - a.tets.size());
  while (static_cast<Index>(a.tets.size()) < tets) {
    addTet({kNoIndex, kNoIndex, kNoIndex, kNoIndex}, 0);
    talive_.back() = 0;
    a.tets.push_back(tetCapacity() - 1);
  }
  while (static_cast<Index>(a.vertices.size()) < vertices && !spareV_.empty()) {
    a.vertices.push_back(spareV_.back());
    spareV_.pop_back();
  }
  if (static_cast<Index>(a.vertices.size()) < vertices)
    reserveVertices(pos_.size() + static_cast<std::size_t>(vertices) - a.vertices.size());
  while (static_cast<Index>(a.vertices.size()) < vertices) {
    pos_.push_back(Vec3::Zero());
    vtet_.push_back(kNoIndex);
    vbox_.push_back(0);
    vflags_.push_back(0);
    vversion_.push_back(0);
    a.vertices.push_back(vertexCapacity() - 1);
  }
}

void Complex::drainArena(Arena& a) {
  freeT_.insert(freeT_.end(), a.tets.rbegin(), a.tets.rend());
  spareV_.insert(spareV_.end(), a.vertices.rbegin(), a.vertices.rend());
  freeV_.insert(freeV_.end(), a.removed.begin(), a.removed.end());
  a.tets.clear();
  a.vertices.clear();
  a.removed.clear();
}

Complex::ArenaScope::ArenaScope(const Complex& c, Arena& a) : previousOwner_(tArenaOwner), previous_(tArena) {
  tArenaOwner = &c;
  tArena = &a;
}

Complex::ArenaScope::~ArenaScope() {
  tArenaOwner = previousOwner_;
  tArena = previous_;
}

Index Complex::tetSlotsLeft() const {
  return tArenaOwner == this ? static_cast<Index>(tArena->tets.size()) : std::numeric_limits<Index>::max();
}

Index Complex::vertexSlotsLeft() const {
  return tArenaOwner == this ? static_cast<Index>(tArena->vertices.size())
                             : std::numeric_limits<Index>::max();
}

void Complex::replaceTets(const std::vector<Tet>& old, const std::vector<TetSpec>& fresh,
                          std::vector<Tet>* created, FlagUpdate flags) {
  static thread_local std::vector<FaceRecord> boundaryFaces, newFaces;
  static thread_local std::vector<Index> newSlots;
  // 1. The cavity's boundary faces and who lies across them.
  static thread_local VisitedSet cavity;
  cavity.clear();
  for (Tet t : old) cavity.insert(t.idx());
  boundaryFaces.clear();
  for (Tet t : old) {
    for (int i = 0; i < 4; ++i) {
      const Index n = tn_[t.idx()][i];
      if (n >= 0 && cavity.contains(n)) continue;
      int back = -1;
      if (n >= 0)
        for (int j = 0; j < 4; ++j)
          if (tn_[n][j] == t.idx()) back = j;
      const auto& f = kFaceVertex[i];
      const auto& tv = tv_[t.idx()];
      boundaryFaces.push_back({sortedKey(tv[f[0]], tv[f[1]], tv[f[2]]), n, back});
    }
  }
  auto byKey = [](const FaceRecord& x, const FaceRecord& y) { return x.key < y.key; };
  std::sort(boundaryFaces.begin(), boundaryFaces.end(), byKey);

  // 2. Match the new tetrahedra's faces among themselves and against the boundary,
  //    before anything changes, so a malformed request leaves the complex untouched.
  newFaces.clear();
  for (std::size_t k = 0; k < fresh.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const auto& f = kFaceVertex[i];
      const auto& v = fresh[k].v;
      newFaces.push_back({sortedKey(v[f[0]], v[f[1]], v[f[2]]), static_cast<Index>(k), i});
    }
  std::sort(newFaces.begin(), newFaces.end(), byKey);
  // Box faces of the cavity may be re-triangulated (a split or collapse on the box), so
  // an unmatched new face is accepted when its three vertices share a box plane; every
  // inner boundary face must be matched exactly.
  auto onBoxPlane = [&](const std::array<Index, 3>& key) {
    return (vbox_[key[0]] & vbox_[key[1]] & vbox_[key[2]]) != 0;
  };
  std::size_t matchedInner = 0, innerBoundary = 0;
  for (const FaceRecord& f : boundaryFaces) innerBoundary += f.tet >= 0;
  for (std::size_t k = 0; k < newFaces.size();) {
    if (k + 1 < newFaces.size() && newFaces[k + 1].key == newFaces[k].key) {
      if (k + 2 < newFaces.size() && newFaces[k + 2].key == newFaces[k].key)
        throw InternalError("replaceTets: a new face is shared by three tetrahedra");
      k += 2;
      continue;
    }
    const auto it =
        std::lower_bound(boundaryFaces.begin(), boundaryFaces.end(), newFaces[k], byKey);
    if (it != boundaryFaces.end() && it->key == newFaces[k].key) {
      matchedInner += it->tet >= 0;
    } else if (!onBoxPlane(newFaces[k].key)) {
      throw InternalError("replaceTets: the new tetrahedra do not fill the cavity");
    }
    ++k;
  }
  if (matchedInner != innerBoundary)
    throw InternalError("replaceTets: the new tetrahedra leave a hole in the cavity");

  // 3. Commit: reuse the old slots first, in order, so results are deterministic.
  newSlots.clear();
  for (std::size_t k = 0; k < fresh.size(); ++k)
    newSlots.push_back(k < old.size() ? old[k].idx() : allocTet());
  for (std::size_t k = fresh.size(); k < old.size(); ++k) freeTet(old[k].idx());
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    const Index t = newSlots[k];
    tv_[t] = fresh[k].v;
    tlabel_[t] = fresh[k].label;
    talive_[t] = 1;
    tn_[t] = {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  }
  for (std::size_t k = 0; k < newFaces.size();) {
    const FaceRecord& f = newFaces[k];
    const Index t = newSlots[f.tet];
    if (k + 1 < newFaces.size() && newFaces[k + 1].key == f.key) {
      const Index u = newSlots[newFaces[k + 1].tet];
      tn_[t][f.face] = u;
      tn_[u][newFaces[k + 1].face] = t;
      k += 2;
      continue;
    }
    const auto it = std::lower_bound(boundaryFaces.begin(), boundaryFaces.end(), f, byKey);
    if (it != boundaryFaces.end() && it->key == f.key) {
      tn_[t][f.face] = it->tet;
      if (it->tet >= 0) tn_[it->tet][it->face] = t;
    }  // else a new box face: no neighbour
    ++k;
  }

  // 4. Back-references and flags of every vertex whose star changed.
  const std::uint64_t version = version_.next();
  for (Index t : newSlots)
    for (Index v : tv_[t]) {
      vtet_[v] = t;
      vversion_[v] = version;
    }
  if (flags != FlagUpdate::None) {
    // Each vertex once, in the order of first appearance.
    static thread_local VisitedSet seen;
    static thread_local std::vector<Index> touched;
    seen.clear();
    touched.clear();
    for (Index t : newSlots)
      for (Index v : tv_[t])
        if (seen.insert(v)) touched.push_back(v);
    for (Index v : touched)
      if (flags == FlagUpdate::All || (vflags_[v] & kInterface)) updateVertexFlags(Vertex(v));
  }
  if (created)
    for (Index t : newSlots) created->push_back(Tet(t));
}

void Complex::bisectRing(const std::vector<Tet>& ring, Vertex a, Vertex b, Vertex m) {
  // What the halves need of each old tetrahedron, read before any slot is reused.
  struct Old {
    std::array<Index, 4> v, nb;
    int la, lb;
    int across[4];  // the ring position of the neighbour across each face, or -1
    int back[4];    // for a neighbour outside the ring, its face towards this one
    Label label;
  };
  static thread_local std::vector<Old> old;
  static thread_local std::vector<Index> slots;
  const std::size_t n = ring.size();
  old.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const Index t = ring[q].idx();
    Old& o = old[q];
    o.v = tv_[t];
    o.nb = tn_[t];
    o.la = localIndex(ring[q], a);
    o.lb = localIndex(ring[q], b);
    o.label = tlabel_[t];
    for (int i = 0; i < 4; ++i) {
      o.across[i] = -1;
      o.back[i] = -1;
      const Index nb = o.nb[i];
      if (nb < 0) continue;
      if (i == o.la || i == o.lb) {  // the faces without a or b lead out of the ring
        for (int j = 0; j < 4; ++j)
          if (tn_[nb][j] == t) o.back[i] = j;
      } else {  // those with both lead to a tetrahedron of the ring
        for (std::size_t p = 0; p < n; ++p)
          if (ring[p].idx() == nb) o.across[i] = static_cast<int>(p);
        if (o.across[i] < 0) throw InternalError("bisectRing: the ring misses a tetrahedron around the edge");
      }
    }
  }
  // The slots as replaceTets gives them: the old ones in order, then new ones.
  slots.clear();
  for (std::size_t k = 0; k < 2 * n; ++k) slots.push_back(k < n ? ring[k].idx() : allocTet());
  // Half h of ring[q]: h = 0 has a replaced by m (it keeps b), h = 1 has b replaced.
  auto half = [&](std::size_t q, int h) { return slots[2 * q + static_cast<std::size_t>(h)]; };
  for (std::size_t q = 0; q < n; ++q) {
    const Old& o = old[q];
    for (int h = 0; h < 2; ++h) {
      const Index t = half(q, h);
      const int replaced = h == 0 ? o.la : o.lb, kept = h == 0 ? o.lb : o.la;
      tv_[t] = o.v;
      tv_[t][replaced] = m.idx();
      tlabel_[t] = o.label;
      talive_[t] = 1;
      for (int i = 0; i < 4; ++i) {
        Index nb = kNoIndex;
        if (i == kept) {
          nb = half(q, 1 - h);  // across (m, c, d), the other half
        } else if (i == replaced) {
          nb = o.nb[i];  // the old face without the replaced vertex, and who lies across it
          if (nb >= 0) tn_[nb][o.back[i]] = t;
        } else if (o.across[i] >= 0) {
          nb = half(static_cast<std::size_t>(o.across[i]), h);  // the same half of the ring neighbour
        }  // else a face on the box
        tn_[t][i] = nb;
      }
    }
  }
  const std::uint64_t version = version_.next();
  for (Index t : slots)
    for (Index v : tv_[t]) {
      vtet_[v] = t;
      vversion_[v] = version;
    }
}

void Complex::removeVertex(Vertex v) {
  vflags_[v.idx()] = 0;
  vtet_[v.idx()] = kNoIndex;
  (tArenaOwner == this ? tArena->removed : freeV_).push_back(v.idx());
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

using KeyedIndex = std::pair<std::uint32_t, Index>;

// keyOf(i) for the items of [0, n) that `take` accepts, in index order, found on all threads.
template <class Take, class Key>
std::vector<KeyedIndex> keyedItems(std::size_t n, Take&& take, Key&& keyOf) {
  return collectInChunks<KeyedIndex>(n, std::size_t{1} << 15,
                                     [&](std::size_t begin, std::size_t end, std::vector<KeyedIndex>& out) {
                                       for (std::size_t i = begin; i < end; ++i)
                                         if (take(i)) out.emplace_back(keyOf(i), static_cast<Index>(i));
                                     });
}

// New index of every alive element: its place in `keyed`.
void assignOrder(std::vector<Index>& map, const std::vector<KeyedIndex>& keyed) {
  parallelFor(keyed.size(), 1 << 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) map[keyed[k].second] = static_cast<Index>(k);
  });
}

}  // namespace

std::vector<Index> Complex::compact(Order order) {
  layout_.renew();
  std::vector<Index> vmap(pos_.size(), kNoIndex), tmap(tv_.size(), kNoIndex);
  const bool spatial = order == Order::Spatial;
  std::vector<KeyedIndex> keyed = keyedItems(
      pos_.size(), [&](std::size_t v) { return (vflags_[v] & kAlive) != 0; },
      [&](std::size_t v) { return spatial ? mortonCode(box_, pos_[v]) : 0u; });
  if (spatial) sortOnThreads(keyed);  // distinct pairs: one order
  assignOrder(vmap, keyed);
  const Index nv = static_cast<Index>(keyed.size());
  keyed = keyedItems(
      tv_.size(), [&](std::size_t t) { return talive_[t] != 0; },
      [&](std::size_t t) {
        if (!spatial) return 0u;
        const auto& v = tv_[t];
        return mortonCode(box_, 0.25 * (pos_[v[0]] + pos_[v[1]] + pos_[v[2]] + pos_[v[3]]));
      });
  if (spatial) sortOnThreads(keyed);  // distinct pairs: one order
  assignOrder(tmap, keyed);
  const Index nt = static_cast<Index>(keyed.size());

  keyed = {};  // released before the fresh arrays are made

  // Scatter into fresh arrays (a permutation cannot be applied in place in one sweep),
  // one array at a time: at most one fresh array lives beside the old ones, which bounds
  // the peak memory of a large mesh's compaction.
  auto permute = [](auto& array, const std::vector<Index>& map, Index size, auto&& valueAt) {
    std::remove_reference_t<decltype(array)> fresh;
    resizeOnHugePages(fresh, static_cast<std::size_t>(size));
    parallelFor(map.size(), 1 << 16, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (map[i] != kNoIndex) fresh[static_cast<std::size_t>(map[i])] = valueAt(static_cast<Index>(i));
    });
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
  talive_.assign(nt, 1);
  freeV_.clear();
  spareV_.clear();
  freeT_.clear();
  tfailed_.assign(nt, 0);
  tfailedQuality_.assign(nt, 0.0f);
  return vmap;
}

}  // namespace dsc
