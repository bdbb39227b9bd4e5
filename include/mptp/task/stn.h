/**
 * @file stn.h
 * @brief A simple temporal network (Dechter, Meiri & Pearl 1991) over the
 *        time points of a partial plan, as POPF keeps one (Coles et al. 2010):
 *        constraints t_j - t_i >= w and t_j - t_i <= w. The earliest schedule is
 *        the longest path from the origin (Bellman-Ford); a positive cycle means
 *        the network, and so the plan, cannot be scheduled.
 */
#ifndef MPTP_TASK_STN_H
#define MPTP_TASK_STN_H

#include <vector>

namespace mptp {
namespace task {

/// @brief One constraint t_to >= t_from + weight.
struct StnEdge {
  int from = 0;
  int to = 0;
  double weight = 0.0;
};

/// @brief Computes the earliest schedule of `num_points` time points (point 0
///        is the origin, fixed at 0; every point is >= 0) under `edges`.
/// @return false if the constraints are inconsistent (a positive cycle).
bool earliestSchedule(int num_points, const std::vector<StnEdge>& edges, std::vector<double>* earliest);

/// @brief t_j - t_i >= w.
inline StnEdge minDistance(int i, int j, double w) { return StnEdge{i, j, w}; }
/// @brief t_j - t_i <= w, i.e. t_i >= t_j - w.
inline StnEdge maxDistance(int i, int j, double w) { return StnEdge{j, i, -w}; }

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_STN_H
