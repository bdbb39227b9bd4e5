#include "mptp/sim/sim_hold.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mptp {
namespace sim {

bool SimHolds::hold(const std::string& who, double until, double wall_now) {
  if (!(until > 0.0)) {
    holds_.erase(who);
    return false;
  }
  const bool fresh = holds_.find(who) == holds_.end();
  holds_[who] = Hold{until, wall_now};
  return fresh;
}

bool SimHolds::allows(double t, double wall_now, std::vector<std::string>* dropped) {
  for (auto it = holds_.begin(); it != holds_.end();) {
    if (wall_now - it->second.renewed > timeout_) {
      if (dropped) dropped->push_back(it->first);
      it = holds_.erase(it);
      continue;
    }
    if (it->second.until < t - 1e-9) return false;
    ++it;
  }
  return true;
}

std::vector<float> scanRanges(const std::vector<Eigen::Vector2d>& hits, int rays, double fov) {
  rays = std::max(1, rays);
  std::vector<float> ranges(static_cast<size_t>(rays), std::numeric_limits<float>::infinity());
  for (const Eigen::Vector2d& p : hits) {
    const double a = std::atan2(p.y(), p.x());
    const int i = rays == 1 ? 0 : static_cast<int>(std::lround((a + 0.5 * fov) / fov * (rays - 1)));
    if (i < 0 || i >= rays) continue;
    ranges[static_cast<size_t>(i)] = static_cast<float>(p.norm());
  }
  return ranges;
}

}  // namespace sim
}  // namespace mptp
