// The ROS conversions of msg_conversions.h for planning: poses with
// covariance, beliefs, plans, geometric contexts, motion queries and answers
// (the simulator and sensor ones are in sensor_conversions.cpp).
#include "mptp/ros/msg_conversions.h"

#include <cmath>
#include <sstream>

#include "mptp/common/angles.h"

namespace mptp {
namespace ros_adapter {

geometry_msgs::PoseWithCovariance toPoseWithCovariance(const task::Waypoint& w) {
  geometry_msgs::PoseWithCovariance p;
  p.pose.position.x = w.x;
  p.pose.position.y = w.y;
  p.pose.orientation.z = std::sin(w.theta / 2);
  p.pose.orientation.w = std::cos(w.theta / 2);
  // 6x6 row-major over (x, y, z, roll, pitch, yaw); (x, y, theta) -> indices 0, 1, 5.
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.covariance[static_cast<size_t>(idx[r] * 6 + idx[c])] = w.covariance[static_cast<size_t>(r * 3 + c)];
  return p;
}

task::Waypoint fromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& p) {
  task::Waypoint w;
  w.x = p.pose.position.x;
  w.y = p.pose.position.y;
  const auto& q = p.pose.orientation;
  w.theta = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.covariance[static_cast<size_t>(r * 3 + c)] = p.covariance[static_cast<size_t>(idx[r] * 6 + idx[c])];
  return w;
}

geometry_msgs::PoseWithCovariance beliefToPoseWithCovariance(const belief::Belief& b) {
  task::Waypoint w;
  w.x = b.mean(0);
  w.y = b.mean(1);
  w.theta = b.mean(2);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.covariance[static_cast<size_t>(r * 3 + c)] = b.cov(r, c);
  return toPoseWithCovariance(w);
}

belief::Belief beliefFromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& msg) {
  const task::Waypoint w = fromPoseWithCovariance(msg);
  belief::Belief b;
  b.mean = Eigen::Vector3d(w.x, w.y, wrapAngle(w.theta));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) b.cov(r, c) = w.covariance[static_cast<size_t>(r * 3 + c)];
  b.cov = belief::symmetrise(b.cov);
  return b;
}

mptp::TaskMotionPlan toMessage(const task::PlanResult& r, const std::string& frame_id) {
  mptp::TaskMotionPlan m;
  m.header.frame_id = frame_id;
  m.header.stamp = ros::Time::now();
  m.status = r.exitCode();
  m.status_name = task::planStatusName(r.status);
  m.message = r.message;
  for (const auto& s : r.steps) {
    mptp::PlanStep ps;
    ps.action = s.action;
    ps.arguments = s.args;
    ps.start = s.start;
    ps.duration = s.duration;
    ps.cost = s.cost;
    ps.feasible = s.feasible;
    ps.infeasible_reason = s.infeasible_reason;
    if (s.attachment_called)
      for (const auto& [k, v] : s.attachment_values.byName()) {
        ps.value_names.push_back(k);
        ps.values.push_back(v);
      }
    for (const auto& w : s.motion_plan) ps.path.push_back(toPoseWithCovariance(w));
    m.steps.push_back(ps);
  }
  m.total_cost = r.cost;
  m.makespan = r.makespan;
  m.statistics.expanded = r.stats.expanded;
  m.statistics.generated = r.stats.generated;
  m.statistics.attachment_calls = r.stats.attachment_calls;
  m.statistics.attachment_seconds = r.stats.attachment_seconds;
  m.statistics.first_plan_seconds = r.stats.first_plan_seconds;
  m.statistics.total_seconds = r.stats.total_seconds;
  m.statistics.peak_memory_mb = r.stats.peak_memory_mb;
  m.statistics.loop_iterations = r.stats.loop_iterations;
  m.statistics.motion_queries = r.stats.motion_queries;
  return m;
}

std::vector<execution::ExecutionStep> toExecutionSteps(const mptp::TaskMotionPlan& plan) {
  std::vector<execution::ExecutionStep> steps;
  for (const auto& s : plan.steps) {
    execution::ExecutionStep e;
    e.action = s.action;
    e.args = s.arguments;
    e.duration = s.duration;
    for (const auto& p : s.path) {
      const task::Waypoint w = fromPoseWithCovariance(p);
      e.path.emplace_back(w.x, w.y, w.theta);
      e.planned_trace.push_back(w.covariance[0] + w.covariance[4] + w.covariance[8]);
    }
    steps.push_back(std::move(e));
  }
  return steps;
}

