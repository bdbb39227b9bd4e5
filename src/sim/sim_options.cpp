#include "mptp/sim/sim_options.h"

#include "mptp/common/config_reader.h"

namespace mptp {
namespace sim {

Status validateSimOptions(const SimOptions& o) {
  auto positive = [](double v, const char* k) {
    return v > 0.0 ? Status::ok() : Status::inputError(std::string(k) + " must be > 0");
  };
  auto nonNegative = [](double v, const char* k) {
    return v >= 0.0 ? Status::ok() : Status::inputError(std::string(k) + " must be >= 0");
  };
  for (const Status& s :
       {positive(o.time_step, "time_step"), positive(o.wall_height, "wall_height"),
        positive(o.obstacle_height, "obstacle_height"),
        positive(o.collision_margin, "collision_margin"),
        nonNegative(o.contact_tolerance, "contact_tolerance"),
        nonNegative(o.penetration_tolerance, "penetration_tolerance"),
        positive(o.physics_rate, "physics_rate"), positive(o.obstacle_mass, "obstacle_mass"),
        nonNegative(o.obstacle_clearance, "obstacle_clearance"),
        positive(o.obstacle_max_lag, "obstacle_max_lag"),
        positive(o.robot.height, "robot.height"), nonNegative(o.robot.wall_friction, "robot.wall_friction"),
        positive(o.drive.max_linear_speed, "drive.max_linear_speed"),
        positive(o.drive.max_angular_speed, "drive.max_angular_speed"),
        positive(o.drive.max_linear_accel, "drive.max_linear_accel"),
        positive(o.drive.max_angular_accel, "drive.max_angular_accel"),
        nonNegative(o.drive.command_timeout, "drive.command_timeout"),
        nonNegative(o.doors.human_trigger_distance, "doors.human_trigger_distance"),
        nonNegative(o.doors.human_wait_time, "doors.human_wait_time"),
        nonNegative(o.doors.human_stop_speed, "doors.human_stop_speed"),
        nonNegative(o.doors.human_stop_turn_rate, "doors.human_stop_turn_rate"),
        nonNegative(o.doors.auto_trigger_distance, "doors.auto_trigger_distance"),
        nonNegative(o.doors.auto_open_delay, "doors.auto_open_delay"),
        nonNegative(o.doors.auto_close_distance, "doors.auto_close_distance"),
        nonNegative(o.doors.auto_close_delay, "doors.auto_close_delay"),
        positive(o.base.wheel_radius, "base.wheel_radius"),
        positive(o.base.wheel_separation, "base.wheel_separation"), positive(o.base.mass, "base.mass"),
        positive(o.base.yaw_inertia, "base.yaw_inertia"), positive(o.base.wheel_inertia, "base.wheel_inertia"),
        positive(o.base.max_torque, "base.max_torque"), nonNegative(o.base.friction, "base.friction"),
        positive(o.base.gravity, "base.gravity"), positive(o.base.loop_frequency, "base.loop_frequency"),
        positive(o.base.loop_damping, "base.loop_damping"),
        positive(o.encoders.ticks_per_revolution, "encoders.ticks_per_revolution"),
        positive(o.encoders.nominal_wheel_radius, "encoders.nominal_wheel_radius"),
        positive(o.encoders.nominal_wheel_separation, "encoders.nominal_wheel_separation"),
        nonNegative(o.encoders.gyro_rate, "encoders.gyro_rate"),
        nonNegative(o.encoders.gyro_noise, "encoders.gyro_noise"),
        nonNegative(o.encoders.gyro_bias_stddev, "encoders.gyro_bias_stddev"),
        nonNegative(o.encoders.heading_resolution, "encoders.heading_resolution")}) {
    if (!s) return s;
  }
  if (!(o.base.drive_load_fraction > 0.0 && o.base.drive_load_fraction <= 1.0))
    return Status::inputError("base.drive_load_fraction must be in (0, 1]");
  for (double e : {o.base.left_radius_error, o.base.right_radius_error, o.base.separation_error})
    if (!(e > -0.5 && e < 0.5)) return Status::inputError("base calibration errors must lie in (-0.5, 0.5)");
  if (o.doors.auto_close_distance < o.doors.auto_trigger_distance)
    return Status::inputError("doors.auto_close_distance must be >= doors.auto_trigger_distance");
  return Status::ok();
}

Result<SimOptions> parseSimOptions(const std::string& yaml_text, const std::string& source) {
  auto root = parseYamlText(yaml_text, source);
  if (!root) return root.status();
  SimOptions o;
  ConfigTable robot;
  robot.number("height", &o.robot.height).number("wall_friction", &o.robot.wall_friction);
  ConfigTable drive;
  drive.number("max_linear_speed", &o.drive.max_linear_speed)
      .number("max_angular_speed", &o.drive.max_angular_speed)
      .number("max_linear_accel", &o.drive.max_linear_accel)
      .number("max_angular_accel", &o.drive.max_angular_accel)
      .number("command_timeout", &o.drive.command_timeout);
  ConfigTable doors;
  doors.number("human_trigger_distance", &o.doors.human_trigger_distance)
      .number("human_wait_time", &o.doors.human_wait_time)
      .number("human_stop_speed", &o.doors.human_stop_speed)
      .number("human_stop_turn_rate", &o.doors.human_stop_turn_rate)
      .boolean("human_doors_close", &o.doors.human_doors_close)
      .number("auto_trigger_distance", &o.doors.auto_trigger_distance)
      .number("auto_open_delay", &o.doors.auto_open_delay)
      .number("auto_close_distance", &o.doors.auto_close_distance)
      .number("auto_close_delay", &o.doors.auto_close_delay);
  ConfigTable base;
  base.number("wheel_radius", &o.base.wheel_radius)
      .number("wheel_separation", &o.base.wheel_separation)
      .number("left_radius_error", &o.base.left_radius_error)
      .number("right_radius_error", &o.base.right_radius_error)
      .number("separation_error", &o.base.separation_error)
      .number("mass", &o.base.mass)
      .number("yaw_inertia", &o.base.yaw_inertia)
      .number("wheel_inertia", &o.base.wheel_inertia)
      .number("max_torque", &o.base.max_torque)
      .number("friction", &o.base.friction)
      .number("drive_load_fraction", &o.base.drive_load_fraction)
      .number("gravity", &o.base.gravity)
      .number("loop_frequency", &o.base.loop_frequency)
      .number("loop_damping", &o.base.loop_damping);
  ConfigTable encoders;
  encoders.number("ticks_per_revolution", &o.encoders.ticks_per_revolution)
      .number("nominal_wheel_radius", &o.encoders.nominal_wheel_radius)
      .number("nominal_wheel_separation", &o.encoders.nominal_wheel_separation)
      .number("gyro_rate", &o.encoders.gyro_rate)
      .number("gyro_noise", &o.encoders.gyro_noise)
      .number("gyro_bias_stddev", &o.encoders.gyro_bias_stddev)
      .number("heading_resolution", &o.encoders.heading_resolution)
      .boolean("use_gyro", &o.encoders.use_gyro);
  ConfigTable table;
  table.number("time_step", &o.time_step)
      .number("real_time_factor", &o.real_time_factor)
      .number("wall_height", &o.wall_height)
      .number("obstacle_height", &o.obstacle_height)
      .number("collision_margin", &o.collision_margin)
      .number("contact_tolerance", &o.contact_tolerance)
      .number("penetration_tolerance", &o.penetration_tolerance)
      .number("physics_rate", &o.physics_rate)
      .number("obstacle_mass", &o.obstacle_mass)
      .number("obstacle_clearance", &o.obstacle_clearance)
      .number("obstacle_turn_back", &o.obstacle_turn_back)
      .number("obstacle_max_lag", &o.obstacle_max_lag)
      .boolean("dynamic_obstacles", &o.dynamic_obstacles)
      .integer("seed", &o.seed, 0)
      .section("robot", std::move(robot))
      .section("drive", std::move(drive))
      .section("doors", std::move(doors))
      .section("base", std::move(base))
      .section("encoders", std::move(encoders));
  ConfigReader r(source);
  table.read(r, *root);
  if (!r.ok()) return r.status();
  const Status s = validateSimOptions(o);
  if (!s) return Status::inputError(source + ": " + s.message());
  return o;
}

Result<SimOptions> loadSimOptions(const std::string& path) {
  auto text = readTextFile(path, "sim options file");
  if (!text) return text.status();
  return parseSimOptions(*text, path);
}

}  // namespace sim
}  // namespace mptp
