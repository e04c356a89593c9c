// The labelled tetrahedral complex that tiles an axis-aligned box: the data structure of
// the Deformable Simplicial Complex.
//
// Storage is a set of flat attribute arrays indexed by typed handles:
//   vertices: position, one incident tetrahedron, box-plane mask, interface flags;
//   tetrahedra: four vertices (positively oriented), four face neighbours (the
//   tetrahedron across the face opposite local vertex i, or none on the box), a label.
// Edges and faces are implicit. Local operations go through replaceTets(), which keeps
// adjacency, vertex back-references and vertex flags current in the neighbourhood only.
// Deleted elements are marked and recycled through free lists; compact() renumbers
// between iterations. Handles are stable until compact().
//
// Threads: queries write no shared state, so any number of threads may query one
// complex while none modifies it. Local operations may also run on several threads at
// once when each works on its own part (no tetrahedron read by one is written by
// another) and takes new slots from its own Arena; see BlockPartition.h.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>

#include "dsc/mesh/FaceMatching.h"
#include "dsc/mesh/Geometry.h"
#include "dsc/mesh/Handles.h"

namespace dsc {

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  Vec3 extent() const { return hi - lo; }
  double volume() const { return extent().prod(); }
};

// Bits of Complex::boxMask(v): the box planes a vertex lies on; bit 2*axis is the low
// plane of that axis, bit 2*axis+1 the high one.
inline constexpr std::uint8_t boxPlaneBit(int axis, bool high) {
  return static_cast<std::uint8_t>(1u << (2 * axis + (high ? 1 : 0)));
}
// Axes a vertex may not move along, as a 3-bit mask, from its box-plane mask.
inline constexpr std::uint8_t fixedAxes(std::uint8_t boxMask) {
  return static_cast<std::uint8_t>(((boxMask & 0x03) ? 1 : 0) | ((boxMask & 0x0c) ? 2 : 0) |
                                   ((boxMask & 0x30) ? 4 : 0));
}


// A new tetrahedron for replaceTets().
struct TetSpec {
  std::array<Index, 4> v;
  Label label;
};

class Complex {
 public:
  enum VertexFlag : std::uint8_t {
    kAlive = 1,
    kInterface = 2,  // on a face between two labels
    kJunction = 4,   // three or more same-label components meet, or on a junction edge
  };

  Complex() = default;
  // An empty complex over a box; edgeLength is the target length L that scale-free
  // thresholds refer to. Fill it with addVertex/addTet and finish with buildAdjacency().
  Complex(const Box& box, double edgeLength);

  // --- construction ---
  Vertex addVertex(const Vec3& p);
  Tet addTet(const std::array<Index, 4>& v, Label label);
  // Face neighbours, vertex back-references, box masks and flags from scratch. O(n log n).
  void buildAdjacency();

  // --- sizes and iteration (indices include dead slots up to compact()) ---
  Index vertexCapacity() const { return static_cast<Index>(pos_.size()); }
  Index tetCapacity() const { return static_cast<Index>(tv_.size()); }
  Index vertexCount() const {
    return vertexCapacity() - static_cast<Index>(freeV_.size() + spareV_.size());
  }
  Index tetCount() const { return tetCapacity() - static_cast<Index>(freeT_.size()); }
  bool isAlive(Vertex v) const { return vflags_[v.idx()] & kAlive; }
  bool isAlive(Tet t) const { return talive_[t.idx()] != 0; }

