// Tables of element indices private to the calling thread: open addressing, no clearing
// between uses (each use has its own generation), a size that follows the use, not the
// complex. Traversals of the complex use them instead of marks stored in the complex,
// so that threads working on disjoint parts of one complex never write to shared state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "dsc/mesh/Handles.h"

namespace dsc {

// The hash of an element index that the tables and Complex::star's stack table use.
inline std::uint32_t indexHash(Index x) { return static_cast<std::uint32_t>(x) * 2654435761u; }

// A value per index.
template <class Value>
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

  // The value of x (>= 0), added as `initial` if x is not in the table; *added tells.
  Value& find(Index x, const Value& initial, bool* added = nullptr) {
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

  bool contains(Index x) const {
    if (key_.empty()) return false;
    for (std::size_t i = slot(x); gen_[i] == now_; i = (i + 1) & mask_)
      if (key_[i] == x) return true;
    return false;
  }

 private:
  std::size_t slot(Index x) const { return (indexHash(x) >> 7) & mask_; }

  void grow() {
    std::vector<std::pair<Index, Value>> old;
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

  std::vector<Index> key_;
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
