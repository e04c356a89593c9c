#include "dsc/mesh/BlockPartition.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"

namespace dsc {

namespace {

enum : std::uint8_t { kUnknown = 0, kInside = 1, kOutside = 2 };

// Room an operation may need in the block's arena: an edge split makes as many new
// tetrahedra as the edge has around it, and no operation more.
constexpr Index kTetSlotsPerOperation = 256;

// Blocks per axis of a grid (before the shift's extra one): enough for thousands of
// voxels per axis at the default side, few enough that the per-block lists stay small.
constexpr int kMaxBlocksPerAxis = 64;

}  // namespace

void BlockPartition::assign(const Complex& c, double side, double shift) {
  const Box& box = c.box();
  // Along each axis a whole number of equal blocks near `side`; a shift adds a block.
  double sides[3];
  for (int a = 0; a < 3; ++a) {
    // At most kMaxBlocksPerAxis, whatever side is asked (a tiny or invalid one too). An
    // axis one to one and a half sides long gets two blocks, not one: a small volume's
    // grid then has blocks to run side by side.
    const double wanted = box.extent()[a] / side;
    const int whole =
        wanted >= 1.0 ? std::max(2, static_cast<int>(std::lround(std::min(wanted, double(kMaxBlocksPerAxis))))) : 1;
    sides[a] = box.extent()[a] / whole;
    blocks_[a] = whole + (shift > 0.0 ? 1 : 0);
  }
  const std::size_t n = static_cast<std::size_t>(c.vertexCapacity());
  owner_.resize(n);
  known_.assign(n, kUnknown);
  parallelFor(n, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3& p = c.position(Vertex(static_cast<Index>(i)));
      int b[3];
      for (int a = 0; a < 3; ++a)
        b[a] = std::clamp(static_cast<int>(std::floor((p[a] - box.lo[a]) / sides[a] + shift)), 0,
                          blocks_[a] - 1);
      owner_[i] = (b[2] * blocks_[1] + b[1]) * blocks_[0] + b[0];
    }
  });
}

void BlockPartition::fit(const Complex& c) {
  owner_.resize(static_cast<std::size_t>(c.vertexCapacity()), -1);
  known_.resize(static_cast<std::size_t>(c.vertexCapacity()), kUnknown);
}

bool BlockPartition::inside(const Complex& c, Vertex v, const std::vector<Tet>& star) {
  std::uint8_t& k = known_[v.idx()];
  if (k == kUnknown) {
    bool in = true;
    for (Tet t : star)
      for (Index w : c.tetVertices(t)) in = in && owner_[w] == owner_[v.idx()];
    k = in ? kInside : kOutside;
  }
  return k == kInside;
}

bool BlockPartition::inside(const Complex& c, Vertex v) {
  if (known_[v.idx()] != kUnknown) return known_[v.idx()] == kInside;
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  return inside(c, v, star);
}

void BlockPartition::adopt(Vertex v, int block) {
  owner_[v.idx()] = block;
  known_[v.idx()] = kInside;
}

bool BlockGuard::mayRead(const Complex& c, Tet t) {
  for (Index w : c.tetVertices(t))
    if (!mayMove(c, Vertex(w))) return false;
  return true;
}

bool BlockGuard::mayChange(const Complex& c, Tet t) {
  if (c.tetSlotsLeft() < kTetSlotsPerOperation || c.vertexSlotsLeft() < 1 || !mayRead(c, t)) return false;
  for (int i = 0; i < 4; ++i) {
    const Tet n = c.neighbour(t, i);
    if (!n.isValid()) continue;
    for (Index w : c.tetVertices(n))
      if (!mayMove(c, Vertex(w))) return false;
  }
  return true;
}

void runBlocks(Complex& c, BlockPartition& partition, const std::vector<int>& busy,
               std::vector<Complex::Arena>& arenas, const std::function<void(int, BlockGuard&)>& work,
               const std::vector<std::size_t>* weight) {
  partition.fit(c);  // the arenas' new vertex slots
  if (weight && weight->size() != busy.size()) throw InternalError("runBlocks: one weight per busy block expected");
  std::vector<std::size_t> order(busy.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (weight)
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return (*weight)[x] > (*weight)[y]; });
  parallelChunks(busy.size(), 1, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const int b = busy[order[i]];
      const Complex::ArenaScope scope(c, arenas[b]);
      BlockGuard guard{&partition, b, {}};
      work(b, guard);
    }
  });
  for (int b : busy) c.drainArena(arenas[b]);
}

std::vector<Vertex> visitInBlocks(Complex& c, double side, const std::vector<Vertex>& vertices,
                                  const std::function<bool(Vertex, BlockGuard&)>& visit,
                                  const std::function<void()>& afterGrid) {
  std::vector<Vertex> pending = vertices;
  BlockPartition partition;
  std::vector<std::vector<Vertex>> lists, left;
  std::vector<Complex::Arena> arenas;  // removed elements go there
  for (const double shift : kBlockGridShifts) {
    if (pending.empty()) break;
    partition.assign(c, side, shift);
    const std::size_t blocks = static_cast<std::size_t>(partition.blockCount());
    lists.assign(blocks, {});
    left.assign(blocks, {});
    arenas.resize(blocks);
    for (Vertex v : pending) lists[partition.owner(v)].push_back(v);
    std::vector<int> busy;
    std::vector<std::size_t> weight;
    for (std::size_t b = 0; b < blocks; ++b)
      if (!lists[b].empty()) {
        busy.push_back(static_cast<int>(b));
        weight.push_back(lists[b].size());
      }
    const auto visitBlock = [&](int b, BlockGuard& guard) {
      for (Vertex v : lists[b]) {
        if (!c.isAlive(v)) continue;
        if (!partition.inside(c, v) || !visit(v, guard)) left[b].push_back(v);
      }
    };
    runBlocks(c, partition, busy, arenas, visitBlock, &weight);
    pending.clear();
    for (int b : busy) pending.insert(pending.end(), left[b].begin(), left[b].end());
    std::sort(pending.begin(), pending.end());
    if (afterGrid) afterGrid();
  }
  return pending;
}

void DeferredRepair::sortUnique() {
  auto once = [](auto& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  once(seeds);
  once(smooth);
  once(tets);
}

}  // namespace dsc
