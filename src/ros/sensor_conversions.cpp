// The ROS conversions of sensor_conversions.h for the simulator and sensors:
// orientations, odometry, contacts, doors, tag detections, camera images and
// the occupancy grid (the planning ones are in msg_conversions.cpp).
#include "mptp/ros/sensor_conversions.h"

#include <tf2/LinearMath/Quaternion.h>

namespace mptp {
namespace ros_adapter {

geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}

nav_msgs::Odometry toOdometry(const Eigen::Vector3d& pose, double v, double w, const ros::Time& stamp,
                              const std::string& frame_id, const std::string& child_frame_id) {
  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.pose.pose.position.x = pose.x();
  msg.pose.pose.position.y = pose.y();
  msg.pose.pose.orientation = yawToQuaternion(pose.z());
  msg.twist.twist.linear.x = v;
  msg.twist.twist.angular.z = w;
  return msg;
}

namespace {
geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

const char* bodyKindName(sim::BodyKind kind) {
  switch (kind) {
    case sim::BodyKind::kWall: return mptp::Collision::KIND_WALL.c_str();
    case sim::BodyKind::kDoor: return mptp::Collision::KIND_DOOR.c_str();
    case sim::BodyKind::kObstacle: return mptp::Collision::KIND_OBSTACLE.c_str();
  }
  return "unknown";
}

std::string openingName(world::Door::Opening opening) {
  switch (opening) {
    case world::Door::Opening::kHuman: return mptp::DoorState::OPENING_HUMAN;
    case world::Door::Opening::kAutomatic: return mptp::DoorState::OPENING_AUTOMATIC;
    case world::Door::Opening::kOpen: return mptp::DoorState::OPENING_OPEN;
  }
  return "unknown";
}

const char* overrideName(sim::DoorOverride mode) {
  switch (mode) {
    case sim::DoorOverride::kNone: return "none";
    case sim::DoorOverride::kForceOpen: return "force_open";
    case sim::DoorOverride::kForceClosed: return "force_closed";
  }
  return "unknown";
}
}  // namespace

mptp::Collision toMessage(const sim::ContactEvent& c, const std::string& frame_id) {
  mptp::Collision msg;
  msg.header.stamp = ros::Time(c.time);
  msg.header.frame_id = frame_id;
  msg.kind = bodyKindName(c.kind);
  msg.name = c.other;
  msg.point_on_robot = toPoint(c.point_on_robot);
  msg.point_on_other = toPoint(c.point_on_other);
  msg.normal.x = c.normal.x();
  msg.normal.y = c.normal.y();
  msg.normal.z = c.normal.z();
  msg.distance = c.distance;
  msg.blocked = c.blocked;
  return msg;
}

mptp::DoorStateArray toMessage(const std::vector<sim::DoorStatus>& doors, const ros::Time& stamp,
                               const std::string& frame_id) {
  mptp::DoorStateArray msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id;
  for (const sim::DoorStatus& d : doors) {
    mptp::DoorState s;
    s.name = d.name;
    s.opening = openingName(d.opening);
    s.open = d.open;
    s.override_mode = overrideName(d.override_mode);
    s.waited = d.waited;
    msg.doors.push_back(s);
  }
  return msg;
}

mptp::TagDetection toMessage(const sim::Detection& d) {
  mptp::TagDetection det;
  det.tag_id = d.tag_id;
  det.landmark = d.landmark;
  det.range = d.range;
  det.bearing = d.bearing;
  det.decision_margin = d.decision_margin;
  det.hamming = d.hamming;
  det.position = toPoint(d.position_base);
  return det;
}

sensor_msgs::Image toImage(const cv::Mat& image, const std_msgs::Header& header) {
  sensor_msgs::Image img;
  img.header = header;
  img.height = static_cast<uint32_t>(image.rows);
  img.width = static_cast<uint32_t>(image.cols);
  img.encoding = "mono8";
  img.is_bigendian = 0;
  img.step = static_cast<uint32_t>(image.cols);
  img.data.resize(static_cast<size_t>(image.rows) * image.cols);
  for (int r = 0; r < image.rows; ++r)
    std::copy(image.ptr<uint8_t>(r), image.ptr<uint8_t>(r) + image.cols,
              img.data.begin() + static_cast<long>(r) * image.cols);
  return img;
}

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

}  // namespace ros_adapter
}  // namespace mptp
