#include "mptp/sim/sim_clock.h"

#include <algorithm>
#include <cmath>

namespace mptp {
namespace sim {

SimClock::SimClock(double dt, double real_time_factor, int max_steps_per_call)
    : dt_(dt > 0.0 ? dt : 0.01), rtf_(real_time_factor), max_steps_(std::max(1, max_steps_per_call)) {}

void SimClock::start(double wall_now) {
  wall_origin_ = wall_now;
  steps_ = 0;
  dropped_ = 0;
}

int SimClock::stepsDue(double wall_now) {
  if (rtf_ <= 0.0) {
    steps_ += max_steps_;
    return max_steps_;
  }
  const double sim_target = (wall_now - wall_origin_) * rtf_;
  const long target = static_cast<long>(std::floor(sim_target / dt_ + 1e-9)) - dropped_;
  long due = std::max(0L, target - steps_);
  if (due > max_steps_) {
    dropped_ += due - max_steps_;
    due = max_steps_;
  }
  steps_ += due;
  return static_cast<int>(due);
}

double SimClock::nextStepWallTime() const {
  if (rtf_ <= 0.0) return wall_origin_;
  return wall_origin_ + static_cast<double>(steps_ + dropped_ + 1) * dt_ / rtf_;
}

}  // namespace sim
}  // namespace mptp
