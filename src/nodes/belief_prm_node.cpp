// belief_prm_node: the belief-space PRM motion module as a ROS service.
#include <ros/ros.h>

#include "mptp/ros/motion_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "belief_prm");
  mptp::ros_adapter::MotionServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("belief_prm: %s", status.message().c_str());
    return 3;
  }
  ros::spin();
  return 0;
}