nav_msgs::Path toPath(const task::PlanResult& r, const std::string& frame_id) {
  nav_msgs::Path path;
  path.header.frame_id = frame_id;
  path.header.stamp = ros::Time::now();
  for (const auto& s : r.steps)
    for (const auto& w : s.motion_plan) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose = toPoseWithCovariance(w).pose;
      path.poses.push_back(ps);
    }
  return path;
}

mptp::GeometricContext toMessage(const task::GeometricContext& c) {
  mptp::GeometricContext m;
  m.location = c.location;
  m.roadmap_node = c.roadmap_node;
  for (int i = 0; i < 3; ++i) m.mean[static_cast<size_t>(i)] = c.mean[static_cast<size_t>(i)];
  for (int i = 0; i < 9; ++i) m.covariance[static_cast<size_t>(i)] = c.covariance[static_cast<size_t>(i)];
  for (const auto& e : c.roadmap_edits) m.roadmap_edits.push_back(e.toString());
  m.extension_key = c.extension_key;
  m.extension = c.extension;
  return m;
}

Result<task::GeometricContext> fromMessage(const mptp::GeometricContext& m) {
  task::GeometricContext c;
  c.location = m.location;
  c.roadmap_node = m.roadmap_node;
  for (int i = 0; i < 3; ++i) c.mean[static_cast<size_t>(i)] = m.mean[static_cast<size_t>(i)];
  for (int i = 0; i < 9; ++i) c.covariance[static_cast<size_t>(i)] = m.covariance[static_cast<size_t>(i)];
  for (const auto& text : m.roadmap_edits) {
    auto e = task::parseRoadmapEdit(text);
    if (!e) return Status::inputError("context: " + e.status().message());
    c.roadmap_edits.insert(*e);
  }
  c.extension_key = m.extension_key;
  c.extension = m.extension;
  return c;
}

mptp::MotionQuery toMessage(const task::AttachmentQuery& q, const task::GeometricContext& c) {
  mptp::MotionQuery m;
  m.action = q.action;
  m.arguments = q.args;
  for (const auto& t : q.triggers) {
    m.trigger_functions.push_back(t.function);
    std::string args;
    for (const auto& a : t.args) args += (args.empty() ? "" : " ") + a;
    m.trigger_arguments.push_back(args);
    m.trigger_values.push_back(t.value);
  }
  m.context = toMessage(c);
  return m;
}

task::AttachmentQuery fromMessage(const mptp::MotionQuery& m) {
  task::AttachmentQuery q;
  q.action = m.action;
  q.args = m.arguments;
  for (size_t i = 0; i < m.trigger_functions.size(); ++i) {
    task::TriggerAtom t;
    t.function = m.trigger_functions[i];
    if (i < m.trigger_arguments.size()) {
      std::istringstream is(m.trigger_arguments[i]);
      for (std::string a; is >> a;) t.args.push_back(a);
    }
    t.value = i < m.trigger_values.size() ? m.trigger_values[i] : 0.0;
    q.triggers.push_back(t);
  }
  return q;
}

mptp::MotionAnswer toMessage(const Result<task::AttachmentAnswer>& a) {
  mptp::MotionAnswer m;
  m.ok = a.isOk();
  if (!a.isOk()) {
    m.error = a.status().message();
    m.code = static_cast<uint8_t>(a.status().code());
    return m;
  }
  for (const auto& [k, v] : a->values.byName()) {
    m.value_names.push_back(k);
    m.values.push_back(v);
  }
  m.feasible = a->feasible;
  m.reason = a->reason;
  for (const auto& w : a->motion_plan) m.path.push_back(toPoseWithCovariance(w));
  m.successor = toMessage(a->successor);
  return m;
}

Result<task::AttachmentAnswer> fromMessage(const mptp::MotionAnswer& m) {
  if (!m.ok) {
    // The worker's status code (older workers send none: an input error).
    const int c = m.code;
    if (c <= 0 || c > static_cast<int>(StatusCode::kTransportFailure)) return Status::inputError(m.error);
    return Status(static_cast<StatusCode>(c), m.error);
  }
  task::AttachmentAnswer a;
  for (size_t i = 0; i < m.value_names.size() && i < m.values.size(); ++i) a.values.set(m.value_names[i], m.values[i]);
  a.feasible = m.feasible;
  a.reason = m.reason;
  for (const auto& p : m.path) a.motion_plan.push_back(fromPoseWithCovariance(p));
  auto successor = fromMessage(m.successor);
  if (!successor) return successor.status();
  a.successor = std::move(successor).value();
  return a;
}

}  // namespace ros_adapter
}  // namespace mptp
