#include "mptp/sim/sim_options.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace mptp {
namespace sim {

namespace {

std::string where(const std::string& source, const YAML::Node& n, const std::string& key) {
  std::ostringstream os;
  os << source;
  if (n.Mark().line >= 0) os << ":" << n.Mark().line + 1 << ":" << n.Mark().column + 1;
  os << ": key '" << key << "'";
  return os.str();
}

/// One section: keys mapped to setters; unknown keys are errors.
using Setter = std::function<Status(const YAML::Node&, const std::string&)>;

Setter number(double* out) {
  return [out](const YAML::Node& n, const std::string& w) -> Status {
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
      const double v = n.as<double>();
      if (!std::isfinite(v)) return Status::inputError(w + ": expected a finite number");
      *out = v;
      return Status::ok();
    } catch (const YAML::Exception&) {
      return Status::inputError(w + ": expected a number");
    }
  };
}
Setter boolean(bool* out) {
  return [out](const YAML::Node& n, const std::string& w) -> Status {
    try {
      *out = n.as<bool>();
      return Status::ok();
    } catch (const YAML::Exception&) {
      return Status::inputError(w + ": expected true or false");
    }
  };
}
Setter unsignedInt(std::uint64_t* out) {
  return [out](const YAML::Node& n, const std::string& w) -> Status {
    try {
      *out = n.as<std::uint64_t>();
      return Status::ok();
    } catch (const YAML::Exception&) {
      return Status::inputError(w + ": expected a non-negative integer");
    }
  };
}

Status readSection(const YAML::Node& node, const std::string& prefix, const std::string& source,
                   const std::map<std::string, Setter>& keys) {
  if (!node.IsMap()) return Status::inputError(where(source, node, prefix) + ": expected a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    auto it = keys.find(key);
    if (it == keys.end()) return Status::inputError(where(source, kv.first, full) + ": unknown key");
    Status s = it->second(kv.second, where(source, kv.second, full));
    if (!s) return s;
  }
  return Status::ok();
}

Setter section(const std::string& name, const std::string& source,
               std::map<std::string, Setter> keys) {
  return [name, source, keys](const YAML::Node& n, const std::string&) {
    return readSection(n, name, source, keys);
  };
}

}  // namespace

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
        positive(o.max_substep_translation, "max_substep_translation"),
        nonNegative(o.obstacle_clearance, "obstacle_clearance"),
        positive(o.robot.height, "robot.height"), positive(o.robot.mass, "robot.mass"),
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
        nonNegative(o.odometry.path_tolerance, "odometry.path_tolerance"),
        nonNegative(o.odometry.rotation_tolerance, "odometry.rotation_tolerance"),
        nonNegative(o.odometry.max_segment_length, "odometry.max_segment_length"),
        nonNegative(o.odometry.noise_scale, "odometry.noise_scale"),
        nonNegative(o.odometry_noise.alpha1, "alpha1"), nonNegative(o.odometry_noise.alpha2, "alpha2"),
        nonNegative(o.odometry_noise.alpha3, "alpha3"),
        nonNegative(o.odometry_noise.alpha4, "alpha4")}) {
    if (!s) return s;
  }
  if (o.doors.auto_close_distance < o.doors.auto_trigger_distance)
    return Status::inputError("doors.auto_close_distance must be >= doors.auto_trigger_distance");
  return Status::ok();
}

Result<SimOptions> parseSimOptions(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return Status::inputError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                              std::to_string(e.mark.column + 1) + ": invalid YAML: " + e.msg);
  }
  SimOptions o;
  if (root.IsNull()) return o;
  const std::map<std::string, Setter> keys = {
      {"time_step", number(&o.time_step)},
      {"real_time_factor", number(&o.real_time_factor)},
      {"wall_height", number(&o.wall_height)},
      {"obstacle_height", number(&o.obstacle_height)},
      {"collision_margin", number(&o.collision_margin)},
      {"contact_tolerance", number(&o.contact_tolerance)},
      {"penetration_tolerance", number(&o.penetration_tolerance)},
      {"max_substep_translation", number(&o.max_substep_translation)},
      {"obstacle_clearance", number(&o.obstacle_clearance)},
      {"obstacle_turn_back", number(&o.obstacle_turn_back)},
      {"dynamic_obstacles", boolean(&o.dynamic_obstacles)},
      {"seed", unsignedInt(&o.seed)},
      {"robot", section("robot", source, {{"height", number(&o.robot.height)},
                                          {"mass", number(&o.robot.mass)}})},
      {"drive", section("drive", source,
                        {{"max_linear_speed", number(&o.drive.max_linear_speed)},
                         {"max_angular_speed", number(&o.drive.max_angular_speed)},
                         {"max_linear_accel", number(&o.drive.max_linear_accel)},
                         {"max_angular_accel", number(&o.drive.max_angular_accel)},
                         {"command_timeout", number(&o.drive.command_timeout)}})},
      {"doors", section("doors", source,
                        {{"human_trigger_distance", number(&o.doors.human_trigger_distance)},
                         {"human_wait_time", number(&o.doors.human_wait_time)},
                         {"human_stop_speed", number(&o.doors.human_stop_speed)},
                         {"human_stop_turn_rate", number(&o.doors.human_stop_turn_rate)},
                         {"human_doors_close", boolean(&o.doors.human_doors_close)},
                         {"auto_trigger_distance", number(&o.doors.auto_trigger_distance)},
                         {"auto_open_delay", number(&o.doors.auto_open_delay)},
                         {"auto_close_distance", number(&o.doors.auto_close_distance)},
                         {"auto_close_delay", number(&o.doors.auto_close_delay)}})},
      {"odometry", section("odometry", source,
                           {{"path_tolerance", number(&o.odometry.path_tolerance)},
                            {"rotation_tolerance", number(&o.odometry.rotation_tolerance)},
                            {"max_segment_length", number(&o.odometry.max_segment_length)},
                            {"noise_scale", number(&o.odometry.noise_scale)}})},
  };
  Status s = readSection(root, "", source, keys);
  if (!s) return s;
  s = validateSimOptions(o);
  if (!s) return Status::inputError(source + ": " + s.message());
  return o;
}

Result<SimOptions> loadSimOptions(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::notFound(path + ": cannot open sim options file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSimOptions(ss.str(), path);
}

}  // namespace sim
}  // namespace mptp
