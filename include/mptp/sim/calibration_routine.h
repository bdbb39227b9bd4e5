/**
 * @file calibration_routine.h
 * @brief The odometry calibration routine (issue 12 item 4): drives the
 *        simulated robot through straight-line controls of the lengths and
 *        turns a roadmap uses — turn towards a random free point, drive to
 *        it, turn to a random heading, stop — and turns on the spot, and
 *        records the true pose and the odometry pose at the start and end of
 *        each, as a person with a joystick and a motion-capture system would.
 *
 * It steers on the true pose (the motion capture), so where it ends up is
 * exactly known; what it records is what the odometry made of that motion.
 * Nothing here knows the planner's motion model: the fit is
 * belief::fitMotionNoise, in a tool that links both.
 */
#ifndef MPTP_SIM_CALIBRATION_ROUTINE_H
#define MPTP_SIM_CALIBRATION_ROUTINE_H

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/sim/bullet_world.h"

namespace mptp {
namespace sim {

/// @brief One recorded control: true and odometry poses at its ends.
struct RecordedSegment {
  Eigen::Vector3d truth_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_end = Eigen::Vector3d::Zero();
  double duration = 0.0;  ///< [s] sim time from start to end
  bool on_spot = false;   ///< a turn on the spot
};

/// @brief What the routine drives.
struct CalibrationRoutineOptions {
  int segments = 300;
  double min_length = 0.3;              ///< [m] straight part, as roadmap edges
  double max_length = 3.0;              ///< [m]
  double on_spot_fraction = 0.2;        ///< [-] of the segments that only turn
  double linear_speed = 0.3;            ///< [m/s] the executor's cruise speed
  double angular_speed = 1.0;           ///< [rad/s]
  double settle_time = 0.5;             ///< [s] standing still before each record
  double clearance = 0.15;              ///< [m] beyond the robot radius, to walls
  double phase_timeout = 60.0;          ///< [s] of sim time per turn or drive
  std::uint64_t seed = 1;
  /// Area the targets are drawn from (x0, y0, x1, y1) [m]; empty (all zero):
  /// the whole map.
  Eigen::Vector4d area = Eigen::Vector4d::Zero();
};

/**
 * @brief Runs the routine from the robot's current pose. kInfeasible (saying
 *        which segment and phase) if the robot gets stuck or no free target
 *        is found; the segments recorded so far are returned in `done`.
 */
Result<std::vector<RecordedSegment>> runCalibrationRoutine(BulletWorld& sim,
                                                           const CalibrationRoutineOptions& options,
                                                           std::vector<RecordedSegment>* done = nullptr);

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_CALIBRATION_ROUTINE_H
