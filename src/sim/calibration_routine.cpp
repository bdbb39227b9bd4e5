#include "mptp/sim/calibration_routine.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace sim {

namespace {

/// Turns on the spot to `heading` [rad], steering on the true heading.
bool turnTo(BulletWorld& sim, double heading, const CalibrationRoutineOptions& o) {
  const double dt = sim.options().time_step;
  for (double t = 0.0; t < o.phase_timeout; t += dt) {
    const double err = mptp::wrapAngle(heading - sim.groundTruth()(2));
    if (std::abs(err) < 0.005 && std::abs(sim.velocity().w) < 0.02) return true;
    // Proportional, slowing into the target so it stops without overshoot.
    const double w = std::clamp(3.0 * err, -o.angular_speed, o.angular_speed);
    sim.setCommand(Twist{0.0, w});
    sim.step(dt);
  }
  return false;
}

/// Drives to `goal`, steering on the true pose towards it.
bool driveTo(BulletWorld& sim, const Eigen::Vector2d& goal, const CalibrationRoutineOptions& o) {
  const double dt = sim.options().time_step;
  for (double t = 0.0; t < o.phase_timeout; t += dt) {
    const Eigen::Vector3d x = sim.groundTruth();
    const Eigen::Vector2d d = goal - x.head<2>();
    const double along = std::cos(x(2)) * d.x() + std::sin(x(2)) * d.y();
    if (along < 0.005) return true;  // reached or passed it
    const double v = std::min(o.linear_speed, 1.5 * along);
    const double bearing = mptp::wrapAngle(std::atan2(d.y(), d.x()) - x(2));
    const double w = d.norm() > 0.1 ? std::clamp(2.0 * bearing, -0.5, 0.5) : 0.0;
    sim.setCommand(Twist{v, w});
    sim.step(dt);
  }
  return false;
}

void settle(BulletWorld& sim, double seconds) {
  const double dt = sim.options().time_step;
  for (double t = 0.0; t < seconds; t += dt) {
    sim.setCommand(Twist{0.0, 0.0});
    sim.step(dt);
  }
}

}  // namespace

Result<std::vector<RecordedSegment>> runCalibrationRoutine(BulletWorld& sim,
                                                           const CalibrationRoutineOptions& o,
                                                           std::vector<RecordedSegment>* done) {
  if (o.segments < 1 || !(o.min_length > 0.0) || !(o.max_length >= o.min_length) ||
      !(o.linear_speed > 0.0) || !(o.angular_speed > 0.0) || !(o.on_spot_fraction >= 0.0 && o.on_spot_fraction <= 1.0))
    return Status::inputError("calibration routine: needs segments >= 1, 0 < min_length <= max_length, "
                              "positive speeds and on_spot_fraction in [0, 1]");
  const world::World& w = sim.world();
  Eigen::Vector4d area = o.area;
  if (area.isZero()) {
    const world::OccupancyMap& m = w.map();
    area << m.origin().x(), m.origin().y(), m.origin().x() + m.width() * m.resolution(),
        m.origin().y() + m.height() * m.resolution();
  }
  const double keep = w.robot().radius + o.clearance;
  mptp::Random rng(o.seed);
  std::vector<RecordedSegment> out;
  auto fail = [&](const std::string& why) -> Result<std::vector<RecordedSegment>> {
    if (done) *done = out;
    return Status(StatusCode::kInfeasible, "calibration routine, segment " + std::to_string(out.size()) + ": " + why);
  };
  settle(sim, o.settle_time);
  for (int i = 0; i < o.segments; ++i) {
    RecordedSegment s;
    s.on_spot = rng.uniform() < o.on_spot_fraction;
    s.truth_start = sim.groundTruth();
    s.odom_start = sim.odometry();
    const double t0 = sim.time();
    if (s.on_spot) {
      const double turn = rng.uniform(-mptp::kPi, mptp::kPi);
      if (!turnTo(sim, mptp::wrapAngle(s.truth_start(2) + turn), o)) return fail("stuck turning on the spot");
    } else {
      // A free target at a roadmap edge's length, reachable in a straight line.
      Eigen::Vector2d goal;
      bool found = false;
      for (int tries = 0; tries < 500 && !found; ++tries) {
        const double len = rng.uniform(o.min_length, o.max_length);
        const double dir = rng.uniform(-mptp::kPi, mptp::kPi);
        goal = s.truth_start.head<2>() + len * Eigen::Vector2d(std::cos(dir), std::sin(dir));
        found = goal.x() >= area(0) && goal.y() >= area(1) && goal.x() <= area(2) && goal.y() <= area(3) &&
                w.isSegmentFree(s.truth_start.head<2>(), goal, keep);
      }
      if (!found) return fail("no free target within reach");
      const Eigen::Vector2d d = goal - s.truth_start.head<2>();
      if (!turnTo(sim, std::atan2(d.y(), d.x()), o)) return fail("stuck turning towards the target");
      if (!driveTo(sim, goal, o)) return fail("stuck driving to the target");
      const double final_heading = rng.uniform(-mptp::kPi, mptp::kPi);
      if (!turnTo(sim, final_heading, o)) return fail("stuck turning at the target");
    }
    settle(sim, o.settle_time);
    s.truth_end = sim.groundTruth();
    s.odom_end = sim.odometry();
    s.duration = sim.time() - t0;
    out.push_back(s);
  }
  if (done) *done = out;
  return out;
}

}  // namespace sim
}  // namespace mptp
