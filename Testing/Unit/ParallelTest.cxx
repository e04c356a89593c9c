// The worker pool: every chunk runs exactly once, whatever the thread count and however
// quickly loops follow each other (workers that wake late must not take chunks of a
// loop that has ended, nor be waited for), and the lowest failed chunk's exception
// reaches the caller.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dsc/Parallel.h"

namespace {

TEST(Parallel, EveryChunkRunsOnceInLoopsThatFollowQuickly) {
  for (int threads : {1, 2, 4}) {
    dsc::withThreads(threads, [&] {
      std::vector<int> runs(97);
      for (int loop = 0; loop < 20000; ++loop) {
        const std::size_t n = 1 + static_cast<std::size_t>(loop) % runs.size();
        dsc::parallelChunks(n, 1, [&](std::size_t chunk, std::size_t b, std::size_t e) {
          ASSERT_EQ(b, chunk);
          ASSERT_EQ(e, chunk + 1);
          ++runs[chunk];  // each chunk index is run by one thread in a loop
        });
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i], 1) << "loop " << loop << " chunk " << i;
        std::fill(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(n), 0);
      }
    });
  }
}

TEST(Parallel, TheLowestFailedChunksExceptionReachesTheCaller) {
  dsc::withThreads(2, [] {
    for (int loop = 0; loop < 200; ++loop) {
      try {
        dsc::parallelChunks(64, 1, [](std::size_t chunk, std::size_t, std::size_t) {
          if (chunk == 0 || chunk == 40) throw std::runtime_error(std::to_string(chunk));
        });
        FAIL() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "0");
      }
    }
    std::atomic<int> sum{0};  // the pool still works after the failures
    dsc::parallelFor(1000, 7, [&](std::size_t b, std::size_t e) { sum += static_cast<int>(e - b); });
    EXPECT_EQ(sum.load(), 1000);
  });
}

TEST(Parallel, NestedLoopsRunOnTheirCallingThread) {
  std::atomic<int> inner{0};
  dsc::withThreads(2, [&] {
    dsc::parallelFor(8, 1, [&](std::size_t, std::size_t) {
      dsc::parallelFor(10, 1, [&](std::size_t b, std::size_t e) { inner += static_cast<int>(e - b); });
    });
  });
  EXPECT_EQ(inner.load(), 80);
}

}  // namespace

TEST(Parallel, SortOnThreadsGivesTheSortedSequenceForAnyThreadCount) {
  // Pairs with many repeats (as the junction edges' are), more than one piece per thread.
  std::vector<std::pair<int, int>> items;
  unsigned x = 12345;
  for (int i = 0; i < 100000; ++i) {
    x = x * 1103515245u + 12345u;
    items.emplace_back(static_cast<int>((x >> 8) % 5000), static_cast<int>((x >> 20) % 3));
  }
  std::vector<std::pair<int, int>> expected = items;
  std::sort(expected.begin(), expected.end());
  for (const int threads : {1, 2, 3, 4, 7}) {
    std::vector<std::pair<int, int>> sorted = items;
    dsc::withThreads(threads, [&] { dsc::sortOnThreads(sorted); });
    EXPECT_EQ(sorted, expected) << threads << " threads";
  }
  const std::vector<std::pair<int, int>> ten(10, {1, 2});
  std::vector<std::pair<int, int>> few = ten, none;
  dsc::sortOnThreads(few);
  dsc::sortOnThreads(none);
  EXPECT_EQ(few, ten);
  EXPECT_TRUE(none.empty());
}

// A reduction's parts come back in chunk order, one per chunk, whatever the threads: a
// sum joined from them has the same last bit for any thread count.
TEST(Parallel, ResultsInChunksAreInChunkOrder) {
  const std::size_t n = 100003, grain = 1000;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = 1.0 / static_cast<double>(i + 1);
  double first = 0.0;
  for (const int threads : {1, 2, 4}) {
    std::vector<std::pair<std::size_t, double>> parts;
    dsc::withThreads(threads, [&] {
      parts = dsc::resultsInChunks<std::pair<std::size_t, double>>(n, grain, [&](std::size_t b, std::size_t e) {
        double s = 0.0;
        for (std::size_t i = b; i < e; ++i) s += values[i];
        return std::make_pair(b, s);
      });
    });
    ASSERT_EQ(parts.size(), dsc::chunkCount(n, grain));
    double sum = 0.0;
    for (std::size_t c = 0; c < parts.size(); ++c) {
      EXPECT_EQ(parts[c].first, c * grain);
      sum += parts[c].second;
    }
    if (threads == 1) first = sum;
    EXPECT_EQ(sum, first) << threads << " threads";
  }
  EXPECT_NEAR(first, std::log(static_cast<double>(n)) + 0.5772156649, 1e-4);
  EXPECT_TRUE((dsc::resultsInChunks<int>(0, 10, [](std::size_t, std::size_t) { return 1; })).empty());
}
