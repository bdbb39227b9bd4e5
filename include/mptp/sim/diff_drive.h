/**
 * @file diff_drive.h
 * @brief The TurtleBot 2 (Kobuki) differential-drive base of the simulator: a
 *        twist command (v, omega) limited in velocity and acceleration, and the
 *        exact unicycle integration of the resulting motion.
 */
#ifndef MPTP_SIM_DIFF_DRIVE_H
#define MPTP_SIM_DIFF_DRIVE_H

#include <Eigen/Core>

namespace mptp {
namespace sim {

/// @brief A planar twist: forward speed v [m/s] and yaw rate w [rad/s] (REP-103).
struct Twist {
  double v = 0.0;
  double w = 0.0;
};

/// @brief Velocity and acceleration limits of the base (config/sim.yaml `drive`).
struct DiffDriveLimits {
  double max_linear_speed = 0.5;    ///< |v| limit [m/s] (TurtleBot 2 safe maximum)
  double max_angular_speed = 1.9;   ///< |w| limit [rad/s]
  double max_linear_accel = 1.0;    ///< |dv/dt| limit [m/s^2] (also braking)
  double max_angular_accel = 3.0;   ///< |dw/dt| limit [rad/s^2]
  double command_timeout = 0.5;     ///< [s] of sim time without a command -> stop; 0 = never
};

/**
 * @brief Velocity-limited diff-drive base. The command is clamped to the speed
 *        limits; the actual velocity follows it at most at the acceleration
 *        limits (the Kobuki firmware / velocity smoother behaviour).
 */
class DiffDrive {
 public:
  explicit DiffDrive(const DiffDriveLimits& limits = DiffDriveLimits{});

  /// @brief Sets the commanded twist (clamped to the speed limits).
  void setCommand(const Twist& cmd);
  /// @brief Advances the actual velocity towards the command over dt [s].
  const Twist& updateVelocity(double dt);
  /// @brief Zeroes command and velocity.
  void reset();

  const Twist& command() const { return command_; }
  const Twist& velocity() const { return velocity_; }
  const DiffDriveLimits& limits() const { return limits_; }

  /// @brief Exact integration of constant (v, w) over dt from pose (x, y, theta):
  ///        a circular arc, or a straight line when |w| is ~0. Theta is wrapped.
  static Eigen::Vector3d integrate(const Eigen::Vector3d& pose, double v, double w, double dt);

 private:
  DiffDriveLimits limits_;
  Twist command_;
  Twist velocity_;
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_DIFF_DRIVE_H
