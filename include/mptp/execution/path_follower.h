/**
 * @file path_follower.h
 * @brief Follows a sequence of waypoints (x, y, theta) by steering on the
 *        current pose *estimate* (issue 5): turn in place towards the next
 *        waypoint when the heading error is large, then drive with
 *        proportional heading control towards a look-ahead point on the
 *        straight segment (the planner's edges are straight lines), slowing
 *        down before waypoints that need a stop; optional final orientation
 *        alignment; blocked detection; optional local reactive avoidance.
 *
 * ROS-free and clock-free: every update() gets the estimate and the time, so
 * the same object runs in the ROS executor node and in Monte Carlo programs.
 */
#ifndef MPTP_EXECUTION_PATH_FOLLOWER_H
#define MPTP_EXECUTION_PATH_FOLLOWER_H

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mptp/common/status.h"

namespace mptp {
namespace execution {

/// @brief Parameters (config/path_follower.yaml documents units and defaults).
struct PathFollowerOptions {
  double max_linear_speed = 0.4;        ///< [m/s]
  double min_linear_speed = 0.05;       ///< floor while driving towards a waypoint [m/s]
  double max_angular_speed = 1.2;       ///< [rad/s]
  double min_angular_speed = 0.15;      ///< floor while turning in place [rad/s]
  double max_linear_accel = 0.8;        ///< ramp of the commanded speed [m/s^2]
  double decel = 0.5;                   ///< planned braking before stops [m/s^2]
  double heading_gain = 2.0;            ///< w = gain * heading error [1/s]
  double turn_in_place_threshold = 0.6; ///< |heading error| above which it stops and turns [rad]
  double drive_threshold = 0.15;        ///< |heading error| below which it drives again [rad]
  double lookahead = 0.4;               ///< look-ahead along the segment [m]
  double waypoint_tolerance = 0.15;     ///< intermediate waypoint reached within [m]
  double goal_tolerance = 0.08;         ///< final waypoint reached within [m]
  bool align_final_heading = true;      ///< turn to the final waypoint's theta at the end
  double yaw_tolerance = 0.08;          ///< final alignment tolerance [rad]
  double stuck_timeout = 8.0;           ///< no progress for this long -> blocked [s]
  double progress_distance = 0.05;      ///< distance gain that counts as progress [m]
  double progress_angle = 0.1;          ///< heading gain that counts as progress (turning) [rad]
  // Local reactive avoidance (used only when obstacle points are given).
  double robot_radius = 0.18;           ///< [m]
  double avoid_margin = 0.1;            ///< extra lateral clearance of the corridor ahead [m]
  double stop_distance = 0.1;           ///< gap ahead at which it stops [m]
  double slowdown_distance = 0.8;       ///< gap ahead at which slowing starts [m]
  double avoid_influence = 0.7;         ///< corridor depth that must be clear to steer that way [m]
  double avoid_angle_step = 0.1;        ///< resolution of the searched directions [rad]
  /// Largest deflection from the goal direction that starts an avoidance
  /// manoeuvre [rad] (during one, up to 90 degrees on the committed side): a
  /// wall or a closed door across the way is not circumvented (it stops in
  /// front: blocked, or a human door opens), a robot-sized obstacle is.
  double avoid_max_angle = 0.8;
  double avoid_release_time = 1.0;      ///< obstacle-free time before the side choice is dropped [s]
  // Static (map) obstacle points, when given separately: the planned path
  // already keeps clear of the walls, so they never deflect the robot; they
  // only stop it when its own footprint (radius + wall_margin) is about to
  // touch one (then it is blocked after stuck_timeout and the executor replans).
  double wall_margin = 0.03;            ///< lateral margin of the footprint swept ahead [m]
  double wall_stop_distance = 0.05;     ///< gap to a wall point ahead at which it stops [m]
  double wall_slowdown_distance = 0.3;  ///< gap to a wall point ahead at which it slows [m]
  /// Held up by an obstacle point (another robot, a closed door; not a wall)
  /// it waits instead of reporting kBlocked after stuck_timeout.
  bool wait_for_obstacles = true;
};

/// @brief Checks ranges; kInputError on the first bad value.
Status validatePathFollowerOptions(const PathFollowerOptions& options);
/// @brief Loads options from YAML (format: config/path_follower.yaml; every
///        key optional; unknown keys are errors).
Result<PathFollowerOptions> loadPathFollowerOptions(const std::string& path);
Result<PathFollowerOptions> parsePathFollowerOptions(const std::string& yaml_text,
                                                     const std::string& source_name);

/// @brief What the follower is doing.
enum class FollowStatus {
  kIdle,      ///< no path
  kRunning,   ///< following
  kReached,   ///< final waypoint (and heading, if aligning) reached; commands zero
  kBlocked,   ///< no progress for stuck_timeout; commands zero until a new path
};

/// @brief Name of a status ("running", ...).
const char* followStatusName(FollowStatus s);

/// @brief One control output.
struct FollowCommand {
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [rad/s]
  FollowStatus status = FollowStatus::kIdle;
};

class PathFollower {
 public:
  explicit PathFollower(const PathFollowerOptions& options = PathFollowerOptions{});

