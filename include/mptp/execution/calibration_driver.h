/**
 * @file calibration_driver.h
 * @brief The calibration routine as a controller (issue 12 item 4): drives a
 *        robot through straight-line controls of the lengths and turns a
 *        roadmap uses — turn towards a random free point 0.3-3 m away, drive
 *        to it, turn to a random heading, stand still — and turns on the
 *        spot, steering on an external true pose (motion capture, or the
 *        simulator's ground truth), as a person with a joystick would.
 *
 * It knows the map (to pick targets a straight line reaches) and nothing
 * else: neither the robot's odometry nor any model. Each segment begins and
 * ends with the robot standing still for `settle_time`, which is how a
 * recording's segments are found again afterwards (mptp_calibrate --bag).
 *
 * Typical use, at the rate of the pose source:
 * @code
 *   auto driver = execution::CalibrationDriver::create(world, options);
 *   for (;;) {
 *     const auto step = driver->update(true_pose, time, yaw_rate);
 *     if (step.segment_begins) ...;  // record the start of a segment
 *     if (step.segment_ends) ...;    // and its end
 *     send(step.command);            // (v, w)
 *     if (step.finished || !step.status) break;
 *   }
 * @endcode
 */
#ifndef MPTP_EXECUTION_CALIBRATION_DRIVER_H
#define MPTP_EXECUTION_CALIBRATION_DRIVER_H

#include <Eigen/Core>
#include <cstdint>

#include "mptp/common/random.h"
#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {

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
  double phase_timeout = 60.0;          ///< [s] per turn or drive
  std::uint64_t seed = 1;
  /// Area the targets are drawn from (x0, y0, x1, y1) [m]; empty (all zero):
  /// the whole map.
  Eigen::Vector4d area = Eigen::Vector4d::Zero();
};

/// @brief Checks the options (kInputError saying which is wrong).
Status validateCalibrationRoutine(const CalibrationRoutineOptions& options);

/// @brief Observation stops: the robot placed (as a person would carry it
///        to surveyed spots) at a random range, viewing angle and bearing
///        from a random tag, standing while the camera takes frames, so
///        that the detection envelope is measured on both sides of every
///        limit.
struct ObservationStopOptions {
  int stops = 1500;
  int frames = 1;                  ///< per stop
  double max_range = 8.0;          ///< [m] drawn from [min_range, max_range]
  double min_range = 0.2;          ///< [m]
  double max_viewing_angle = 1.4;  ///< [rad] drawn from +-
  double max_bearing = 0.7;        ///< [rad] drawn from +-
  double clearance = 0.15;         ///< [m] beyond the robot radius, to walls
  /// After the standing frames, this many frames each from a pose displaced
  /// from the stop by a distance drawn from [0, max_displacement] in a random
  /// direction (heading kept): how the error's sharing fades with the view.
  int displaced_frames = 1;
  double max_displacement = 0.6;   ///< [m]
};

/**
 * @brief A pose displaced from `stop` by a distance drawn from [0,
 *        max_displacement] in a random direction, heading kept, free of the
 *        map's walls (kInfeasible after 50 draws); which tags it sees is the
 *        camera's business.
 */
Result<Eigen::Vector3d> displaceStop(const world::World& world, const Eigen::Vector3d& stop,
                                     const ObservationStopOptions& options, mptp::Random& rng);

/**
 * @brief Draws one stop: a free robot pose (x, y, heading) in line of sight
 *        of a random landmark at the drawn geometry. kInfeasible when 200
 *        draws find none (or the world has no landmark).
 */
Result<Eigen::Vector3d> drawObservationStop(const world::World& world, const ObservationStopOptions& options,
                                            mptp::Random& rng);

/// @brief One control step of the routine.
struct CalibrationStep {
  Eigen::Vector2d command = Eigen::Vector2d::Zero();  ///< (v [m/s], w [rad/s])
  bool segment_begins = false;  ///< this pose is a segment's start
  bool segment_ends = false;    ///< this pose is a segment's end
  bool ended_on_spot = false;   ///< the segment ended here is a turn on the spot
  bool begun_on_spot = false;   ///< the segment begun here is a turn on the spot (both may be set in one step)
  bool finished = false;        ///< all segments done; the command is zero
  Status status;                ///< kInfeasible (which segment, which phase) if stuck
};

/// @brief The routine's state machine.
class CalibrationDriver {
 public:
  /// @brief A driver on this map (kept by reference); kInputError on bad options.
  static Result<CalibrationDriver> create(const world::World& world, const CalibrationRoutineOptions& options);

  /**
   * @brief The next command from the true pose at `time` [s] (monotonic) and
   *        the measured yaw rate [rad/s] (to know the robot has stopped
   *        turning). After an error or the end it keeps commanding zero.
   */
  CalibrationStep update(const Eigen::Vector3d& true_pose, double time, double yaw_rate);

  int segmentsDone() const { return done_; }
  const CalibrationRoutineOptions& options() const { return options_; }

 private:
  enum class Phase { kSettleFirst, kStart, kTurnToTarget, kDrive, kTurnFinal, kTurnOnSpot, kSettle, kDone, kFailed };
  CalibrationDriver(const world::World& world, const CalibrationRoutineOptions& options);
  Status begin(const Eigen::Vector3d& pose);  ///< draws the next segment
  Status fail(const char* why);

  const world::World* world_;
  CalibrationRoutineOptions options_;
  Eigen::Vector4d area_;
  mptp::Random rng_;
  Phase phase_ = Phase::kSettleFirst;
  double phase_start_ = -1.0;
  int done_ = 0;
  bool on_spot_ = false;
  double heading_goal_ = 0.0;
  double final_heading_ = 0.0;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Status error_;
};

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_CALIBRATION_DRIVER_H
