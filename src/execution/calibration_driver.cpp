#include "mptp/execution/calibration_driver.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mptp/common/angles.h"

namespace mptp {
namespace execution {

Status validateCalibrationRoutine(const CalibrationRoutineOptions& o) {
  if (o.segments < 1 || !(o.min_length > 0.0) || !(o.max_length >= o.min_length) || !(o.linear_speed > 0.0) ||
      !(o.angular_speed > 0.0) || !(o.on_spot_fraction >= 0.0 && o.on_spot_fraction <= 1.0) ||
      !(o.settle_time > 0.0) || !(o.clearance >= 0.0) || !(o.phase_timeout > 0.0))
    return Status::inputError(
        "calibration routine: needs segments >= 1, 0 < min_length <= max_length, positive speeds, settle_time "
        "and phase_timeout, clearance >= 0 and on_spot_fraction in [0, 1]");
  if (!o.area.isZero() && !(o.area(2) > o.area(0) && o.area(3) > o.area(1)))
    return Status::inputError("calibration routine: the area needs x1 > x0 and y1 > y0");
  return Status::ok();
}

Result<Eigen::Vector3d> drawObservationStop(const world::World& world, const ObservationStopOptions& o,
                                            mptp::Random& rng) {
  const std::vector<world::Landmark>& landmarks = world.landmarks();
  if (landmarks.empty()) return Status(StatusCode::kInfeasible, "observation stop: the world has no landmark");
  const double keep = world.robot().radius + o.clearance;
  for (int tries = 0; tries < 200; ++tries) {
    const size_t n = landmarks.size();
    const world::Landmark& lm = landmarks[std::min(n - 1, static_cast<size_t>(rng.uniform() * n))];
    const double r = rng.uniform(o.min_range, o.max_range);
    const double psi = rng.uniform(-o.max_viewing_angle, o.max_viewing_angle);
    const double phi = rng.uniform(-o.max_bearing, o.max_bearing);
    const Eigen::Vector2d p(lm.x + r * std::cos(lm.yaw + psi), lm.y + r * std::sin(lm.yaw + psi));
    if (!world.isPointFree(p, keep) || !world.hasLineOfSight(p, lm)) continue;
    return Eigen::Vector3d(p.x(), p.y(), mptp::wrapAngle(std::atan2(lm.y - p.y(), lm.x - p.x()) - phi));
  }
  return Status(StatusCode::kInfeasible, "observation stop: no free pose in line of sight found in 200 draws");
}

Result<Eigen::Vector3d> displaceStop(const world::World& world, const Eigen::Vector3d& stop,
                                     const ObservationStopOptions& o, mptp::Random& rng) {
  const double keep = world.robot().radius + o.clearance;
  for (int tries = 0; tries < 50; ++tries) {
    const double d = rng.uniform(0.0, o.max_displacement);
    const double a = rng.uniform(-mptp::kPi, mptp::kPi);
    const Eigen::Vector2d p = stop.head<2>() + d * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (!world.isPointFree(p, keep)) continue;
    return Eigen::Vector3d(p.x(), p.y(), stop(2));
  }
  return Status(StatusCode::kInfeasible, "observation stop: no free displaced pose found in 50 draws");
}

Result<CalibrationDriver> CalibrationDriver::create(const world::World& world,
                                                    const CalibrationRoutineOptions& options) {
  Status s = validateCalibrationRoutine(options);
  if (!s) return s;
  return CalibrationDriver(world, options);
}

CalibrationDriver::CalibrationDriver(const world::World& world, const CalibrationRoutineOptions& options)
    : world_(&world), options_(options), area_(options.area), rng_(options.seed) {
  if (area_.isZero()) {
    const world::OccupancyMap& m = world.map();
    area_ << m.origin().x(), m.origin().y(), m.origin().x() + m.width() * m.resolution(),
        m.origin().y() + m.height() * m.resolution();
  }
}

Status CalibrationDriver::fail(const char* why) {
  phase_ = Phase::kFailed;
  error_ = Status(StatusCode::kInfeasible, "calibration routine, segment " + std::to_string(done_) + ": " + why);
  return error_;
}

Status CalibrationDriver::begin(const Eigen::Vector3d& pose) {
  on_spot_ = rng_.uniform() < options_.on_spot_fraction;
  if (on_spot_) {
    heading_goal_ = mptp::wrapAngle(pose(2) + rng_.uniform(-mptp::kPi, mptp::kPi));
    phase_ = Phase::kTurnOnSpot;
    return Status::ok();
  }
  // A free target at a roadmap edge's length, reachable in a straight line.
  const double keep = world_->robot().radius + options_.clearance;
  bool found = false;
  for (int tries = 0; tries < 500 && !found; ++tries) {
    const double len = rng_.uniform(options_.min_length, options_.max_length);
    const double dir = rng_.uniform(-mptp::kPi, mptp::kPi);
    goal_ = pose.head<2>() + len * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    found = goal_.x() >= area_(0) && goal_.y() >= area_(1) && goal_.x() <= area_(2) && goal_.y() <= area_(3) &&
            world_->isSegmentFree(pose.head<2>(), goal_, keep);
  }
  if (!found) return fail("no free target within reach");
  const Eigen::Vector2d d = goal_ - pose.head<2>();
  heading_goal_ = std::atan2(d.y(), d.x());
  final_heading_ = rng_.uniform(-mptp::kPi, mptp::kPi);
  phase_ = Phase::kTurnToTarget;
  return Status::ok();
}

CalibrationStep CalibrationDriver::update(const Eigen::Vector3d& x, double time, double yaw_rate) {
  CalibrationStep step;
  // Phase changes happen within one call: the new phase's command is
  // computed from the same pose.
  for (int transitions = 0; transitions < 8; ++transitions) {
    if (phase_start_ < 0.0) phase_start_ = time;
    const double elapsed = time - phase_start_;
    auto next = [&](Phase p) {
      phase_ = p;
      phase_start_ = time;
    };
    switch (phase_) {
      case Phase::kDone:
        step.finished = true;
        return step;
      case Phase::kFailed:
        step.status = error_;
        return step;
      case Phase::kSettleFirst:
      case Phase::kSettle:
        if (elapsed < options_.settle_time) return step;  // standing still
        if (phase_ == Phase::kSettle) {
          step.segment_ends = true;
          step.ended_on_spot = on_spot_;
          ++done_;
          if (done_ >= options_.segments) {
            next(Phase::kDone);
            continue;
          }
        }
        next(Phase::kStart);
        continue;
      case Phase::kStart: {
        step.segment_begins = true;
        const Status s = begin(x);
        if (!s) {
          step.status = s;
          return step;
        }
        step.begun_on_spot = on_spot_;
        phase_start_ = time;
        continue;
      }
      case Phase::kTurnToTarget:
      case Phase::kTurnFinal:
      case Phase::kTurnOnSpot: {
        const double goal = phase_ == Phase::kTurnFinal ? final_heading_ : heading_goal_;
        const double err = mptp::wrapAngle(goal - x(2));
        if (std::abs(err) < 0.005 && std::abs(yaw_rate) < 0.02) {
          next(phase_ == Phase::kTurnToTarget ? Phase::kDrive : Phase::kSettle);
          continue;
        }
        if (elapsed > options_.phase_timeout) {
          step.status = fail(phase_ == Phase::kTurnToTarget ? "stuck turning towards the target"
                             : phase_ == Phase::kTurnFinal  ? "stuck turning at the target"
                                                            : "stuck turning on the spot");
          return step;
        }
        // Proportional, slowing into the target so it stops without overshoot.
        step.command << 0.0, std::clamp(3.0 * err, -options_.angular_speed, options_.angular_speed);
        return step;
      }
      case Phase::kDrive: {
        const Eigen::Vector2d d = goal_ - x.head<2>();
        const double along = std::cos(x(2)) * d.x() + std::sin(x(2)) * d.y();
        if (along < 0.005) {  // reached or passed it
          next(Phase::kTurnFinal);
          continue;
        }
        if (elapsed > options_.phase_timeout) {
          step.status = fail("stuck driving to the target");
          return step;
        }
        const double v = std::min(options_.linear_speed, 1.5 * along);
        const double bearing = mptp::wrapAngle(std::atan2(d.y(), d.x()) - x(2));
        const double w = d.norm() > 0.1 ? std::clamp(2.0 * bearing, -0.5, 0.5) : 0.0;
        step.command << v, w;
        return step;
      }
    }
  }
  return step;
}

}  // namespace execution
}  // namespace mptp