  /**
   * @brief Starts following `waypoints` (x [m], y [m], theta [rad]) from
   *        `start` (the current estimate), at time `now` [s]. Theta of an
   *        intermediate waypoint is ignored; the final one's is used when
   *        align_final_heading. kInputError for an empty path or non-finite values.
   */
  Status setPath(const std::vector<Eigen::Vector3d>& waypoints, const Eigen::Vector3d& start,
                 double now);
  /// @brief Stops following (status kIdle).
  void cancel();

  /**
   * @brief One control tick.
   * @param estimate the current pose estimate (map frame)
   * @param now time [s] (monotonic; sim time in simulation)
   * @param obstacles optional obstacle points in the robot frame (x ahead,
   *        y left) [m], e.g. a range scan; nullptr disables avoidance
   * @param static_points optional points of the static map (walls) in the
   *        robot frame, kept apart from `obstacles`: they never start an
   *        avoidance manoeuvre, they only stop the robot before its footprint
   *        touches them (wall_margin, wall_stop_distance)
   */
  FollowCommand update(const Eigen::Vector3d& estimate, double now,
                       const std::vector<Eigen::Vector2d>* obstacles = nullptr,
                       const std::vector<Eigen::Vector2d>* static_points = nullptr);

  FollowStatus status() const { return status_; }
  /// @brief Index of the waypoint being approached (== size() when done).
  size_t currentWaypoint() const { return index_; }
  /// @brief Since when [s] an obstacle point (not a wall) has held the robot
  ///        up without a break (wait_for_obstacles), or < 0 if it is not held.
  double heldSince() const { return held_since_; }
  /// @brief True if obstacle points (not walls) slowed the last command; a
  ///        kBlocked message then says "obstacle ahead".
  bool obstacleAhead() const { return obstacle_ahead_; }
  /// @brief Why it is blocked / what it does, for logs.
  const std::string& statusMessage() const { return message_; }
  const PathFollowerOptions& options() const { return options_; }

 private:
  FollowCommand stop(FollowStatus s, const std::string& why);
  /// Heading error to steer by (VFH-lite) and the speed factor from the gap ahead.
  /// Detour directions must also keep the footprint clear of `walls` (if given).
  double avoidance(const std::vector<Eigen::Vector2d>& pts, double goal_error, double* speed_factor,
                   const std::vector<Eigen::Vector2d>* walls);
  /// Speed factor in [0, 1] from the static points in the footprint swept straight ahead.
  double wallSpeedFactor(const std::vector<Eigen::Vector2d>& pts) const;
  /// Distance along direction phi (robot frame) to the first of `pts` in the
  /// footprint corridor (radius + wall_margin wide), up to `depth` [m].
  double wallGap(const std::vector<Eigen::Vector2d>& pts, double phi, double depth) const;
  void resetProgress(double now);

  PathFollowerOptions options_;
  std::vector<Eigen::Vector3d> waypoints_;
  Eigen::Vector3d segment_start_ = Eigen::Vector3d::Zero();
  size_t index_ = 0;
  FollowStatus status_ = FollowStatus::kIdle;
  std::string message_;
  bool turning_ = true;
  bool aligning_ = false;
  double last_time_ = 0.0;
  double last_v_ = 0.0;
  // progress monitoring
  double progress_time_ = 0.0;
  double best_distance_ = 0.0;
  double best_heading_error_ = 0.0;
  // avoidance state
  int avoid_side_ = 0;  ///< +1 steer left, -1 right, 0 none chosen
  double clear_since_ = 0.0;
  std::string blocker_;  ///< what slowed the last command, for statusMessage()
  bool obstacle_ahead_ = false;  ///< blocker_ names an obstacle
  double held_since_ = -1.0;
};

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_PATH_FOLLOWER_H
