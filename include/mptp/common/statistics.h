/**
 * @file statistics.h
 * @brief Summaries of repeated measurements for the benches and the Monte
 *        Carlo tools: median and quantiles.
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

}  // namespace mptp

#endif  // MPTP_COMMON_STATISTICS_H
