// triangulateRing, which skips the triangles whose sub-polygons already decide, fills the
// same table as the plain programme that measures every triangle: every best value and
// every apex, ties included; with a floor, the same wherever the best exceeds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "dsc/mesh/RingTriangulation.h"

namespace {

// Qualities for every triangle (i, k, j) of a polygon of up to kMaxRingPolygon vertices.
// Few distinct values where ties are wanted.
struct Qualities {
  std::vector<double> q;
  double operator()(int i, int k, int j) const {
    return q[static_cast<std::size_t>((i * dsc::kMaxRingPolygon + k) * dsc::kMaxRingPolygon + j)];
  }
};

Qualities randomQualities(unsigned seed, int levels) {
  std::mt19937 engine(seed);
  std::uniform_int_distribution<int> level(0, levels - 1);
  Qualities r;
  r.q.resize(static_cast<std::size_t>(dsc::kMaxRingPolygon * dsc::kMaxRingPolygon * dsc::kMaxRingPolygon));
  for (double& v : r.q) v = -0.2 + 1.2 * level(engine) / (levels - 1);  // some negative: inverted
  return r;
}

// Klincsek's programme measuring every triangle: the reference.
void plainProgramme(int last, const Qualities& quality, dsc::RingTriangulation& t) {
  for (int len = 2; len <= last; ++len)
    for (int i = 0; i + len <= last; ++i) {
      const int j = i + len;
      t.best[i][j] = -std::numeric_limits<double>::infinity();
      t.split[i][j] = -1;
      for (int k = i + 1; k < j; ++k) {
        double q = quality(i, k, j);
        if (k > i + 1) q = std::min(q, t.best[i][k]);
        if (j > k + 1) q = std::min(q, t.best[k][j]);
        if (q > t.best[i][j]) {
          t.best[i][j] = q;
          t.split[i][j] = k;
        }
      }
    }
}

}  // namespace

TEST(RingTriangulation, SkippedTrianglesChangeNoEntry) {
  long measured = 0, all = 0;
  for (unsigned seed = 1; seed <= 300; ++seed)
    for (int levels : {3, 7, 1000}) {
      const Qualities quality = randomQualities(seed, levels);
      for (int last = 2; last < dsc::kMaxRingPolygon; ++last) {
        dsc::RingTriangulation expected, got;
        plainProgramme(last, quality, expected);
        dsc::triangulateRing(
            last,
            [&](int i, int k, int j) {
              ++measured;
              return quality(i, k, j);
            },
            got);
        for (int len = 2; len <= last; ++len)
          for (int i = 0; i + len <= last; ++i) {
            const int j = i + len;
            all += len - 1;
            ASSERT_EQ(got.best[i][j], expected.best[i][j]) << "seed " << seed << " polygon " << i << ".." << j;
            ASSERT_EQ(got.split[i][j], expected.split[i][j]) << "seed " << seed << " polygon " << i << ".." << j;
          }
      }
    }
  EXPECT_LT(measured, all);  // the skipping does skip
}

TEST(RingTriangulation, AFloorKeepsEveryEntryAboveIt) {
  for (unsigned seed = 1; seed <= 300; ++seed)
    for (double floor : {-0.1, 0.2, 0.5, 0.8}) {
      const Qualities quality = randomQualities(seed, 11);
      for (int last = 2; last < dsc::kMaxRingPolygon; ++last) {
        dsc::RingTriangulation expected, got;
        plainProgramme(last, quality, expected);
        dsc::triangulateRing(last, quality, got, floor);
        for (int len = 2; len <= last; ++len)
          for (int i = 0; i + len <= last; ++i) {
            const int j = i + len;
            if (expected.best[i][j] > floor) {
              ASSERT_EQ(got.best[i][j], expected.best[i][j]) << "seed " << seed << " floor " << floor;
              ASSERT_EQ(got.split[i][j], expected.split[i][j]) << "seed " << seed << " floor " << floor;
            } else {
              ASSERT_LE(got.best[i][j], floor) << "seed " << seed << " floor " << floor;
            }
          }
      }
    }
}
