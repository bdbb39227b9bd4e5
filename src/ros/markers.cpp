#include "mptp/ros/markers.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mptp/motion/belief_prm_attachment.h"

namespace mptp {
namespace ros_adapter {

namespace {
geometry_msgs::Point point(double x, double y, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}
std_msgs::ColorRGBA colour(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}
visualization_msgs::Marker base(const std::string& frame, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = colour(1, 1, 1);
  return m;
}
void setYaw(visualization_msgs::Marker& m, double yaw) {
  m.pose.orientation.z = std::sin(yaw / 2);
  m.pose.orientation.w = std::cos(yaw / 2);
}
}  // namespace

visualization_msgs::MarkerArray worldMarkers(const world::World& world, const std::string& frame_id) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  int id = 0;
  for (const auto& r : world.regions()) {
    Marker m = base(frame_id, "regions", id++, Marker::LINE_STRIP);
    m.scale.x = 0.05;
    m.color = r.kind == world::RegionKind::kStart ? colour(0.2f, 0.8f, 0.2f) : colour(0.9f, 0.6f, 0.2f);
    for (const auto& v : r.polygon) m.points.push_back(point(v.x(), v.y(), 0.02));
    m.points.push_back(m.points.front());
    out.markers.push_back(m);
    Marker t = base(frame_id, "regions", id++, Marker::TEXT_VIEW_FACING);
    t.pose.position = point(r.center().x(), r.center().y(), 0.5);
    t.scale.z = 0.6;
    t.color = colour(0.1f, 0.1f, 0.4f);
    t.text = r.name;
    out.markers.push_back(t);
  }
  id = 0;
  for (const auto& l : world.landmarks()) {
    Marker m = base(frame_id, "landmarks", id++, Marker::CUBE);
    m.pose.position = point(l.x, l.y, l.z);
    setYaw(m, l.yaw);
    m.scale.x = 0.02;
    m.scale.y = m.scale.z = l.tag_size;
    m.color = colour(0.0f, 0.0f, 0.0f);
    out.markers.push_back(m);
    Marker t = base(frame_id, "landmarks", id++, Marker::TEXT_VIEW_FACING);
    t.pose.position = point(l.x, l.y, l.z + 0.4);
    t.scale.z = 0.3;
    t.color = colour(1.0f, 0.5f, 0.0f);
    t.text = l.id + " #" + std::to_string(l.tag_id);
    out.markers.push_back(t);
  }
  id = 0;
  for (const auto& d : world.doors()) {
    if (d.opening == world::Door::Opening::kOpen) continue;
    Marker m = base(frame_id, "doors", id++, Marker::LINE_LIST);
    m.scale.x = 0.1;
    m.color = d.opening == world::Door::Opening::kAutomatic ? colour(1.0f, 0.55f, 0.0f)
                                                            : colour(0.0f, 0.35f, 0.8f);
    const auto leaf = d.leaf();
    m.points.push_back(point(leaf.a.x(), leaf.a.y(), 0.05));
    m.points.push_back(point(leaf.b.x(), leaf.b.y(), 0.05));
    out.markers.push_back(m);
  }
  Marker s = base(frame_id, "start", 0, Marker::ARROW);
  s.pose.position = point(world.robot().start.x(), world.robot().start.y(), 0.05);
  setYaw(s, world.robot().start.z());
  s.scale.x = 0.6;
  s.scale.y = s.scale.z = 0.12;
  s.color = colour(0.0f, 0.7f, 0.0f);
  out.markers.push_back(s);
  return out;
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

visualization_msgs::MarkerArray roadmapMarkers(const motion::Roadmap& rm, const std::string& frame_id) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker nodes, edges;
  for (auto* m : {&nodes, &edges}) {
    m->header.frame_id = frame_id;
    m->header.stamp = ros::Time::now();
    m->ns = "roadmap";
    m->action = visualization_msgs::Marker::ADD;
    m->pose.orientation.w = 1.0;
  }
  nodes.id = 0;
  nodes.type = visualization_msgs::Marker::POINTS;
  nodes.scale.x = nodes.scale.y = 0.08;
  edges.id = 1;
  edges.type = visualization_msgs::Marker::LINE_LIST;
  edges.scale.x = 0.01;
  edges.color.r = edges.color.g = edges.color.b = 0.5f;
  edges.color.a = 0.4f;
  for (const auto& n : rm.nodes()) {
    geometry_msgs::Point p;
    p.x = n.pose.x();
    p.y = n.pose.y();
    p.z = 0.03;
    nodes.points.push_back(p);
    std_msgs::ColorRGBA c;
    c.a = 1.0f;
    switch (n.kind) {
      case motion::RoadmapNode::Kind::kStart: c.g = 0.8f; break;
      case motion::RoadmapNode::Kind::kRegion: c.r = 0.1f; c.g = 0.1f; c.b = 0.1f; break;
      case motion::RoadmapNode::Kind::kFree: c.r = 0.6f; c.g = 0.6f; c.b = 0.6f; break;
      case motion::RoadmapNode::Kind::kDoorFront: c.r = 0.9f; c.g = 0.1f; c.b = 0.1f; break;
    }
    nodes.colors.push_back(c);
    for (const auto& e : rm.edges(n.id)) {
      if (e.to < n.id) continue;
      edges.points.push_back(p);
      geometry_msgs::Point q;
      q.x = rm.node(e.to).pose.x();
      q.y = rm.node(e.to).pose.y();
      q.z = 0.03;
      edges.points.push_back(q);
    }
  }
  out.markers.push_back(nodes);
  out.markers.push_back(edges);
  return out;
}

visualization_msgs::MarkerArray roadmapMarkers(const task::SemanticAttachment& attachment, const std::string& frame_id) {
  if (const auto* b = dynamic_cast<const motion::BeliefPrmAttachment*>(&attachment))
    return roadmapMarkers(b->roadmap(), frame_id);
  return {};
}

visualization_msgs::MarkerArray simMarkers(const world::World& world, const std::vector<sim::DoorStatus>& doors,
                                           const std::vector<sim::ObstacleStatus>& others,
                                           const Eigen::Vector3d& truth, const ros::Time& stamp,
                                           const std::string& frame_id, double wall_height, double obstacle_height) {
  visualization_msgs::MarkerArray array;
  auto stamped = [&](const std::string& ns, int id, int type) {
    visualization_msgs::Marker m = base(frame_id, ns, id, type);
    m.header.stamp = stamp;
    return m;
  };
  int id = 0;
  for (const sim::DoorStatus& d : doors) {
    const world::Door* door = world.findDoor(d.name);
    if (!door || door->opening == world::Door::Opening::kOpen) continue;
    const world::Segment leaf = door->leaf();
    visualization_msgs::Marker m = stamped("sim_doors", id++, visualization_msgs::Marker::CUBE);
    const Eigen::Vector2d c = 0.5 * (leaf.a + leaf.b);
    const Eigen::Vector2d dir = leaf.b - leaf.a;
    m.pose.position.x = c.x();
    m.pose.position.y = c.y();
    m.pose.position.z = 0.5 * wall_height;
    setYaw(m, std::atan2(dir.y(), dir.x()));
    m.scale.x = std::max(leaf.length(), 0.01);
    m.scale.y = 0.08;
    m.scale.z = wall_height;
    m.color = d.open ? colour(0.1f, 0.8f, 0.1f, 0.25f) : colour(0.8f, 0.1f, 0.1f, 0.8f);
    array.markers.push_back(m);
  }
  id = 0;
  for (const sim::ObstacleStatus& o : others) {
    visualization_msgs::Marker m = stamped("sim_obstacles", id++, visualization_msgs::Marker::CYLINDER);
    m.pose.position.x = o.position.x();
    m.pose.position.y = o.position.y();
    m.pose.position.z = 0.5 * obstacle_height;
    m.scale.x = m.scale.y = 2.0 * o.radius;
    m.scale.z = obstacle_height;
    m.color = o.waiting ? colour(0.9f, 0.6f, 0.0f, 0.9f) : colour(0.9f, 0.4f, 0.0f, 0.9f);
    array.markers.push_back(m);
  }
  visualization_msgs::Marker m = stamped("sim_robot_truth", 0, visualization_msgs::Marker::ARROW);
  m.pose.position.x = truth.x();
  m.pose.position.y = truth.y();
  m.pose.position.z = 0.05;
  setYaw(m, truth.z());
  m.scale.x = 0.4;
  m.scale.y = 0.06;
  m.scale.z = 0.06;
  m.color = colour(0.1f, 0.3f, 0.9f, 0.9f);
  array.markers.push_back(m);
  return array;
}

}  // namespace ros_adapter
}  // namespace mptp
