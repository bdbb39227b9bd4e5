/**
 * @file task_planner_server.h
 * @brief task_planner_node's logic: serves ~plan (mptp/PlanTask) with the
 *        core's TemporalPlanner, publishes the last plan latched (~last_plan,
 *        mptp/TaskMotionPlan; ~plan_path, nav_msgs/Path), and calls the
 *        motion module in-process or through belief_prm_node's ~motion_cost
 *        service (attachment_transport: service).
 */
#ifndef MPTP_ROS_TASK_PLANNER_SERVER_H
#define MPTP_ROS_TASK_PLANNER_SERVER_H

#include <mptp/PlanTask.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/plan_request.h"

namespace mptp {
namespace ros_adapter {

/// @brief The node's parameters (config/task_planner.yaml documents each).
struct TaskPlannerOptions {
  std::string world_file = "config/worlds/office.yaml";
  std::string domain_file = "pddl/office/domain.pddl";
  std::string attachment = "belief_prm";
  std::string attachment_config = "config/belief_prm.yaml";
  std::string attachment_transport = "in_process";  ///< in_process | service
  std::string motion_service = "/belief_prm/motion_cost";
  int motion_workers = 1;  ///< service transport: workers (service_attachment.h workerServices)
  /// Service transport: how long a worker that stopped answering is waited
  /// for (a respawned belief_prm_node) before the plan fails in transport [s].
  double motion_reconnect_seconds = 20.0;
  /// Service transport: "none" (a transport failure is the answer, status 9)
  /// or "in_process" (the request is planned again in this node, with the
  /// same module built from the same world, configuration, seed and density).
  std::string fallback = "none";
  int threads = 0;         ///< in_process transport: PlannerOptions::threads
  std::string cost_mode;  ///< "" = the attachment configuration's
  std::string frame_id = "map";
  double time_limit = 60.0;
  double memory_limit_mb = 4000.0;
  double epsilon = 0.01;
  std::string feasibility = "prune";
  int seed = -1;  ///< >= 0 overrides the attachment's seed
  double density = -1.0;  ///< > 0 overrides the attachment's roadmap density
  /// Extra KEY=VALUE overrides of the attachment's configuration, applied
  /// last (e.g. clearance_margin=0.1 for execution on the robot).
  std::vector<std::string> attachment_set;
  bool defer_attachment_calls = true;  ///< see PlannerOptions::defer_attachment_calls
};

/// @brief Reads the options from the private node handle.
TaskPlannerOptions readTaskPlannerOptions(const ros::NodeHandle& pnh);

class TaskPlannerServer {
 public:
  TaskPlannerServer(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// @brief Loads the world and the default attachment and advertises ~plan.
  Status start();
  /// @brief The service callback; always returns true (errors are in status/message).
  bool plan(mptp::PlanTask::Request& req, mptp::PlanTask::Response& res);

 private:
  /// The cost mode a request plans with ("" = the node's default).
  std::string costMode(const std::string& requested) const;
  ros::NodeHandle nh_, pnh_;
  TaskPlannerOptions opt_;
  /// The facade of a PlanningSetup (`in_process`: the maker left out).
  Result<std::unique_ptr<task::PlanningFacade>> makeFacade(bool in_process) const;
  std::unique_ptr<task::PlanningFacade> facade_;  ///< the request sequence and the attachment cache
  /// fallback: in_process: made at the first transport failure, then kept.
  std::unique_ptr<task::PlanningFacade> fallback_facade_;
  ros::ServiceServer service_;
  ros::Publisher plan_pub_, path_pub_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_TASK_PLANNER_SERVER_H
