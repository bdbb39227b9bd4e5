#include "mptp/ros/world_server.h"

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include "mptp/ros/markers.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

WorldServer::WorldServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh) {
  readParam(private_nh_, "world_file", world_file_);
  readParam(private_nh_, "frame_id", frame_id_);
}

Status WorldServer::start() {
  if (world_file_.empty()) return Status::inputError("parameter ~world_file is not set");
  auto loaded = world::World::load(resolvePackagePath(world_file_));
  if (!loaded) return loaded.status();
  world_ = std::move(loaded).value();
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, /*latch=*/true);
  nav_msgs::OccupancyGrid grid = toOccupancyGrid(world_.map(), frame_id_);
  grid.header.stamp = ros::Time::now();
  grid.info.map_load_time = grid.header.stamp;
  map_pub_.publish(grid);
  markers_pub_.publish(worldMarkers(world_, frame_id_));
  ROS_INFO("world_server: world '%s' from %s: %dx%d cells at %.3f m, %zu regions, %zu landmarks, %zu doors",
           world_.name().c_str(), world_file_.c_str(), world_.map().width(), world_.map().height(),
           world_.map().resolution(), world_.regions().size(), world_.landmarks().size(),
           world_.doors().size());
  return Status::ok();
}

}  // namespace ros_adapter
}  // namespace mptp
