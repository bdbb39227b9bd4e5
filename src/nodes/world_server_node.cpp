// world_server_node: publishes a world's map and markers (latched).
#include <ros/ros.h>

#include "mptp/ros/world_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "world_server");
  mptp::ros_adapter::WorldServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("world_server: %s", status.message().c_str());
    return 3;
  }
  ros::spin();
  return 0;
}
