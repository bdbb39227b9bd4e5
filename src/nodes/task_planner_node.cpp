// task_planner_node: serves ~plan (mptp/PlanTask) with the MPTP temporal planner.
#include <ros/ros.h>

#include "mptp/ros/task_planner_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "task_planner");
  mptp::ros_adapter::TaskPlannerServer server{ros::NodeHandle(), ros::NodeHandle("~")};
  const mptp::Status status = server.start();
  if (!status) {
    ROS_FATAL("task_planner: %s", status.message().c_str());
    return 3;
  }
  ros::AsyncSpinner spinner(2);  // the plan service may call the motion service
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
