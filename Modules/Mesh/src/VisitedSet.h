// Tables of element indices (or of edges, pairs of them) private to the calling thread:
// open addressing, no clearing between uses (each use has its own generation), a size
// that follows the use, not the complex. Traversals of the complex use them instead of
// marks stored in the complex, so that threads working on disjoint parts of one complex
// never write to shared state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "dsc/mesh/Handles.h"

namespace dsc {

// The hash of an element index that the tables and Complex::star's stack table use.
inline std::uint32_t indexHash(Index x) { return static_cast<std::uint32_t>(x) * 2654435761u; }
// The hash of an edge key (edgeKey), its high bits mixed as indexHash's are.
inline std::uint32_t indexHash(std::uint64_t x) {
  return static_cast<std::uint32_t>((x * 0x9E3779B97F4A7C15ull) >> 32);
}

// One key for the edge (a, b) whichever way round.
inline std::uint64_t edgeKey(Vertex a, Vertex b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a.idx(), b.idx()));
  const auto hi = static_cast<std::uint32_t>(std::max(a.idx(), b.idx()));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

// A value per key: an index (>= 0) or an edgeKey.
template <class Value, class Key = Index>
class IndexTable {
 public:
  // Starts an empty table.
  void clear() {
    count_ = 0;
    if (++now_ == 0) {  // the generation wrapped: stale entries could look current
      std::fill(gen_.begin(), gen_.end(), 0u);
      now_ = 1;
    }
  }

  // The value of x, added as `initial` if x is not in the table; *added tells.
  Value& find(Key x, const Value& initial, bool* added = nullptr) {
    if (2 * (count_ + 1) > key_.size()) grow();
    std::size_t i = slot(x);
    while (gen_[i] == now_ && key_[i] != x) i = (i + 1) & mask_;
    const bool fresh = gen_[i] != now_;
    if (fresh) {
      gen_[i] = now_;
      key_[i] = x;
      value_[i] = initial;
      ++count_;
    }
    if (added) *added = fresh;
    return value_[i];
  }

  bool contains(Key x) const {
    if (key_.empty()) return false;
    for (std::size_t i = slot(x); gen_[i] == now_; i = (i + 1) & mask_)
      if (key_[i] == x) return true;
    return false;
  }

 private:
  std::size_t slot(Key x) const { return (indexHash(x) >> 7) & mask_; }

  void grow() {
    std::vector<std::pair<Key, Value>> old;
    old.reserve(count_);
    for (std::size_t i = 0; i < key_.size(); ++i)
      if (gen_[i] == now_) old.emplace_back(key_[i], value_[i]);
    const std::size_t size = key_.empty() ? 256 : 2 * key_.size();
    key_.assign(size, 0);
    gen_.assign(size, 0u);
    value_.assign(size, Value());
    mask_ = size - 1;
    now_ = 1;
    count_ = 0;
    for (const auto& e : old) find(e.first, e.second);
  }

  std::vector<Key> key_;
  std::vector<std::uint32_t> gen_;
  std::vector<Value> value_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
  std::uint32_t now_ = 1;
};

// The set of elements one traversal has visited.
class VisitedSet {
 public:
  void clear() { table_.clear(); }
  // Adds x (>= 0); true if it was not in the set.
  bool insert(Index x) {
    bool added = false;
    table_.find(x, 0, &added);
    return added;
  }
  bool contains(Index x) const { return table_.contains(x); }

 private:
  IndexTable<std::uint8_t> table_;
};

}  // namespace dsc