  // --- attributes ---
  const Box& box() const { return box_; }
  double edgeLength() const { return edgeLength_; }
  // The target length L that scale-free thresholds refer to (> 0).
  void setEdgeLength(double L);
  const Vec3& position(Vertex v) const { return pos_[v.idx()]; }
  // Moves a vertex; its box mask stays (motion is constrained to its box planes). The
  // star this thread remembers for v stays valid: a move changes no tetrahedron.
  void setPosition(Vertex v, const Vec3& p) {
    pos_[v.idx()] = p;
    const std::uint64_t before = vversion_[v.idx()];
    vversion_[v.idx()] = version_.next();
    keepRememberedStar(v, before);
  }
  // Moves a vertex anywhere in the box and recomputes its box mask (used by collapses).
  void relocate(Vertex v, const Vec3& p) {
    pos_[v.idx()] = p;
    vversion_[v.idx()] = version_.next();
    vbox_[v.idx()] = boxMaskOf(p);
  }
  // A counter that grows whenever v moves, its star changes or a tetrahedron of it is
  // relabelled: a consumer that remembers it knows whether v's neighbourhood changed.
  std::uint64_t version(Vertex v) const { return vversion_[v.idx()]; }
  // The largest version over v and the vertices of its star. O(|star(v)|).
  std::uint64_t neighbourhoodVersion(Vertex v) const;
  std::uint64_t currentVersion() const { return version_.now(); }
  // A failed improvement of t, remembered until its surroundings change: true if t was
  // marked and no vertex of its vertices' stars changed since (O(4 stars)). New
  // tetrahedra and compact() clear the mark.
  void markFailedImprovement(Tet t) {
    tfailed_[t.idx()] = version_.now() + 1;
    tfailedQuality_[t.idx()] = static_cast<float>(quality(t));
  }
  bool failedImprovementStands(Tet t) const;
  // The quality t had when its improvement last failed, or -1 if it is not marked.
  double failedImprovementQuality(Tet t) const {
    return tfailed_[t.idx()] != 0 ? tfailedQuality_[t.idx()] : -1.0;
  }

  std::uint8_t boxMask(Vertex v) const { return vbox_[v.idx()]; }
  bool isBoxVertex(Vertex v) const { return vbox_[v.idx()] != 0; }
  bool isInterface(Vertex v) const { return vflags_[v.idx()] & kInterface; }
  bool isJunction(Vertex v) const { return vflags_[v.idx()] & kJunction; }
  Tet incidentTet(Vertex v) const { return Tet(vtet_[v.idx()]); }

  const std::array<Index, 4>& tetVertices(Tet t) const { return tv_[t.idx()]; }
  Vertex tetVertex(Tet t, int i) const { return Vertex(tv_[t.idx()][i]); }
  Tet neighbour(Tet t, int i) const { return Tet(tn_[t.idx()][i]); }
  Label label(Tet t) const { return tlabel_[t.idx()]; }
  // Relabelling changes the interface: flags of the four vertices are updated. O(stars).
  void setLabel(Tet t, Label l);
  // The same with the vertex flags left as they were, for a caller that relabels many
  // tetrahedra in a row: it asks hasMixedStar for the interface meanwhile and then
  // recomputes the flags of every vertex it touched with updateVertexFlags(vertices).
  // Until then the flags (and the validator) are behind the labels.
  void setLabelKeepingFlags(Tet t, Label l);
  // Whether the tetrahedra around v carry more than one label: what isInterface(v) will
  // say once the flags are recomputed. O(|star(v)|).
  bool hasMixedStar(Vertex v) const;
  // Sets every tetrahedron's label (indexed by tet index; dead slots ignored) and
  // recomputes all vertex flags. O(n).
  void setAllLabels(const std::vector<Label>& labels);
  int localIndex(Tet t, Vertex v) const;  // -1 if v is not a vertex of t

  // --- per-element geometry ---
  double quality(Tet t) const;
  // The axis-aligned bounding box of t.
  Box bounds(Tet t) const {
    const auto& v = tv_[t.idx()];
    Box b{pos_[v[0]], pos_[v[0]]};
    for (int i = 1; i < 4; ++i) {
      b.lo = b.lo.cwiseMin(pos_[v[i]]);
      b.hi = b.hi.cwiseMax(pos_[v[i]]);
    }
    return b;
  }
  double volume(Tet t) const;
  Vec3 barycentre(Tet t) const;
  // Face opposite local vertex i is an interface face (its neighbour has another label).
  bool isInterfaceFace(Tet t, int i) const {
    const Index n = tn_[t.idx()][i];
    return n >= 0 && tlabel_[n] != tlabel_[t.idx()];
  }

