// sim_node: the Bullet-simulated TurtleBot with its AprilTag camera (publishes /clock).
#include <ros/ros.h>

#include "mptp/ros/sim_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  mptp::ros_adapter::SimServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("sim_node: %s", status.toString().c_str());
    return 3;
  }
  server.spin();
  return 0;
}
