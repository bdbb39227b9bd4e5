// Medians and quantiles of the benches, and the normal quantile of an
// interval (common/statistics.h).
#include <gtest/gtest.h>

#include <cmath>

#include "mptp/common/statistics.h"

TEST(Statistics, MedianOfOddAndEvenCountsAndNoValues) {
  EXPECT_DOUBLE_EQ(mptp::median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(mptp::median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(mptp::median({})));
}

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{10.0, 0.0, 30.0, 20.0, 40.0};
  EXPECT_DOUBLE_EQ(mptp::quantile(v, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(mptp::quantile(v, 1.0), 40.0);
  EXPECT_DOUBLE_EQ(mptp::quantile(v, 0.25), 10.0);
  EXPECT_DOUBLE_EQ(mptp::quantile(v, 0.1), 4.0);
  EXPECT_TRUE(std::isnan(mptp::quantile(v, 1.5)));
}

TEST(Statistics, TwoSidedNormalQuantile) {
  EXPECT_NEAR(mptp::twoSidedNormalQuantile(0.95), 1.959963985, 1e-8);
  EXPECT_NEAR(mptp::twoSidedNormalQuantile(0.999), 3.290526731, 1e-8);
  EXPECT_NEAR(mptp::twoSidedNormalQuantile(0.6826894921), 1.0, 1e-8);
}
