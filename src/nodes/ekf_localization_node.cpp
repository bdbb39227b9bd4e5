// ekf_localization_node: the paper's EKF on wheel odometry and AprilTag detections.
#include <ros/ros.h>

#include "mptp/ros/ekf_localization.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ekf_localization");
  mptp::ros_adapter::EkfLocalization node{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = node.start();
  if (!status) {
    ROS_FATAL("ekf_localization: %s", status.toString().c_str());
    return 3;
  }
  ros::spin();
  return 0;
}
