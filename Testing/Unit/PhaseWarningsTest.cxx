// Phase bookkeeping: a result that lost a phase, or split one phase in two, says so.
#include <gtest/gtest.h>

#include "dsc/segmentation/PhaseWarnings.h"

TEST(PhaseWarnings, AnEmptyPhaseIsReportedWithItsEvidence) {
  std::vector<std::uint8_t> labels(10000, 0);
  for (std::size_t i = 0; i < 5000; ++i) labels[i] = 2;
  const auto w = dsc::phaseWarnings(labels, 3, {0.1, 0.4, 0.9}, 0.05);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("phase 1 holds 0 %"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("mean 0.400"), std::string::npos) << w[0];
}

TEST(PhaseWarnings, MeansCloserThanTheNoiseAreReported) {
  std::vector<std::uint8_t> labels(9000);
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<std::uint8_t>(i % 3);
  EXPECT_TRUE(dsc::phaseWarnings(labels, 3, {0.1, 0.5, 0.9}, 0.1).empty());
  const auto w = dsc::phaseWarnings(labels, 3, {0.1, 0.50, 0.52}, 0.1);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("phases 1 and 2"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("try 2 phases"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("a smaller alpha"), std::string::npos) << w[0];  // the other reading: a thin phase lost
  // Half a sigma is the bound: 0.4 sigma apart is reported, 0.6 is not.
  EXPECT_EQ(dsc::phaseWarnings(labels, 3, {0.1, 0.50, 0.54}, 0.1).size(), 1u);
  EXPECT_TRUE(dsc::phaseWarnings(labels, 3, {0.1, 0.50, 0.56}, 0.1).empty());
  EXPECT_TRUE(dsc::phaseWarnings(labels, 3, {}, 0.0).empty());  // probability maps: volumes only
}

// Over several million voxels (counted in chunks on all threads): a phase just below the
// bound, all of it in the last chunk, is reported with its share; one just above is not.
TEST(PhaseWarnings, ACountOverMillionsOfVoxelsIsExact) {
  std::vector<std::uint8_t> labels(3000000, 0);
  for (std::size_t i = 0; i < labels.size() / 2; ++i) labels[i] = 2;
  for (std::size_t i = labels.size() - 2999; i < labels.size(); ++i) labels[i] = 1;  // 0.09997 %
  const auto w = dsc::phaseWarnings(labels, 3, {0.1, 0.4, 0.9}, 0.05);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("phase 1 holds 0.1 %"), std::string::npos) << w[0];
  labels[labels.size() - 3000] = 1;
  labels[labels.size() - 3001] = 1;  // 0.10003 %
  EXPECT_TRUE(dsc::phaseWarnings(labels, 3, {0.1, 0.4, 0.9}, 0.05).empty());
}