  // --- adjacency queries; results go into caller-owned vectors (cleared first) ---
  // Tetrahedra containing v. O(|star(v)|). Each thread remembers the stars it walked
  // last and returns one again, in the same order, while v's version is unchanged: the
  // repairs ask for the same stars many times between two changes.
  void star(Vertex v, std::vector<Tet>& out) const;
  // The same, walked from v's incident tetrahedron without the thread's memory (the
  // validator checks one against the other).
  void walkStar(Vertex v, std::vector<Tet>& out) const;
  // Vertices joined to v by an edge. O(|star(v)|).
  void adjacentVertices(Vertex v, std::vector<Vertex>& out) const;
  // Both of the above in one traversal.
  void starAndNeighbours(Vertex v, std::vector<Tet>& star, std::vector<Vertex>& nbrs) const;
  // Tetrahedra around edge (a, b) in rotational order with the ring vertices r such that
  // every (a, b, r[i], r[i+1]) is positive; a closed ring has tets.size() == ring.size(),
  // an open fan (edge on the box) ring.size() == tets.size() + 1. Returns false if (a, b)
  // is not an edge. seed, if valid, must contain a and b. O(|ring|) given a seed.
  bool edgeRing(Vertex a, Vertex b, std::vector<Tet>& tets, std::vector<Vertex>& ring,
                Tet seed = Tet()) const;
  // A tetrahedron containing both vertices, or an invalid handle.
  Tet findTetWithEdge(Vertex a, Vertex b) const;
  // Number of interface faces around edge (a, b); >= 3 makes it a junction edge.
  int interfaceFaceCountAroundEdge(Vertex a, Vertex b, Tet seed = Tet()) const;

  // --- the one mutation primitive ---
  // Replaces the tetrahedra `old` (a connected cavity) by `fresh`, which must fill the same
  // region with the same inner boundary faces (faces on the box may be re-triangulated;
  // new vertices must have been added, and moved vertices relocated, beforehand). Links faces, updates vertex back-references and
  // the flags of every vertex of the new tetrahedra. Geometry is the caller's to check.
  // Appends the handles of the new tetrahedra to `created` if given. O(cavity log cavity).
  // Which vertex flags to recompute, as the caller can guarantee:
  //   All: every vertex of the new tetrahedra;
  //   InterfaceOnly: those already on the interface (a collapse: the labels around a
  //     vertex off the interface can only disappear, so it stays off; the caller updates
  //     the surviving vertex itself);
  //   None: no flag changes (one label and the same vertices: edge and multi-face
  //     removal keep the interface faces around every vertex).
  enum class FlagUpdate { All, InterfaceOnly, None };
  void replaceTets(const std::vector<Tet>& old, const std::vector<TetSpec>& fresh,
                   std::vector<Tet>* created = nullptr, FlagUpdate flags = FlagUpdate::All);
  // The bisection of edge (a, b) at the new vertex m (added, at its position, by the
  // caller): every tetrahedron of `ring`, all those around the edge, becomes its half with
  // a replaced by m and then its half with b replaced by m. The complex then is exactly
  // what replaceTets(ring, those halves, nullptr, FlagUpdate::None) makes of it, slots and
  // order included; here the halves' neighbours are known without matching faces.
  // O(|ring|^2), |ring| being a handful.
  void bisectRing(const std::vector<Tet>& ring, Vertex a, Vertex b, Vertex m);
  // Removes a vertex that no tetrahedron uses any more (after a collapse).
  void removeVertex(Vertex v);
  // Recomputes the interface/junction flags of v from its star.
  void updateVertexFlags(Vertex v);
  // The same for distinct vertices, on all threads (each reads its star, writes its flags).
  void updateVertexFlags(const std::vector<Vertex>& vertices);

  // Renumbers vertices and tetrahedra densely. Index: in index order. Spatial: along a
  // Morton (Z-order) curve of the positions, so that the stars walked by the mesh
  // operations sit close in memory (on big meshes their cost is cache misses). Both
  // deterministic. Returns the old-to-new vertex map (kNoIndex for removed vertices).
  enum class Order { Index, Spatial };
  std::vector<Index> compact(Order order = Order::Index);

