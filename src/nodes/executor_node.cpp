// executor_node: the actionlib server execute_plan (mptp/ExecutePlan).
#include <ros/ros.h>

#include "mptp/ros/executor_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "executor");
  mptp::ros_adapter::ExecutorServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("executor: %s", status.message().c_str());
    return 3;
  }
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
