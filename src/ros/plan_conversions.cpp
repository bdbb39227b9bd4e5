#include "mptp/ros/plan_conversions.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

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
    for (const auto& [k, v] : s.attachment_values) {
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
  return m;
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

visualization_msgs::MarkerArray beliefEllipses(const mptp::TaskMotionPlan& plan, const std::string& ns) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  clear.ns = ns;
  out.markers.push_back(clear);
  int id = 0;
  for (const auto& step : plan.steps) {
    for (const auto& p : step.path) {
      Eigen::Matrix2d c;
      c << p.covariance[0], p.covariance[1], p.covariance[6], p.covariance[7];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
      const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(1e-8);
      const Eigen::Vector2d major = es.eigenvectors().col(1);
      visualization_msgs::Marker m;
      m.header = plan.header;
      m.ns = ns;
      m.id = id++;
      m.type = visualization_msgs::Marker::CYLINDER;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.position = p.pose.position;
      const double yaw = std::atan2(major.y(), major.x());
      m.pose.orientation.z = std::sin(yaw / 2);
      m.pose.orientation.w = std::cos(yaw / 2);
      m.scale.x = 2.0 * 2.0 * std::sqrt(ev(1));  // 2-sigma diameter
      m.scale.y = 2.0 * 2.0 * std::sqrt(ev(0));
      m.scale.z = 0.02;
      m.color.r = step.feasible ? 0.1f : 0.9f;
      m.color.g = 0.3f;
      m.color.b = step.feasible ? 0.9f : 0.1f;
      m.color.a = 0.35f;
      out.markers.push_back(m);
    }
  }
  return out;
}

mptp::GeometricContext toMessage(const task::GeometricContext& c) {
  mptp::GeometricContext m;
  m.location = c.location;
  m.roadmap_node = c.roadmap_node;
  for (int i = 0; i < 3; ++i) m.mean[static_cast<size_t>(i)] = c.mean[static_cast<size_t>(i)];
  for (int i = 0; i < 9; ++i) m.covariance[static_cast<size_t>(i)] = c.covariance[static_cast<size_t>(i)];
  m.roadmap_edits.assign(c.roadmap_edits.begin(), c.roadmap_edits.end());
  m.extension_key = c.extension_key;
  m.extension = c.extension;
  return m;
}

task::GeometricContext fromMessage(const mptp::GeometricContext& m) {
  task::GeometricContext c;
  c.location = m.location;
  c.roadmap_node = m.roadmap_node;
  for (int i = 0; i < 3; ++i) c.mean[static_cast<size_t>(i)] = m.mean[static_cast<size_t>(i)];
  for (int i = 0; i < 9; ++i) c.covariance[static_cast<size_t>(i)] = m.covariance[static_cast<size_t>(i)];
  c.roadmap_edits.insert(m.roadmap_edits.begin(), m.roadmap_edits.end());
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
    return m;
  }
  for (const auto& [k, v] : a->values) {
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
  if (!m.ok) return Status::inputError(m.error);
  task::AttachmentAnswer a;
  for (size_t i = 0; i < m.value_names.size() && i < m.values.size(); ++i) a.values[m.value_names[i]] = m.values[i];
  a.feasible = m.feasible;
  a.reason = m.reason;
  for (const auto& p : m.path) a.motion_plan.push_back(fromPoseWithCovariance(p));
  a.successor = fromMessage(m.successor);
  return a;
}

}  // namespace ros_adapter
}  // namespace mptp
