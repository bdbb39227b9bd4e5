#include "mptp/sim/diff_drive.h"

#include <algorithm>
#include <cmath>

#include "mptp/common/angles.h"

namespace mptp {
namespace sim {

namespace {
double clampAbs(double x, double limit) { return std::clamp(x, -limit, limit); }
double approach(double from, double to, double max_delta) {
  return from + clampAbs(to - from, max_delta);
}
}  // namespace

DiffDrive::DiffDrive(const DiffDriveLimits& limits) : limits_(limits) {}

void DiffDrive::setCommand(const Twist& cmd) {
  command_.v = std::isfinite(cmd.v) ? clampAbs(cmd.v, limits_.max_linear_speed) : 0.0;
  command_.w = std::isfinite(cmd.w) ? clampAbs(cmd.w, limits_.max_angular_speed) : 0.0;
}

const Twist& DiffDrive::updateVelocity(double dt) {
  velocity_.v = approach(velocity_.v, command_.v, limits_.max_linear_accel * dt);
  velocity_.w = approach(velocity_.w, command_.w, limits_.max_angular_accel * dt);
  return velocity_;
}

void DiffDrive::reset() {
  command_ = Twist{};
  velocity_ = Twist{};
}

Eigen::Vector3d DiffDrive::integrate(const Eigen::Vector3d& pose, double v, double w, double dt) {
  const double th = pose(2);
  const double dth = w * dt;
  Eigen::Vector3d out = pose;
  if (std::abs(dth) < 1e-9) {
    // Straight line; second-order term keeps it consistent with the arc.
    const double mid = th + 0.5 * dth;
    out(0) += v * dt * std::cos(mid);
    out(1) += v * dt * std::sin(mid);
  } else {
    const double r = v / w;
    out(0) += r * (std::sin(th + dth) - std::sin(th));
    out(1) += -r * (std::cos(th + dth) - std::cos(th));
  }
  out(2) = mptp::wrapAngle(th + dth);
  return out;
}

}  // namespace sim
}  // namespace mptp
