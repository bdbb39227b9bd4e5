/**
 * @file sim_options.h
 * @brief Parameters of the simulator core (sim::BulletWorld), as documented in
 *        config/sim.yaml, and their strict YAML loader.
 */
#ifndef MPTP_SIM_SIM_OPTIONS_H
#define MPTP_SIM_SIM_OPTIONS_H

#include <cstdint>
#include <string>

#include "mptp/common/status.h"
#include "mptp/sim/base_odometry.h"
#include "mptp/sim/diff_drive.h"
#include "mptp/sim/wheel_base.h"

namespace mptp {
namespace sim {

/// @brief The robot body (a TurtleBot 2: Kobuki base).
struct RobotBodyOptions {
  double height = 0.2;  ///< collision cylinder height [m] (radius: the world's robot radius)
  /// [-] Coulomb friction of the bumper on walls, doors and other robots:
  /// hard plastic on painted or plastic surfaces, of the order of published
  /// plastic-on-plastic and plastic-on-wood coefficients (0.2-0.4). Its mass
  /// and inertia are the base's (SimOptions::base).
  double wall_friction = 0.3;
};

/// @brief Door behaviour (see world::Door::Opening).
struct DoorOptions {
  double human_trigger_distance = 1.0;  ///< robot centre to door centre to count as waiting [m]
  double human_wait_time = 3.0;         ///< waiting time before a person opens the door [s]
  double human_stop_speed = 0.05;       ///< |v| below which the robot counts as stopped [m/s]
  double human_stop_turn_rate = 0.2;    ///< |w| below which the robot counts as stopped [rad/s]
  bool human_doors_close = false;       ///< close human doors again after the robot left
  double auto_trigger_distance = 1.0;   ///< robot centre to door centre to open [m]
  double auto_open_delay = 0.5;         ///< time the opening takes (still blocking) [s]
  double auto_close_distance = 1.2;     ///< leaving beyond this starts the close timer [m]
  double auto_close_delay = 2.0;        ///< time beyond the close distance before closing [s]
};

/// @brief All parameters of sim::BulletWorld (config/sim.yaml).
struct SimOptions {
  double time_step = 0.01;               ///< physics step [s] (the ROS node's fixed dt)
  double real_time_factor = 1.0;         ///< sim seconds per wall second (SimClock); <= 0: free-run
  double wall_height = 2.0;              ///< height of walls, furniture and door leaves [m]
  double obstacle_height = 0.45;         ///< height of the other robots' cylinders [m]
  double collision_margin = 0.005;       ///< Bullet collision margin (inside the shapes) [m]
  double contact_tolerance = 0.002;      ///< gaps at or below this are reported as contacts [m]
  double penetration_tolerance = 0.0005; ///< largest accepted penetration [m]
  double physics_rate = 500.0;           ///< [Hz] fixed rate of the physics steps inside each time_step (200-1000)
  double obstacle_mass = 2.4;            ///< [kg] the other robots: Kobuki bases as ours (kobuki.urdf.xacro)
  double obstacle_clearance = 0.02;      ///< other robots wait rather than come closer [m]
  /// [m] an other robot held back by more than this from its path point
  /// (by a closed door, a wall it was pushed to, our robot) stops advancing
  /// along its path until it has caught up: it follows its path, it is not
  /// dragged along it.
  double obstacle_max_lag = 0.1;
  /// An other robot that has waited this long for ours turns back along its
  /// path (so that a meeting never deadlocks); <= 0: it waits forever [s]
  /// (config/sim.yaml sets 3).
  double obstacle_turn_back = 0.0;
  bool dynamic_obstacles = true;         ///< simulate the world's other robots
  std::uint64_t seed = 1;                ///< seed of the gyro's noise and bias
  RobotBodyOptions robot;
  DiffDriveLimits drive;
  DoorOptions doors;
  /// The base's physics (`base`: wheels, motors, friction, calibration
  /// errors) and the Kobuki driver's odometry (`encoders`: ticks, nominal
  /// dimensions, gyro), issue 12 items 1-2. Nothing here comes from the
  /// planner's models: the planner's are calibrated from this robot.
  WheelBaseParams base;
  BaseOdometryParams encoders;
};

/// @brief Checks ranges (positive step, non-negative distances, ...).
Status validateSimOptions(const SimOptions& options);

/**
 * @brief Loads SimOptions from YAML (format: config/sim.yaml). Every key is
 *        optional (defaults above); unknown keys are errors. Errors are
 *        kInputError (kNotFound for a missing file) naming file, key, line.
 */
Result<SimOptions> loadSimOptions(const std::string& path);
/// @brief As loadSimOptions, from YAML text; `source_name` is used in messages.
Result<SimOptions> parseSimOptions(const std::string& yaml_text, const std::string& source_name);

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_SIM_OPTIONS_H
