/**
 * @file calibration_routine.h
 * @brief The odometry calibration routine (issue 12 item 4): drives the
 *        simulated robot through straight-line controls of the lengths and
 *        turns a roadmap uses — turn towards a random free point, drive to
 *        it, turn to a random heading, stop — and turns on the spot, and
 *        records the true pose and the odometry pose at the start and end of
 *        each, as a person with a joystick and a motion-capture system would.
 *
 * It steers on the true pose (the motion capture) with
 * execution::CalibrationDriver, the controller the ROS calibration launch
 * file runs too, so where it ends up is exactly known; what it records is
 * what the odometry made of that motion.
 * Nothing here knows the planner's motion model: the fit is
 * belief::fitMotionNoise, in a tool that links both.
 */
#ifndef MPTP_SIM_CALIBRATION_ROUTINE_H
#define MPTP_SIM_CALIBRATION_ROUTINE_H

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/execution/calibration_driver.h"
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

/// @brief What the routine drives (the options of execution::CalibrationDriver).
using CalibrationRoutineOptions = execution::CalibrationRoutineOptions;

/// @brief Called after every physics step (e.g. to capture camera frames).
using CalibrationStepObserver = std::function<void(BulletWorld& sim)>;

/**
 * @brief Runs the routine from the robot's current pose. kInfeasible (saying
 *        which segment and phase) if the robot gets stuck or no free target
 *        is found; the segments recorded so far are returned in `done`.
 */
Result<std::vector<RecordedSegment>> runCalibrationRoutine(BulletWorld& sim,
                                                           const CalibrationRoutineOptions& options,
                                                           std::vector<RecordedSegment>* done = nullptr,
                                                           const CalibrationStepObserver& observer = {});

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_CALIBRATION_ROUTINE_H
