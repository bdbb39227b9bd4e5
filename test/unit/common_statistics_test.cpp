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

TEST(Statistics, ChiSquareQuantilesAndCdfMatchTables) {
  // Table values (Abramowitz and Stegun 26.4; chi^2(2) is exact: -2 ln(1 - p)).
  EXPECT_NEAR(mptp::chiSquareQuantile(0.95, 1), 3.841459, 1e-5);
  EXPECT_NEAR(mptp::chiSquareQuantile(0.025, 3), 0.2157953, 1e-6);
  EXPECT_NEAR(mptp::chiSquareQuantile(0.975, 3), 9.348404, 1e-5);
  EXPECT_NEAR(mptp::chiSquareQuantile(0.975, 10), 20.48318, 1e-4);
  EXPECT_NEAR(mptp::chiSquareQuantile(0.999, 2), -2.0 * std::log(0.001), 1e-8);
  EXPECT_NEAR(mptp::chiSquareQuantile(0.0005, 2), -2.0 * std::log(0.9995), 1e-10);
  EXPECT_NEAR(mptp::chiSquareCdf(3.841459, 1), 0.95, 1e-6);
  EXPECT_NEAR(mptp::chiSquareCdf(20.48318, 10), 0.975, 1e-6);
  EXPECT_DOUBLE_EQ(mptp::chiSquareCdf(0.0, 4), 0.0);
  EXPECT_DOUBLE_EQ(mptp::chiSquareCdf(-1.0, 4), 0.0);
}
