// sortByIndex gives std::sort's order, for the short lists it hands to std::sort and the
// long ones it sorts by digits (indices up to 2^31 - 1, and lists whose indices share
// digits, where passes are skipped).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "HandleSort.h"

namespace {

std::vector<dsc::Tet> shuffledTets(std::size_t n, dsc::Index lo, dsc::Index hi, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_int_distribution<dsc::Index> index(lo, hi);
  std::vector<dsc::Tet> v;
  for (std::size_t i = 0; i < n; ++i) v.emplace_back(index(engine));
  return v;
}

}  // namespace

TEST(HandleSort, GivesTheOrderOfStdSort) {
  const dsc::Index top = 2147483647;
  struct Case {
    std::size_t n;
    dsc::Index lo, hi;
  };
  // Short and long lists; indices over the whole range, below 2^11 (one digit), within
  // one block of 2^22 (the top digit shared), and with repeats.
  for (const Case k : {Case{10, 0, top}, Case{511, 0, top}, Case{512, 0, top}, Case{5000, 0, top},
                       Case{3000, 0, 2047}, Case{3000, 4194304, 8388607}, Case{4000, 100, 120}}) {
    std::vector<dsc::Tet> v = shuffledTets(k.n, k.lo, k.hi, static_cast<unsigned>(k.n));
    std::vector<dsc::Tet> expected = v;
    std::sort(expected.begin(), expected.end());
    dsc::sortByIndex(v);
    EXPECT_EQ(v, expected) << k.n << " indices in " << k.lo << ".." << k.hi;
  }
}

TEST(HandleSort, EmptyAndSortedListsStayAsTheyAre) {
  std::vector<dsc::Vertex> none;
  dsc::sortByIndex(none);
  EXPECT_TRUE(none.empty());
  std::vector<dsc::Vertex> sorted;
  for (dsc::Index i = 0; i < 2000; ++i) sorted.emplace_back(3 * i);
  const std::vector<dsc::Vertex> before = sorted;
  dsc::sortByIndex(sorted);
  EXPECT_EQ(sorted, before);
}
