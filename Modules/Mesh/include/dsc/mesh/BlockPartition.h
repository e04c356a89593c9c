// Which thread may change which part of the complex: the vertices are divided into
// spatial blocks, so that blocks run their moves and repairs on several threads at once
// with results that do not depend on the thread count.
//
// A vertex is inside its block when every vertex of its star has the block as owner. A
// block moves and smooths only vertices inside it, and replaces only tetrahedra whose
// vertices, and the vertices across whose faces, are inside it; every cavity it
// replaces then lies in stars of inside vertices, so all its vertices are the block's,
// and every tetrahedron it creates joins the block's vertices (an inside vertex stays
// inside). Hence no other block moves a vertex that shares a tetrahedron with one of this
// block's, or replaces such a tetrahedron: a block may read positions, labels and
// connectivity in the stars of all the vertices it owns, and the flags and versions of
// its own vertices. (Another block writes one neighbour slot of a tetrahedron across a
// face of its cavity: the slot of that face, which no traversal of a star of this
// block's vertices reads.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

class BlockPartition {
 public:
  // Gives every vertex the block of its position in a grid of boxes: along each axis a
  // whole number (1 to 64) of equal blocks whose side is nearest `side` (at least two
  // along an axis at least `side` long; one along a shorter axis), shifted by
  // `shift` (in [0, 1)) times that side (the shifted grid has one block more per axis,
  // the first and last shortened). O(vertices), parallel.
  void assign(const Complex& c, double side, double shift);
  // Makes room for vertices added since assign() (arena slots); they belong to no block
  // until adopted. Not thread-safe.
  void fit(const Complex& c);

  int blockCount() const { return blocks_[0] * blocks_[1] * blocks_[2]; }
  int owner(Vertex v) const { return owner_[v.idx()]; }

  // Whether v is inside its block, computed on first use in this partition. Call only on
  // the thread of v's block; `star`, if given, must be v's star.
  bool inside(const Complex& c, Vertex v);
  bool inside(const Complex& c, Vertex v, const std::vector<Tet>& star);

  // A vertex the block `block` created, with its star in the block (a split's).
  void adopt(Vertex v, int block);

 private:
  int blocks_[3] = {0, 0, 0};
  std::vector<std::int32_t> owner_;
  std::vector<std::uint8_t> known_;  // 0: not computed; kInside or kOutside
};

// Repair work that one block had to leave to a later partition or the serial pass.
struct DeferredRepair {
  std::vector<Vertex> seeds;   // vertices whose stars it could not repair
  std::vector<Vertex> smooth;  // vertices it could not smooth
  std::vector<Tet> tets;       // tetrahedra it could not improve, remove or split at
  bool empty() const { return seeds.empty() && smooth.empty() && tets.empty(); }
  void clear() {
    seeds.clear();
    smooth.clear();
    tets.clear();
  }
  // Adds each element still alive to the share of the block that owns it (a
  // tetrahedron: the owner of its first vertex); share(b) is block b's DeferredRepair.
  template <class Share>
  void handOut(const Complex& c, const BlockPartition& partition, Share&& share) const {
    for (Vertex v : seeds)
      if (c.isAlive(v)) share(partition.owner(v)).seeds.push_back(v);
    for (Vertex v : smooth)
      if (c.isAlive(v)) share(partition.owner(v)).smooth.push_back(v);
    for (Tet t : tets)
      if (c.isAlive(t)) share(partition.owner(c.tetVertex(t, 0))).tets.push_back(t);
  }
  void append(const DeferredRepair& o) {
    seeds.insert(seeds.end(), o.seeds.begin(), o.seeds.end());
    smooth.insert(smooth.end(), o.smooth.begin(), o.smooth.end());
    tets.insert(tets.end(), o.tets.begin(), o.tets.end());
  }
  // Each element once, in index order.
  void sortUnique();
};

// What the operations of one block may do, for repairAround(): move, smooth and read
// around the vertices inside it, change tetrahedra whose vertices (and the vertices
// across their faces) are inside it, with room in its arena for the new elements. What
// it had to leave goes to `deferred`.
struct BlockGuard {
  BlockPartition* partition = nullptr;
  int block = -1;
  DeferredRepair deferred;

  bool mayMove(const Complex& c, Vertex v) {
    return partition->owner(v) == block && partition->inside(c, v);
  }
  // The block owns t's four vertices (t was handed to it by the owner of one of them).
  bool owns(const Complex& c, Tet t) const {
    for (Index w : c.tetVertices(t))
      if (partition->owner(Vertex(w)) != block) return false;
    return true;
  }
  // The stars of t's vertices are the block's.
  bool mayRead(const Complex& c, Tet t);
  // mayRead, the vertices across t's faces are inside too (a multi-face removal's
  // cavity is their stars), and the arena has room.
  bool mayChange(const Complex& c, Tet t);
  void adopt(Vertex v) { partition->adopt(v, block); }
};

// The grids of the block passes, in order: the grid, then the grid shifted by 1/2, 1/4
// and 3/4 of a block (a vertex near the borders of one lies inside a block of another).
// What no grid takes runs on one thread after them, and on many cores that part decides:
// each grid takes some of it for one more pass over the partition.
inline constexpr double kBlockGridShifts[] = {0.0, 0.5, 0.25, 0.75};

// The defaults of the passes that run in blocks (deform, coarsen, improveQuality): the
// block side in edge lengths, and the least work (vertices) for which blocks are used.
inline constexpr double kDefaultBlockSide = 24.0;
inline constexpr std::size_t kMinBlockWork = 256;

// Runs work(b, guard) for each block b of `busy` on all threads, under its own guard and
// with arenas[b] as its arena (filled by the caller); then drains the arenas in the
// order of `busy`. `weight` (optional, one per entry of `busy`): the blocks start
// heaviest first, so that no thread is left with a heavy block at the end. The blocks
// are independent, so the order they run in changes no result (where blocks throw, the
// exception passed on is that of the first in this order).
void runBlocks(Complex& c, BlockPartition& partition, const std::vector<int>& busy,
               std::vector<Complex::Arena>& arenas, const std::function<void(int, BlockGuard&)>& work,
               const std::vector<std::size_t>* weight = nullptr);

// Fills a block's arena for `work` vertices and tetrahedra handed to it: room for the
// new elements of the operations around them, with a floor for small blocks.
inline void fillBlockArena(Complex& c, Complex::Arena& arena, std::size_t work) {
  const Index w = static_cast<Index>(work);
  c.fillArena(arena, 512 + 4 * w, 4 + w / 4);
}

// Calls visit(v, guard) for every vertex of `vertices` (in their order within each block)
// on the thread of its block, if it is inside its block, for the grids of blocks of
// side `side` (kBlockGridShifts); visit returns false, having changed nothing, to leave v
// to a later grid. Returns the vertices no grid took, in their order, for the caller
// to visit on its own thread. Visits may collapse but not create elements. afterGrid
// (optional) is called on this thread after each grid, for signs of life.
std::vector<Vertex> visitInBlocks(Complex& c, double side, const std::vector<Vertex>& vertices,
                                  const std::function<bool(Vertex, BlockGuard&)>& visit,
                                  const std::function<void()>& afterGrid = {});

}  // namespace dsc
