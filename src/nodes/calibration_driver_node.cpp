// calibration_driver_node: drives the robot through the calibration routine
// on its true pose (ground_truth), then places it at observation stops.
#include <ros/ros.h>

#include "mptp/ros/calibration_driver_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "calibration_driver");
  mptp::ros_adapter::CalibrationDriverServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("calibration_driver: %s", status.toString().c_str());
    return 3;
  }
  ros::spin();
  return server.failed() ? 1 : 0;
}
