// sim_trial_node: one trial of the executed Monte Carlo (issue 13 item 4, the
// paper's Fig. BSP and BSP2 trials, bench/sim_monte_carlo.sh). It asks the
// task planner for a plan (~goal_regions, ~cost_mode), keeps its first
// ~steps steps (0: all; the office trial s -> c3 is the first step of the c3
// mission), and has the executor follow it on the estimate: the launch
// (bench/sim_monte_carlo.launch) turns off replanning, scan stops, obstacle
// avoidance and scan-matching recovery, so that no recovery hides a
// collision. The trial ends at the first contact the simulator reports
// (`collisions`), like the model-based Monte Carlo's stop_on_collision, or
// when the executor ends the plan. It writes the true pose and the EKF
// belief over time to ~trace_file (the mptp_monte_carlo trace columns, with
// ~run as the run number) and prints one line for the script:
//
//   sim_trial run=R collided=0|1 contact_t=T contact_x=X contact_y=Y status=S time=T completed=0|1
//             final_error=E final_trace=TR observations=-
//
// Exits 0 when the trial ran (whatever its outcome), 3 when it could not
// (no plan, no executor).
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <mptp/Collision.h>
#include <mptp/ExecutePlanAction.h>
#include <mptp/PlanTask.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2/utils.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mptp/ros/msg_conversions.h"

