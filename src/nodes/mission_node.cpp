// mission_node: sends one mission (~goal_regions, ~cost_mode) to execute_plan,
// prints every step as it is executed, and exits with the mission's status
// (0 complete) so that a demo launch ends with it. If the executor dies
// mid-mission and comes back (respawned), the same goal (same ~mission_id) is
// sent again and the executor resumes it (ros/mission_client.h).
#include <ros/ros.h>

#include "mptp/ros/mission_client.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mission");
  ros::NodeHandle pnh("~");
  mptp::ExecutePlanGoal goal;
  double timeout = 3600.0, server_wait = 120.0;
  pnh.getParam("goal_regions", goal.goal_regions);
  pnh.param<std::string>("cost_mode", goal.cost_mode, "");
  // "" = a new id for this run (mission-<time>-<pid>)
  pnh.param<std::string>("mission_id", goal.mission_id, "");
  pnh.param("timeout", timeout, timeout);          // [s, wall time] for the whole mission
  pnh.param("server_wait", server_wait, server_wait);  // [s, wall time] for execute_plan to (re)appear
  if (goal.goal_regions.empty()) {
    ROS_FATAL("mission: ~goal_regions is empty");
    return 3;
  }
  mptp::ros_adapter::MissionClient client("execute_plan");
  std::string last_action;
  auto r = client.run(goal, server_wait, timeout, [&](const mptp::ExecutePlanFeedback& fb) {
    if (!fb.action.empty() && fb.action != last_action) {
      last_action = fb.action;
      ROS_INFO("mission: step %d %s (trace %.3f)", fb.step_index + 1, fb.action.c_str(), fb.belief_trace);
    }
    if (!fb.event.empty()) ROS_INFO("mission: %s", fb.event.c_str());
  });
  if (!r) {
    ROS_ERROR("mission: %s", r.status().message().c_str());
    return r.status().code() == mptp::StatusCode::kTimeLimit ? 4 : 3;
  }
  const std::string resent =
      client.resends() > 0 ? " (sent " + std::to_string(client.resends()) + " more times after executor restarts)" : "";
  ROS_INFO("mission: %s - %d steps, %d replans, %d collisions, %.1f s%s", r->message.c_str(), r->steps_executed,
           r->replans, r->collisions, r->execution_time, resent.c_str());
  for (const auto& f : r->achieved_facts) ROS_INFO("mission: achieved %s", f.c_str());
  return r->status;
}
