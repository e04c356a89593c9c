// The set of elements one traversal has visited, private to the calling thread: an
// open-addressing table that needs no clearing between traversals (each one has its own
// generation). Traversals of the complex use it instead of marks stored in the complex,
// so that threads working on disjoint parts of one complex never write to shared state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Handles.h"

namespace dsc {

class VisitedSet {
 public:
  // Starts an empty set.
  void clear() {
    count_ = 0;
    if (++now_ == 0) {  // the generation wrapped: stale entries could look current
      std::fill(gen_.begin(), gen_.end(), 0u);
      now_ = 1;
    }
  }

  // Adds x (>= 0); true if it was not in the set.
  bool insert(Index x) {
    if (2 * (count_ + 1) > key_.size()) grow();
    std::size_t i = slot(x);
    while (gen_[i] == now_) {
      if (key_[i] == x) return false;
      i = (i + 1) & mask_;
    }
    gen_[i] = now_;
    key_[i] = x;
    ++count_;
    return true;
  }

  bool contains(Index x) const {
    if (key_.empty()) return false;
    for (std::size_t i = slot(x); gen_[i] == now_; i = (i + 1) & mask_)
      if (key_[i] == x) return true;
    return false;
  }

 private:
  std::size_t slot(Index x) const {
    return (static_cast<std::uint32_t>(x) * 2654435761u >> 7) & mask_;
  }

  void grow() {
    std::vector<Index> oldKey;
    oldKey.reserve(count_);
    for (std::size_t i = 0; i < key_.size(); ++i)
      if (gen_[i] == now_) oldKey.push_back(key_[i]);
    const std::size_t size = key_.empty() ? 256 : 2 * key_.size();
    key_.assign(size, 0);
    gen_.assign(size, 0u);
    mask_ = size - 1;
    now_ = 1;
    count_ = 0;
    for (Index x : oldKey) insert(x);
  }

  std::vector<Index> key_;
  std::vector<std::uint32_t> gen_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
  std::uint32_t now_ = 1;
};

}  // namespace dsc
