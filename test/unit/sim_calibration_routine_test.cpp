// Tests of the odometry calibration routine (sim::runCalibrationRoutine) and
// of the fit on what it records: segments of the asked kinds and lengths, no
// contact, the truth and the odometry recorded at the same instants; with the
// base's calibration errors and the gyro's noise and bias switched off the
// odometry error is only the physics' slip and the ticks' quantisation, and
// with the shipped errors the fit reports the wheels' mean radius error as the
// translation scale error it is.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mptp/belief/motion_calibration.h"
#include "mptp/common/angles.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/sim/calibration_routine.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {
namespace {

std::unique_ptr<BulletWorld> officeSim(SimOptions o) {
  auto w = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/office.yaml");
  EXPECT_TRUE(w.isOk()) << w.status().toString();
  o.dynamic_obstacles = false;
  auto sim = BulletWorld::create(*w, o);
  EXPECT_TRUE(sim.isOk()) << sim.status().toString();
  return std::move(sim.value());
}

/// The routine's segments, fitted.
Result<belief::MotionNoiseFit> routineFit(BulletWorld& sim, const CalibrationRoutineOptions& o) {
  auto run = runCalibrationRoutine(sim, o);
  if (!run) return run.status();
  std::vector<belief::OdometrySegment> segs;
  for (const auto& r : *run) segs.push_back({r.truth_start, r.truth_end, r.odom_start, r.odom_end, r.duration});
  return belief::fitMotionNoise(segs);
}

TEST(SimCalibrationRoutine, RecordsTheAskedSegmentsWithoutContact) {
  auto sim = officeSim(SimOptions{});
  CalibrationRoutineOptions o;
  o.segments = 30;
  o.seed = 4;
  auto run = runCalibrationRoutine(*sim, o);
  ASSERT_TRUE(run.isOk()) << run.status().toString();
  ASSERT_EQ(run->size(), 30u);
  int spots = 0;
  for (size_t i = 0; i < run->size(); ++i) {
    const RecordedSegment& s = (*run)[i];
    const double len = (s.truth_end.head<2>() - s.truth_start.head<2>()).norm();
    if (s.on_spot) {
      ++spots;
      EXPECT_LT(len, 0.02) << i;
    } else {
      // Reached its target to within the stopping distance.
      EXPECT_GT(len, o.min_length - 0.05) << i;
      EXPECT_LT(len, o.max_length + 0.05) << i;
    }
    if (i > 0) {
      EXPECT_EQ(s.truth_start, (*run)[i - 1].truth_end);
    }
    EXPECT_GT(s.duration, o.settle_time);
  }
  EXPECT_GT(spots, 0);
  EXPECT_LT(spots, 30);
  EXPECT_EQ(sim->contactCount(), 0);
}

TEST(SimCalibrationRoutine, WithoutErrorsTheOdometryIsNearlyExact) {
  SimOptions opt;
  opt.base.left_radius_error = opt.base.right_radius_error = opt.base.separation_error = 0.0;
  opt.encoders.gyro_noise = opt.encoders.gyro_bias_stddev = 0.0;
  auto sim = officeSim(opt);
  CalibrationRoutineOptions o;
  o.segments = 30;
  auto run = runCalibrationRoutine(*sim, o);
  ASSERT_TRUE(run.isOk()) << run.status().toString();
  for (const RecordedSegment& s : *run) {
    const double dt = (s.truth_end.head<2>() - s.truth_start.head<2>()).norm();
    const double dodo = (s.odom_end.head<2>() - s.odom_start.head<2>()).norm();
    EXPECT_NEAR(dodo, dt, 0.003 * dt + 0.002);
    const double th_t = mptp::wrapAngle(s.truth_end(2) - s.truth_start(2));
    const double th_o = mptp::wrapAngle(s.odom_end(2) - s.odom_start(2));
    EXPECT_NEAR(mptp::wrapAngle(th_o - th_t), 0.0, 0.002);
  }
}

TEST(SimCalibrationRoutine, TheFitReportsTheWheelsMeanRadiusErrorAsAScaleError) {
  // Both wheels 1 % larger than the driver's constant: the odometry reports
  // 1 / 1.01 of the distance, a scale error of -0.99 %.
  SimOptions opt;
  opt.base.left_radius_error = opt.base.right_radius_error = 0.01;
  auto sim = officeSim(opt);
  CalibrationRoutineOptions o;
  o.segments = 80;
  o.seed = 2;
  auto fit = routineFit(*sim, o);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->translation_scale_bias.excludesZero());
  EXPECT_NEAR(fit->translation_scale_bias.value, 1.0 / 1.01 - 1.0, 0.002);
}

TEST(SimCalibrationRoutine, TheFitReportsTheGyroBiasAsAHeadingDrift) {
  // A gyro whose residual bias is drawn with a 0.01 rad/s spread (seven
  // times the shipped one): the odometry heading drifts by it every second.
  SimOptions opt;
  opt.encoders.gyro_bias_stddev = 0.01;
  opt.seed = 5;
  auto sim = officeSim(opt);
  CalibrationRoutineOptions o;
  o.segments = 60;
  auto fit = routineFit(*sim, o);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  // The odometry was not restarted during the routine: one bias throughout.
  ASSERT_GT(std::abs(sim->gyroBias()), 5.0 * fit->heading_drift_rate.stddev);
  EXPECT_TRUE(fit->heading_drift_rate.excludesZero());
  EXPECT_NEAR(fit->heading_drift_rate.value, sim->gyroBias(), 4.0 * fit->heading_drift_rate.stddev + 1e-4);
}

}  // namespace
}  // namespace sim
}  // namespace mptp
