// Threads for the voxel passes, the forces and the relabelling, with results that do not
// depend on how many there are: work is cut into chunks whose boundaries depend only on
// the problem size and a grain, each chunk writes its own outputs, and whatever is
// combined across chunks is combined in chunk order. The workers (standard threads, one
// pool per process) live in Parallel.cxx.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iterator>
#include <vector>

#include "dsc/HugePages.h"

namespace dsc {

// The largest thread count accepted anywhere (CLI, ITK filter, Python).
inline constexpr int kMaxThreads = 4096;

// The worker count that `requested` threads means here: requested itself if > 0, else
// every core the process may use (its CPU affinity, as a batch scheduler sets it).
// Throws ParameterError if requested < 0 or > kMaxThreads. No more threads than cores run.
int resolveThreads(int requested);

// How many threads a loop actually runs on for `requested` (at most the cores).
int usableThreads(int requested);

// How many threads a loop started here runs on: the enclosing withThreads limit, or
// every core (at most the cores).
int currentThreads();

// Runs f with at most resolveThreads(threads) workers for every parallel loop inside it
// (nested calls keep the outer limit when they ask for 0). Exceptions thrown by f or by
// a loop body reach the caller.
void withThreads(int threads, const std::function<void()>& f);

// Calls body(chunk, begin, end) for the consecutive chunks [begin, end) of [0, n), each
// of `grain` items (the last may be shorter), in parallel and in no particular order.
void parallelChunks(std::size_t n, std::size_t grain,
                    const std::function<void(std::size_t chunk, std::size_t begin, std::size_t end)>& body);

// The number of chunks parallelChunks makes of n items.
inline std::size_t chunkCount(std::size_t n, std::size_t grain) {
  return grain == 0 ? 0 : (n + grain - 1) / grain;
}

// parallelChunks without the chunk index: for loops whose iterations write only their
// own outputs.
inline void parallelFor(std::size_t n, std::size_t grain,
                        const std::function<void(std::size_t begin, std::size_t end)>& body) {
  parallelChunks(n, grain, [&](std::size_t, std::size_t b, std::size_t e) { body(b, e); });
}

// What body(begin, end, out) appends to `out` for each chunk of [0, n), found in parallel
// and joined in chunk order: the list one serial walk over [0, n) would make.
template <class T, class Body>
std::vector<T> collectInChunks(std::size_t n, std::size_t grain, Body&& body) {
  std::vector<std::vector<T>> found(chunkCount(n, grain));
  parallelChunks(n, grain, [&](std::size_t chunk, std::size_t b, std::size_t e) { body(b, e, found[chunk]); });
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  std::vector<T> all;
  reserveOnHugePages(all, total);
  for (auto& f : found) {
    all.insert(all.end(), f.begin(), f.end());
    f = {};  // each chunk's list released as it is joined
  }
  return all;
}

// What body(begin, end) returns for each chunk of [0, n), computed in parallel, in chunk
// order: the parts of a reduction, to be joined in that order (sums whose last bit then
// depends on the chunks, never on the thread count). Each body works on its own locals
// and writes its part once.
template <class T, class Body>
std::vector<T> resultsInChunks(std::size_t n, std::size_t grain, Body&& body) {
  std::vector<T> parts(chunkCount(n, grain));
  parallelChunks(n, grain, [&](std::size_t chunk, std::size_t b, std::size_t e) { parts[chunk] = body(b, e); });
  return parts;
}

// Sorts `items` ascending: pieces sorted on all threads, then merged pairwise. For items
// whose equal values are indistinguishable (distinct pairs, plain numbers or tuples of
// them) the result is the one sorted sequence, whatever the pieces.
template <class T>
void sortOnThreads(std::vector<T>& items) {
  const std::size_t pieces = std::min<std::size_t>(static_cast<std::size_t>(currentThreads()), items.size() / 4096 + 1);
  if (pieces <= 1) {
    std::sort(items.begin(), items.end());
    return;
  }
  const auto at = [&](std::vector<T>& v, std::size_t k) { return v.begin() + static_cast<std::ptrdiff_t>(k); };
  std::vector<std::size_t> bound(pieces + 1);
  for (std::size_t k = 0; k <= pieces; ++k) bound[k] = items.size() * k / pieces;
  parallelFor(pieces, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) std::sort(at(items, bound[k]), at(items, bound[k + 1]));
  });
  std::vector<T> merged(items.size());
  for (std::size_t width = 1; width < pieces; width *= 2) {
    const std::size_t pairs = (pieces + 2 * width - 1) / (2 * width);
    parallelFor(pairs, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t q = begin; q < end; ++q) {
        const std::size_t lo = bound[2 * q * width], mid = bound[std::min(pieces, (2 * q + 1) * width)],
                          hi = bound[std::min(pieces, (2 * q + 2) * width)];
        std::merge(at(items, lo), at(items, mid), at(items, mid), at(items, hi), at(merged, lo));
      }
    });
    items.swap(merged);
  }
}

}  // namespace dsc
