// Arrays reserved or resized on huge pages hold what plain reserving and resizing give them.
#include <gtest/gtest.h>

#include <vector>

#include "dsc/HugePages.h"

TEST(HugePages, ResizingKeepsTheElementsAndZeroesTheNewOnes) {
  // Large enough for the advice (16 MB), and small: both keep what they held.
  for (std::size_t n : {std::size_t{1000}, std::size_t{4} << 20}) {
    std::vector<float> v(37);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i) + 0.5f;
    dsc::resizeOnHugePages(v, n);
    ASSERT_EQ(v.size(), n);
    for (std::size_t i = 0; i < 37; ++i) EXPECT_EQ(v[i], static_cast<float>(i) + 0.5f);
    for (std::size_t i = 37; i < n; i += 4093) EXPECT_EQ(v[i], 0.0f) << i;
    EXPECT_EQ(v.back(), 0.0f);
    dsc::resizeOnHugePages(v, 10);  // shrinking keeps the front
    ASSERT_EQ(v.size(), 10u);
    EXPECT_EQ(v[9], 9.5f);
  }
}

TEST(HugePages, ReservingKeepsTheElementsAndTheSize) {
  std::vector<double> v = {1.5, 2.5, 3.5};
  dsc::reserveOnHugePages(v, std::size_t{3} << 20);  // 24 MB: advised
  ASSERT_EQ(v.size(), 3u);
  EXPECT_GE(v.capacity(), std::size_t{3} << 20);
  EXPECT_EQ(v, (std::vector<double>{1.5, 2.5, 3.5}));
  const double* data = v.data();
  dsc::reserveOnHugePages(v, 10);  // within the capacity: nothing moves
  EXPECT_EQ(v.data(), data);
}
