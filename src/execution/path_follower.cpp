#include "mptp/execution/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "mptp/common/angles.h"
#include "mptp/common/config_reader.h"

namespace mptp {
namespace execution {

using mptp::wrapAngle;

const char* followStatusName(FollowStatus s) {
  switch (s) {
    case FollowStatus::kIdle: return "idle";
    case FollowStatus::kRunning: return "running";
    case FollowStatus::kReached: return "reached";
    case FollowStatus::kBlocked: return "blocked";
  }
  return "unknown";
}

Status validatePathFollowerOptions(const PathFollowerOptions& o) {
  const std::pair<const char*, double> positive[] = {
      {"max_linear_speed", o.max_linear_speed}, {"max_angular_speed", o.max_angular_speed},
      {"max_linear_accel", o.max_linear_accel}, {"decel", o.decel},
      {"heading_gain", o.heading_gain}, {"turn_in_place_threshold", o.turn_in_place_threshold},
      {"waypoint_tolerance", o.waypoint_tolerance}, {"goal_tolerance", o.goal_tolerance},
      {"yaw_tolerance", o.yaw_tolerance}, {"stuck_timeout", o.stuck_timeout},
      {"robot_radius", o.robot_radius}, {"slowdown_distance", o.slowdown_distance},
      {"avoid_influence", o.avoid_influence}, {"avoid_angle_step", o.avoid_angle_step},
      {"avoid_max_angle", o.avoid_max_angle}, {"wall_slowdown_distance", o.wall_slowdown_distance}};
  for (const auto& kv : positive)
    if (!(kv.second > 0.0)) return Status::inputError(std::string(kv.first) + " must be > 0");
  const std::pair<const char*, double> non_negative[] = {
      {"min_linear_speed", o.min_linear_speed}, {"min_angular_speed", o.min_angular_speed},
      {"drive_threshold", o.drive_threshold}, {"lookahead", o.lookahead},
      {"progress_distance", o.progress_distance}, {"progress_angle", o.progress_angle},
      {"avoid_margin", o.avoid_margin}, {"stop_distance", o.stop_distance},
      {"avoid_release_time", o.avoid_release_time}, {"wall_margin", o.wall_margin},
      {"wall_stop_distance", o.wall_stop_distance}};
  for (const auto& kv : non_negative)
    if (!(kv.second >= 0.0)) return Status::inputError(std::string(kv.first) + " must be >= 0");
  if (o.min_linear_speed > o.max_linear_speed)
    return Status::inputError("min_linear_speed must be <= max_linear_speed");
  if (o.min_angular_speed > o.max_angular_speed)
    return Status::inputError("min_angular_speed must be <= max_angular_speed");
  if (o.drive_threshold >= o.turn_in_place_threshold)
    return Status::inputError("drive_threshold must be < turn_in_place_threshold (hysteresis)");
  if (o.stop_distance >= o.slowdown_distance)
    return Status::inputError("stop_distance must be < slowdown_distance");
  if (o.wall_stop_distance >= o.wall_slowdown_distance)
    return Status::inputError("wall_stop_distance must be < wall_slowdown_distance");
  return Status::ok();
}

Result<PathFollowerOptions> parsePathFollowerOptions(const std::string& text,
                                                     const std::string& source) {
  auto root = parseYamlText(text, source);
  if (!root) return root.status();
  PathFollowerOptions o;
  ConfigTable table;
  table.number("max_linear_speed", &o.max_linear_speed)
      .number("min_linear_speed", &o.min_linear_speed)
      .number("max_angular_speed", &o.max_angular_speed)
      .number("min_angular_speed", &o.min_angular_speed)
      .number("max_linear_accel", &o.max_linear_accel)
      .number("decel", &o.decel)
      .number("heading_gain", &o.heading_gain)
      .number("turn_in_place_threshold", &o.turn_in_place_threshold)
      .number("drive_threshold", &o.drive_threshold)
      .number("lookahead", &o.lookahead)
      .number("waypoint_tolerance", &o.waypoint_tolerance)
      .number("goal_tolerance", &o.goal_tolerance)
      .boolean("align_final_heading", &o.align_final_heading)
      .number("yaw_tolerance", &o.yaw_tolerance)
      .number("stuck_timeout", &o.stuck_timeout)
      .number("progress_distance", &o.progress_distance)
      .number("progress_angle", &o.progress_angle)
      .number("robot_radius", &o.robot_radius)
      .number("avoid_margin", &o.avoid_margin)
      .number("stop_distance", &o.stop_distance)
      .number("slowdown_distance", &o.slowdown_distance)
      .number("avoid_influence", &o.avoid_influence)
      .number("avoid_angle_step", &o.avoid_angle_step)
      .number("avoid_max_angle", &o.avoid_max_angle)
      .number("avoid_release_time", &o.avoid_release_time)
      .number("wall_margin", &o.wall_margin)
      .number("wall_stop_distance", &o.wall_stop_distance)
      .number("wall_slowdown_distance", &o.wall_slowdown_distance)
      .boolean("wait_for_obstacles", &o.wait_for_obstacles);
  ConfigReader r(source);
  table.read(r, *root);
  if (!r.ok()) return r.status();
  Status s = validatePathFollowerOptions(o);
  if (!s) return Status::inputError(source + ": " + s.message());
  return o;
}

Result<PathFollowerOptions> loadPathFollowerOptions(const std::string& path) {
  auto text = readTextFile(path, "path follower options file");
  if (!text) return text.status();
  return parsePathFollowerOptions(*text, path);
}

PathFollower::PathFollower(const PathFollowerOptions& options) : options_(options) {}

Status PathFollower::setPath(const std::vector<Eigen::Vector3d>& waypoints,
                             const Eigen::Vector3d& start, double now) {
  if (waypoints.empty()) return Status::inputError("path has no waypoints");
  for (const auto& w : waypoints)
    if (!w.allFinite()) return Status::inputError("path has a non-finite waypoint");
  if (!start.allFinite()) return Status::inputError("start pose is not finite");
  waypoints_ = waypoints;
  segment_start_ = start;
  index_ = 0;
  status_ = FollowStatus::kRunning;
  message_ = "following";
  turning_ = true;
  aligning_ = false;
  last_time_ = now;
  last_v_ = 0.0;
  avoid_side_ = 0;
  clear_since_ = now;
  blocker_.clear();
  obstacle_ahead_ = false;
  held_since_ = -1.0;
  resetProgress(now);
  return Status::ok();
}

void PathFollower::cancel() {
  waypoints_.clear();
  held_since_ = -1.0;
  status_ = FollowStatus::kIdle;
  message_ = "cancelled";
}

void PathFollower::resetProgress(double now) {
  progress_time_ = now;
  best_distance_ = std::numeric_limits<double>::infinity();
  best_heading_error_ = std::numeric_limits<double>::infinity();
}

FollowCommand PathFollower::stop(FollowStatus s, const std::string& why) {
  status_ = s;
  message_ = why;
  last_v_ = 0.0;
  return FollowCommand{0.0, 0.0, s};
}

double PathFollower::avoidance(const std::vector<Eigen::Vector2d>& pts, double goal_error,
                               double* speed_factor, const std::vector<Eigen::Vector2d>* walls) {
  const PathFollowerOptions& o = options_;
  const double half = o.robot_radius + o.avoid_margin;
  // Free gap [m] in direction phi of the footprint (radius + wall_margin) among the wall points.
  auto wall_gap = [&](double phi, double depth) {
    if (!walls) return depth;
    const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
    const double wh = o.robot_radius + o.wall_margin;
    double g = depth;
    for (const auto& p : *walls) {
      if (!p.allFinite()) continue;
      const double along = p.dot(dir);
      const double lateral = std::abs(dir.x() * p.y() - dir.y() * p.x());
      if (along > 0.0 && lateral < wh) g = std::min(g, along - o.robot_radius);
    }
    return g;
  };
  // Free gap [m] of the robot-wide corridor in direction phi (robot frame), up to `depth`.
  auto gap = [&](double phi, double depth) {
    const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
    double g = depth;
    for (const auto& p : pts) {
      if (!p.allFinite()) continue;
      const double along = p.dot(dir);
      const double lateral = std::abs(dir.x() * p.y() - dir.y() * p.x());
      if (along > 0.0 && lateral < half) g = std::min(g, along - o.robot_radius);
    }
    return g;
  };
  // Speed: by the gap straight ahead (where the base actually goes).
  const double ahead = gap(0.0, o.slowdown_distance + o.robot_radius);
  *speed_factor =
      std::clamp((ahead - o.stop_distance) / (o.slowdown_distance - o.stop_distance), 0.0, 1.0);
  // Direction (VFH-lite): the goal direction if its corridor is clear for
  // avoid_influence. Else the nearest direction (within avoid_max_angle) whose
  // corridor is clear past the blocker (to the blocker's gap + avoid_influence),
  // searched first on the side away from the blocker, and on the side chosen
  // before until clear for avoid_release_time, so it cannot dither. A wall or
  // a closed door across the way has no such direction: it slows and stops.
  const double depth = o.avoid_influence;
  const double blocker = gap(goal_error, depth);
  if (blocker >= depth) {
    if (last_time_ - clear_since_ > o.avoid_release_time) avoid_side_ = 0;
    return goal_error;
  }
  clear_since_ = last_time_;
  // Starting a manoeuvre: at most avoid_max_angle (a wall does not start one);
  // during one: up to 90 degrees, on the committed side first.
  const bool manoeuvre = avoid_side_ != 0;
  if (!manoeuvre) {
    // Away from the blocking points' side (robot frame, relative to the goal direction).
    const Eigen::Vector2d dir(std::cos(goal_error), std::sin(goal_error));
    double lateral_sum = 0.0;
    for (const auto& p : pts)
      if (p.allFinite() && p.dot(dir) > 0.0 && (p - dir * p.dot(dir)).norm() < half &&
          p.norm() < depth + 2.0 * o.robot_radius)
        lateral_sum += dir.x() * p.y() - dir.y() * p.x();
    avoid_side_ = lateral_sum > 0.0 ? -1 : 1;
  }
  const double needed = blocker + depth;
  const double max_angle = manoeuvre ? 0.5 * mptp::kPi : o.avoid_max_angle;
  const int steps = static_cast<int>(std::floor(max_angle / o.avoid_angle_step + 1e-9));
  for (int side : {avoid_side_, -avoid_side_}) {
    for (int k = 1; k <= steps; ++k) {
      const double phi = goal_error + side * k * o.avoid_angle_step;
      if (std::abs(phi) > 0.5 * mptp::kPi + 1e-9) break;
      if (gap(phi, needed) >= needed && wall_gap(phi, o.avoid_influence) >= o.avoid_influence) {
        avoid_side_ = side;
        return phi;
      }
    }
    if (!manoeuvre) continue;
    break;  // committed: never switch sides mid-manoeuvre
  }
  if (!manoeuvre) avoid_side_ = 0;  // nothing to steer around: stop in front
  *speed_factor = 0.0;  // boxed in: stand still (blocked after stuck_timeout)
  return goal_error;
}

double PathFollower::wallGap(const std::vector<Eigen::Vector2d>& pts, double phi, double depth) const {
  const PathFollowerOptions& o = options_;
  const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
  const double half = o.robot_radius + o.wall_margin;
  double g = depth;
  for (const auto& p : pts) {
    if (!p.allFinite()) continue;
    const double along = p.dot(dir);
    const double lateral = std::abs(dir.x() * p.y() - dir.y() * p.x());
    if (along > 0.0 && lateral < half) g = std::min(g, along);
  }
  return g;
}

double PathFollower::wallSpeedFactor(const std::vector<Eigen::Vector2d>& pts) const {
  const PathFollowerOptions& o = options_;
  const double half = o.robot_radius + o.wall_margin;
  double g = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) {
    if (!p.allFinite() || p.x() <= 0.0 || std::abs(p.y()) >= half) continue;
    // Gap along x between the footprint's front (a disc) and the point.
    const double r2 = o.robot_radius * o.robot_radius;
    const double front = std::sqrt(std::max(0.0, r2 - std::min(p.y() * p.y(), r2)));
    g = std::min(g, p.x() - front);
  }
  return std::clamp((g - o.wall_stop_distance) / (o.wall_slowdown_distance - o.wall_stop_distance), 0.0, 1.0);
}

FollowCommand PathFollower::update(const Eigen::Vector3d& est, double now,
                                   const std::vector<Eigen::Vector2d>* obstacles,
                                   const std::vector<Eigen::Vector2d>* static_points) {
  if (status_ != FollowStatus::kRunning) return FollowCommand{0.0, 0.0, status_};
  if (!est.allFinite()) return stop(FollowStatus::kBlocked, "pose estimate is not finite");
  const PathFollowerOptions& o = options_;
  const double dt = std::clamp(now - last_time_, 0.0, 0.5);
  last_time_ = now;
  const Eigen::Vector2d pos = est.head<2>();
  const double th = est(2);

  // Advance over reached waypoints.
  while (!aligning_) {
    const Eigen::Vector3d& wp = waypoints_[index_];
    const bool final = index_ + 1 == waypoints_.size();
    const double d = (wp.head<2>() - pos).norm();
    const Eigen::Vector2d seg = wp.head<2>() - segment_start_.head<2>();
    const double len = seg.norm();
    const bool passed = len > 1e-6 && (pos - segment_start_.head<2>()).dot(seg) / len >= len;
    const bool reached = final ? d <= o.goal_tolerance
                               : (d <= o.waypoint_tolerance || (passed && d <= 2.0 * o.waypoint_tolerance));
    if (!reached) break;
    resetProgress(now);
    if (final) {
      if (!o.align_final_heading) {
        index_ = waypoints_.size();
        return stop(FollowStatus::kReached, "final waypoint reached");
      }
      aligning_ = true;
      break;
    }
    segment_start_ = Eigen::Vector3d(wp.x(), wp.y(), th);
    ++index_;
  }

  const Eigen::Vector3d& wp = waypoints_[index_];
  const bool final = index_ + 1 == waypoints_.size();
  const double d = (wp.head<2>() - pos).norm();
  auto turnRate = [&](double err) {
    const double mag = std::clamp(o.heading_gain * std::abs(err), o.min_angular_speed, o.max_angular_speed);
    return err >= 0.0 ? mag : -mag;
  };

  double v = 0.0, w = 0.0, err = 0.0;
  bool held_by_obstacle = false;
  if (aligning_) {
    err = wrapAngle(wp(2) - th);
    if (std::abs(err) <= o.yaw_tolerance) {
      index_ = waypoints_.size();
      return stop(FollowStatus::kReached, "final pose reached");
    }
    w = turnRate(err);
  } else {
    // Carrot: look-ahead point on the straight segment towards the waypoint.
    const Eigen::Vector2d a = segment_start_.head<2>();
    const Eigen::Vector2d seg = wp.head<2>() - a;
    const double len = seg.norm();
    Eigen::Vector2d carrot = wp.head<2>();
    if (len > 1e-6 && d > o.lookahead) {
      const double along = std::clamp((pos - a).dot(seg) / len + o.lookahead, 0.0, len);
      carrot = a + seg * (along / len);
    }
    const Eigen::Vector2d to = carrot - pos;
    err = to.norm() > 1e-9 ? wrapAngle(std::atan2(to.y(), to.x()) - th) : 0.0;
    double factor = 1.0;
    if (obstacles) err = avoidance(*obstacles, err, &factor, static_points);
    const double obstacle_factor = factor;
    if (static_points) {
      // A wall point in the footprint ahead means the estimate is a little
      // off (the path keeps clear of walls): slide off it, towards the
      // nearest direction within avoid_max_angle whose footprint is clear.
      const double wf = wallSpeedFactor(*static_points);
      if (wf < 1.0) {
        const double steps_f = std::floor(o.avoid_max_angle / o.avoid_angle_step + 1e-9);
        const int steps = static_cast<int>(steps_f);
        const double depth = o.wall_slowdown_distance + o.robot_radius;
        bool found = false;
        for (int k = 1; k <= steps && !found; ++k) {
          for (int side : {1, -1}) {
            const double phi = err + side * k * o.avoid_angle_step;
            if (std::abs(phi) > 0.5 * mptp::kPi) continue;
            if (wallGap(*static_points, phi, depth) >= depth &&
                (!obstacles || wallGap(*obstacles, phi, depth) >= depth)) {
              err = phi;
              found = true;
              break;
            }
          }
        }
        factor = std::min(factor, found ? 0.5 : wf);
      }
    }
    // What holds the robot back, for the blocked message.
    blocker_.clear();
    obstacle_ahead_ = false;
    auto nearest = [](const std::vector<Eigen::Vector2d>& pts) {
      Eigen::Vector2d best(std::numeric_limits<double>::infinity(), 0.0);
      for (const auto& p : pts)
        if (p.allFinite() && p.norm() < best.norm()) best = p;
      return best;
    };
    std::ostringstream why;
    why.setf(std::ios::fixed);
    why.precision(2);
    if (obstacles && obstacle_factor < 1.0 && !obstacles->empty()) {
      const Eigen::Vector2d p = nearest(*obstacles);
      why << "; obstacle ahead (nearest point " << p.x() << ", " << p.y() << " in the robot frame)";
      obstacle_ahead_ = true;
    }
    if (static_points && factor < obstacle_factor && !static_points->empty()) {
      const Eigen::Vector2d p = nearest(*static_points);
      why << "; wall ahead (nearest point " << p.x() << ", " << p.y() << " in the robot frame)";
    }
    blocker_ = why.str();
    // Held up by another robot (or a closed door), not by a wall: wait for it
    // to clear rather than give up after stuck_timeout (the executor's step
    // time-out still applies).
    held_by_obstacle = o.wait_for_obstacles && obstacles && obstacle_factor <= 0.0;
    if (turning_ && std::abs(err) < o.drive_threshold) turning_ = false;
    if (!turning_ && std::abs(err) > o.turn_in_place_threshold) turning_ = true;
    if (turning_) {
      w = turnRate(err);
    } else {
      w = std::clamp(o.heading_gain * err, -o.max_angular_speed, o.max_angular_speed);
      // Speed allowed at the waypoint: 0 at the end or before a turn in place.
      double v_wp = 0.0;
      if (!final) {
        const Eigen::Vector2d next = waypoints_[index_ + 1].head<2>() - wp.head<2>();
        const double in = std::atan2(seg.y(), seg.x()), out = std::atan2(next.y(), next.x());
        const double turn = std::abs(wrapAngle(out - in));
        if (next.norm() > 1e-6 && turn < o.turn_in_place_threshold)
          v_wp = o.max_linear_speed * (1.0 - turn / o.turn_in_place_threshold);
      }
      v = std::min(o.max_linear_speed, std::sqrt(v_wp * v_wp + 2.0 * o.decel * d));
      const double heading_factor = std::max(0.0, 1.0 - std::abs(err) / o.turn_in_place_threshold);
      v = std::max(v, o.min_linear_speed) * heading_factor * factor;
    }
  }
  v = std::min(v, last_v_ + o.max_linear_accel * dt);
  last_v_ = v;

  // Progress: closer to the waypoint, or (turning) closer to the heading.
  bool progress = false;
  if (!aligning_ && d < best_distance_ - o.progress_distance) {
    best_distance_ = d;
    progress = true;
  }
  if (std::abs(err) < best_heading_error_ - o.progress_angle) {
    best_heading_error_ = std::abs(err);
    progress = true;
  }
  if (progress || held_by_obstacle) progress_time_ = now;
  if (!held_by_obstacle) held_since_ = -1.0;
  else if (held_since_ < 0.0) held_since_ = now;
  if (now - progress_time_ > o.stuck_timeout) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(2);
    os << "no progress towards waypoint " << index_ << " (" << wp.x() << ", " << wp.y() << ") for "
       << o.stuck_timeout << " s at estimate (" << pos.x() << ", " << pos.y() << ", " << th << ")" << blocker_;
    return stop(FollowStatus::kBlocked, os.str());
  }
  return FollowCommand{v, w, FollowStatus::kRunning};
}

}  // namespace execution
}  // namespace mptp
