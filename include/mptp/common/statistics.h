/**
 * @file statistics.h
 * @brief Summaries of repeated measurements for the benches and the Monte
 *        Carlo tools: median and quantiles; the normal quantile of an
 *        interval's confidence.
 */
#ifndef MPTP_COMMON_STATISTICS_H
#define MPTP_COMMON_STATISTICS_H

#include <vector>

namespace mptp {

/// @brief The q-quantile, q in [0, 1], linearly interpolated between order
///        statistics (the "type 7" rule of R and NumPy); NaN for no values.
double quantile(std::vector<double> values, double q);

/// @brief quantile(values, 0.5): the middle value, or the mean of the two
///        middle ones; NaN for no values.
double median(std::vector<double> values);

/// @brief z such that P(|N(0,1)| <= z) = confidence (two-sided), confidence
///        in (0, 1): 1.96 for 0.95, 3.29 for 0.999.
double twoSidedNormalQuantile(double confidence);

/// @brief P(X <= x) for X ~ chi^2(dof), dof >= 1 (the regularised lower
///        incomplete gamma function P(dof/2, x/2); series below, continued
///        fraction above a + 1; absolute error below 1e-12).
double chiSquareCdf(double x, int dof);

/// @brief The p-quantile of chi^2(dof), p in (0, 1), dof >= 1 (bisection on
///        chiSquareCdf to a relative 1e-12).
double chiSquareQuantile(double p, int dof);

}  // namespace mptp

#endif  // MPTP_COMMON_STATISTICS_H
