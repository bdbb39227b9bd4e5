/**
 * @file world_server.h
 * @brief WorldServer: loads a world YAML and publishes its map (latched
 *        nav_msgs/OccupancyGrid `map`) and its regions, landmarks and doors
 *        (latched visualization_msgs/MarkerArray `world_markers`). It replaces
 *        map_server, which Debian does not ship.
 */
#ifndef MPTP_ROS_WORLD_SERVER_H
#define MPTP_ROS_WORLD_SERVER_H

#include <ros/ros.h>

#include <string>

#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

class WorldServer {
 public:
  /// @brief Reads `~world_file` and `~frame_id` (default "map") from `private_nh`.
  WorldServer(ros::NodeHandle nh, ros::NodeHandle private_nh);
  /// @brief Loads the world and starts publishing; the error says what and where.
  Status start();
  const world::World& world() const { return world_; }

 private:
  ros::NodeHandle nh_, private_nh_;
  std::string world_file_;
  std::string frame_id_ = "map";
  world::World world_;
  ros::Publisher map_pub_, markers_pub_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_WORLD_SERVER_H
