// Typed handles into the complex's element arrays. A handle is a 32-bit index with a
// type: a Vertex never compares with, or converts to, a Tet.
#pragma once

#include <cstdint>
#include <functional>

namespace dsc {

using Index = std::int32_t;
constexpr Index kNoIndex = -1;

template <class Tag>
class Handle {
 public:
  Handle() = default;
  explicit Handle(Index i) : idx_(i) {}
  Index idx() const { return idx_; }
  bool isValid() const { return idx_ >= 0; }
  friend bool operator==(Handle a, Handle b) { return a.idx_ == b.idx_; }
  friend bool operator!=(Handle a, Handle b) { return a.idx_ != b.idx_; }
  friend bool operator<(Handle a, Handle b) { return a.idx_ < b.idx_; }

 private:
  Index idx_ = kNoIndex;
};

using Vertex = Handle<struct VertexTag>;
using Tet = Handle<struct TetTag>;

// A phase label. Labels are small non-negative integers, 0 = darkest phase.
using Label = std::int32_t;

}  // namespace dsc
