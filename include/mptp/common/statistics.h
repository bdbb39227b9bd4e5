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

}  // namespace mptp

#endif  // MPTP_COMMON_STATISTICS_H
