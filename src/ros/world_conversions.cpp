#include "mptp/ros/world_conversions.h"

#include <cmath>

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

nav_msgs::OccupancyGrid toOccupancyGrid(const world::OccupancyMap& map, const std::string& frame_id) {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame_id;
  g.info.resolution = static_cast<float>(map.resolution());
  g.info.width = static_cast<uint32_t>(map.width());
  g.info.height = static_cast<uint32_t>(map.height());
  g.info.origin.position.x = map.origin().x();
  g.info.origin.position.y = map.origin().y();
  g.info.origin.orientation.w = 1.0;
  g.data.assign(map.data().begin(), map.data().end());
  return g;
}

visualization_msgs::MarkerArray worldMarkers(const world::World& world, const std::string& frame_id) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  int id = 0;
  for (const auto& r : world.regions()) {
    Marker m = base(frame_id, "regions", id++, Marker::LINE_STRIP);
    m.scale.x = 0.05;
    m.color = r.kind == "start" ? colour(0.2f, 0.8f, 0.2f) : colour(0.9f, 0.6f, 0.2f);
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

}  // namespace ros_adapter
}  // namespace mptp
