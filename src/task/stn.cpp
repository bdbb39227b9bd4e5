#include "mptp/task/stn.h"

#include <algorithm>

namespace mptp {
namespace task {

bool earliestSchedule(int num_points, const std::vector<StnEdge>& edges, std::vector<double>* earliest) {
  std::vector<double>& t = *earliest;
  t.assign(static_cast<size_t>(num_points), 0.0);
  // Longest paths from the origin with t >= 0 for every point: Bellman-Ford.
  // A consistent network settles within num_points rounds.
  const double tol = 1e-9;
  for (int round = 0; round <= num_points; ++round) {
    bool changed = false;
    for (const auto& e : edges) {
      const double v = t[static_cast<size_t>(e.from)] + e.weight;
      if (v > t[static_cast<size_t>(e.to)] + tol) {
        t[static_cast<size_t>(e.to)] = v;
        changed = true;
      }
    }
    if (!changed) return t[0] <= tol;  // the origin must stay at 0
  }
  return false;
}

}  // namespace task
}  // namespace mptp
