// mission_node: sends one mission (~goal_regions, ~cost_mode) to execute_plan,
// prints every step as it is executed, and exits with the mission's status
// (0 complete) so that a demo launch ends with it.
#include <actionlib/client/simple_action_client.h>
#include <mptp/ExecutePlanAction.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "mission");
  ros::NodeHandle pnh("~");
  std::vector<std::string> goals;
  std::string cost_mode;
  double timeout = 3600.0;
  pnh.getParam("goal_regions", goals);
  pnh.param<std::string>("cost_mode", cost_mode, "");
  pnh.param("timeout", timeout, timeout);
  if (goals.empty()) {
    ROS_FATAL("mission: ~goal_regions is empty");
    return 3;
  }
  actionlib::SimpleActionClient<mptp::ExecutePlanAction> client("execute_plan", true);
  if (!client.waitForServer(ros::Duration(60.0))) {
    ROS_FATAL("mission: execute_plan server not available");
    return 3;
  }
  mptp::ExecutePlanGoal goal;
  goal.goal_regions = goals;
  goal.cost_mode = cost_mode;
  std::string last_action;
  client.sendGoal(
      goal, actionlib::SimpleActionClient<mptp::ExecutePlanAction>::SimpleDoneCallback(),
      actionlib::SimpleActionClient<mptp::ExecutePlanAction>::SimpleActiveCallback(),
      [&](const mptp::ExecutePlanFeedbackConstPtr& fb) {
        if (!fb->action.empty() && fb->action != last_action) {
          last_action = fb->action;
          ROS_INFO("mission: step %d %s (trace %.3f)", fb->step_index + 1, fb->action.c_str(), fb->belief_trace);
        }
        if (!fb->event.empty()) ROS_INFO("mission: %s", fb->event.c_str());
      });
  if (!client.waitForResult(ros::Duration(timeout))) {
    ROS_ERROR("mission: no result after %.0f s", timeout);
    client.cancelGoal();
    return 4;
  }
  const auto r = client.getResult();
  ROS_INFO("mission: %s - %d steps, %d replans, %d collisions, %.1f s", r->message.c_str(), r->steps_executed,
           r->replans, r->collisions, r->execution_time);
  for (const auto& f : r->achieved_facts) ROS_INFO("mission: achieved %s", f.c_str());
  return r->status;
}