namespace {

struct Recorder {
  std::mutex mutex;
  std::map<ros::Time, Eigen::Vector3d> truth;
  std::map<ros::Time, mptp::belief::Belief> beliefs;
  std::vector<mptp::Collision> contacts;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_trial");
  ros::NodeHandle nh, pnh("~");
  std::vector<std::string> goals;
  std::string cost_mode, trace_file, plan_service = "/task_planner/plan";
  int steps = 0, run = 0;
  double max_sim_time = 600.0, plan_time_limit = 60.0;
  pnh.getParam("goal_regions", goals);
  pnh.param<std::string>("cost_mode", cost_mode, "");
  pnh.param<std::string>("trace_file", trace_file, "");
  pnh.param<std::string>("plan_service", plan_service, plan_service);
  pnh.param("steps", steps, steps);
  pnh.param("run", run, run);
  pnh.param("max_sim_time", max_sim_time, max_sim_time);
  pnh.param("plan_time_limit", plan_time_limit, plan_time_limit);
  if (goals.empty()) {
    ROS_FATAL("sim_trial: ~goal_regions is empty");
    return 3;
  }
  Recorder rec;
  ros::Subscriber truth_sub = nh.subscribe<nav_msgs::Odometry>(
      "/ground_truth", 500, [&rec](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.truth[m->header.stamp] =
            Eigen::Vector3d(m->pose.pose.position.x, m->pose.pose.position.y, tf2::getYaw(m->pose.pose.orientation));
      });
  ros::Subscriber belief_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/belief", 500, [&rec](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        const auto b = mptp::ros_adapter::beliefFromPoseWithCovariance(m->pose);
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.beliefs[m->header.stamp] = b;
      });
  ros::Subscriber contact_sub = nh.subscribe<mptp::Collision>("/collisions", 100, [&rec](const mptp::Collision::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(rec.mutex);
    rec.contacts.push_back(*m);
  });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // The plan, as the executor would ask for it.
  if (!ros::service::waitForService(plan_service, ros::Duration(120.0))) {
    ROS_FATAL("sim_trial: %s is not available", plan_service.c_str());
    return 3;
  }
  mptp::PlanTask plan;
  plan.request.goal_regions = goals;
  plan.request.cost_mode = cost_mode;
  plan.request.time_limit = plan_time_limit;
  if (!ros::service::call(plan_service, plan) || plan.response.status != 0) {
    ROS_FATAL("sim_trial: no plan (status %d): %s", plan.response.status, plan.response.message.c_str());
    return 3;
  }
  mptp::ExecutePlanGoal goal;
  goal.plan = plan.response.plan;
  if (steps > 0 && static_cast<int>(goal.plan.steps.size()) > steps) goal.plan.steps.resize(static_cast<size_t>(steps));
  goal.goal_regions = goals;
  goal.cost_mode = cost_mode;
  std::string plan_text;
  for (const auto& s : goal.plan.steps) plan_text += " " + s.action;
  ROS_INFO("sim_trial: run %d, %s cost, executing%s", run, cost_mode.c_str(), plan_text.c_str());

  actionlib::SimpleActionClient<mptp::ExecutePlanAction> client("execute_plan", true);
  if (!client.waitForServer(ros::Duration(120.0))) {
    ROS_FATAL("sim_trial: execute_plan is not available");
    return 3;
  }
  ros::Time start = ros::Time::now();
  while (ros::ok() && start.isZero()) {  // the simulator's clock has not started yet
    ros::WallDuration(0.05).sleep();
    start = ros::Time::now();
  }
  client.sendGoal(goal);
  bool collided = false;
  while (ros::ok()) {
    if (client.getState().isDone()) break;
    {
      std::lock_guard<std::mutex> lock(rec.mutex);
      collided = !rec.contacts.empty();
    }
    if (collided) {  // stop at the first contact, as the model-based trials do
      client.cancelGoal();
      client.waitForResult(ros::Duration(10.0));
      break;
    }
    if ((ros::Time::now() - start).toSec() > max_sim_time) {
      ROS_WARN("sim_trial: no result after %.0f s of sim time", max_sim_time);
      client.cancelGoal();
      client.waitForResult(ros::Duration(10.0));
      break;
    }
    ros::WallDuration(0.02).sleep();
  }
  const auto state = client.getState();
  mptp::ExecutePlanResult result;
  if (client.getResult()) result = *client.getResult();
  std::lock_guard<std::mutex> lock(rec.mutex);
  collided = !rec.contacts.empty();
  const bool completed = !collided && state == actionlib::SimpleClientGoalState::SUCCEEDED && result.status == 0;
  double contact_t = NAN, contact_x = NAN, contact_y = NAN;
  if (collided) {
    const auto& c = rec.contacts.front();
    contact_t = (c.header.stamp - start).toSec();
    contact_x = c.point_on_robot.x;  // map frame
    contact_y = c.point_on_robot.y;
  }
  double final_error = NAN, final_trace = NAN;
  if (!rec.beliefs.empty() && !rec.truth.empty()) {
    const auto& b = rec.beliefs.rbegin()->second;
    auto t = rec.truth.lower_bound(rec.beliefs.rbegin()->first);
    if (t == rec.truth.end()) --t;
    final_error = (t->second.head<2>() - b.mean.head<2>()).norm();
    final_trace = b.cov.trace();
  }
  if (!trace_file.empty()) {
    FILE* f = std::fopen(trace_file.c_str(), "w");
    if (f != nullptr) {
      std::fprintf(f, "run,collided,t,true_x,true_y,true_theta,est_x,est_y,est_theta\n");
      for (const auto& kv : rec.beliefs) {
        if (kv.first < start) continue;
        auto t = rec.truth.find(kv.first);
        if (t == rec.truth.end()) continue;
        std::fprintf(f, "%d,%d,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", run, collided ? 1 : 0, (kv.first - start).toSec(),
                     t->second(0), t->second(1), t->second(2), kv.second.mean(0), kv.second.mean(1),
                     kv.second.mean(2));
      }
      std::fclose(f);
    } else {
      ROS_ERROR("sim_trial: cannot write ~trace_file '%s' (a relative path is taken from the node's working "
                "directory, $ROS_HOME)", trace_file.c_str());
    }
  }
  std::printf("sim_trial run=%d collided=%d contact_t=%.2f contact_x=%.3f contact_y=%.3f status=%d time=%.1f "
              "completed=%d final_error=%.3f final_trace=%.4f steps=%zu kind=%s name=%s\n",
              run, collided ? 1 : 0, contact_t, contact_x, contact_y, result.status, result.execution_time,
              completed ? 1 : 0, final_error, final_trace, goal.plan.steps.size(),
              collided ? rec.contacts.front().kind.c_str() : "-", collided ? rec.contacts.front().name.c_str() : "-");
  std::fflush(stdout);
  return 0;
}