  // --- slots for operations on several threads ---
  // Free slots that one thread's operations take new elements from, and give removed
  // ones back to, while other threads work elsewhere in the complex. Filled and drained
  // on one thread, in a fixed order, so that element indices do not depend on the
  // thread count.
  struct Arena {
    std::vector<Index> tets;      // free tetrahedron slots
    std::vector<Index> vertices;  // vertex slots never used
    std::vector<Index> removed;   // vertices removed meanwhile
  };
  // Gives a at least `tets` tetrahedron and `vertices` vertex slots: free ones first,
  // then new ones at the end of the arrays. Not thread-safe.
  void fillArena(Arena& a, Index tets, Index vertices);
  // Returns a's slots to the complex. Not thread-safe.
  void drainArena(Arena& a);
  // While one lives, replaceTets(), addVertex() and removeVertex() on this thread take
  // and give slots through the arena (and throw InternalError when it runs out).
  class ArenaScope {
   public:
    ArenaScope(const Complex& c, Arena& a);
    ~ArenaScope();
    ArenaScope(const ArenaScope&) = delete;
    ArenaScope& operator=(const ArenaScope&) = delete;

   private:
    const Complex* previousOwner_;
    Arena* previous_;
  };
  // Tetrahedron and vertex slots left to this thread's operations on this complex (the
  // largest Index without an arena).
  Index tetSlotsLeft() const;
  Index vertexSlotsLeft() const;

  // Flags of v as a from-scratch computation would give them (used by the validator).
  std::uint8_t computeVertexFlags(Vertex v) const;
  // Box-plane mask that a position has (within a tolerance relative to L).
  std::uint8_t boxMaskOf(const Vec3& p) const;

 private:
  // The star this thread remembers for v at version `before`, if any, now holds for
  // v's current version.
  void keepRememberedStar(Vertex v, std::uint64_t before) const;
  Index allocTet();
  void freeTet(Index t);
  // Capacity for n elements in every array of the kind, grown by at least a quarter.
  void reserveTets(std::size_t n);
  void reserveVertices(std::size_t n);

  // A counter that threads may advance at once; copies take its value.
  class Counter {
   public:
    Counter() = default;
    Counter(const Counter& o) : value_(o.now()) {}
    Counter& operator=(const Counter& o) {
      value_.store(o.now(), std::memory_order_relaxed);
      return *this;
    }
    std::uint64_t now() const { return value_.load(std::memory_order_relaxed); }
    std::uint64_t next() { return value_.fetch_add(1, std::memory_order_relaxed) + 1; }

   private:
    std::atomic<std::uint64_t> value_{0};
  };

  // Names this complex's numbering for the stars each thread remembers (Complex.cxx): a
  // fresh value for every complex and copy and after every rebuild or renumbering, since
  // the vertex versions alone repeat across copies and compactions.
  class LayoutStamp {
   public:
    LayoutStamp() : value_(fresh()) {}
    LayoutStamp(const LayoutStamp&) : value_(fresh()) {}
    LayoutStamp& operator=(const LayoutStamp&) {
      value_ = fresh();
      return *this;
    }
    void renew() { value_ = fresh(); }
    std::uint64_t value() const { return value_; }

   private:
    static std::uint64_t fresh();
    std::uint64_t value_;
  };

  Box box_;
  double edgeLength_ = 1.0;
  LayoutStamp layout_;

  std::vector<Vec3> pos_;
  std::vector<Index> vtet_;
  std::vector<std::uint8_t> vbox_;
  std::vector<std::uint8_t> vflags_;
  std::vector<std::uint64_t> vversion_;
  Counter version_;
  std::vector<Index> freeV_;   // removed vertices (their slots are not reused)
  std::vector<Index> spareV_;  // vertex slots an arena left unused (reused first)

  std::vector<std::array<Index, 4>> tv_;
  std::vector<std::array<Index, 4>> tn_;
  std::vector<Label> tlabel_;
  std::vector<std::uint8_t> talive_;
  std::vector<std::uint64_t> tfailed_;  // markFailedImprovement's version, 0 = none
  std::vector<float> tfailedQuality_;   // and the tetrahedron's quality then
  std::vector<Index> freeT_;
};

}  // namespace dsc
