/**
 * @file executor_server.h
 * @brief executor_node's logic: the actionlib server `execute_plan`
 *        (mptp/ExecutePlan). Message I/O around the core's
 *        execution::Supervisor (supervisor.h), which holds the policy: it
 *        reads the EKF belief (`belief`), the `scan` and the `collisions`,
 *        and carries out the supervisor's decisions: `cmd_vel`, a belief reset
 *        (`initialpose`), a replan through the task planner's ~plan from the
 *        current belief and the facts achieved so far; feedback per step
 *        (action, progress, trace).
 */
#ifndef MPTP_ROS_EXECUTOR_SERVER_H
#define MPTP_ROS_EXECUTOR_SERVER_H

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <mptp/Collision.h>
#include <mptp/ExecutePlanAction.h>
#include <mptp/PlanTask.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mptp/execution/supervisor.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

/// @brief The node's parameters (config/executor.yaml documents each).
struct ExecutorNodeOptions {
  std::string plan_service = "/task_planner/plan";
  double rate = 20.0;               ///< control rate [Hz, sim time]
  double eta = 3.0;                 ///< trace budget during motion; <= 0: off
  double eta_factor = 1.5;          ///< fail when trace > eta * eta_factor (for eta_grace s)
  double scan_range = 1.5;          ///< obstacle points farther than this are ignored [m]
  double replan_time_limit = 60.0;  ///< [s]
  bool anytime = true;              ///< plan requests use the anytime mode (best plan within the limit)
  std::string path_follower_config = "config/path_follower.yaml";
  /// The world whose map tells wall points from other obstacles in the scan
  /// (and that the map check and scan matching use); "" treats every scan
  /// point as an obstacle to avoid.
  std::string world_file;
  /// Lockstep with sim_node: while a goal runs, hold the simulator at most
  /// this far ahead of the control loop [s, sim time] (`sim_hold`,
  /// std_msgs/Time), so that the loop runs at `rate` of sim time however slow
  /// the machine, and sim time stands still while the executor replans or
  /// matches a scan; released when the goal ends. <= 0: no hold.
  double sim_hold_ahead = 0.25;
  /// A plan request that fails in transport (the plan service is gone or
  /// answers TRANSPORT_FAILURE) is sent again up to this many times, after
  /// replan_backoff, 2 replan_backoff, 4 replan_backoff, ... [s, wall time].
  int replan_retries = 5;
  double replan_backoff = 0.5;
  /// Where a goal with a mission_id keeps its mission record
  /// (execution/mission_record.h); "" = $ROS_HOME/mptp_missions
  /// ($HOME/.ros/mptp_missions without ROS_HOME).
  std::string state_dir;
  execution::SupervisorOptions supervisor;  ///< the recovery policy
};

class ExecutorServer {
 public:
  ExecutorServer(ros::NodeHandle nh, ros::NodeHandle pnh);
  Status start();

 private:
  void execute(const mptp::ExecutePlanGoalConstPtr& goal);
  void onBelief(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m);
  void onCollision(const mptp::Collision::ConstPtr& m);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& m);
  /// The belief's mean (x, y, theta).
  Eigen::Vector3d estimate();
  /// The latest belief, scan and contacts (the contacts are consumed).
  execution::Perception perceive();
  bool requestPlan(const mptp::ExecutePlanGoal& goal, const execution::PlanExecutor* ex,
                   const std::vector<std::string>& roadmap_edits, std::vector<execution::ExecutionStep>* steps,
                   std::string* why);
  /// One call of the plan service, retried with back-off while it fails in
  /// transport; false with `why` when every attempt failed.
  bool callPlanService(mptp::PlanTask& srv, std::string* why);
  void stopRobot();
  /// @brief Publishes sim_hold: now + sim_hold_ahead, or 0 (release).
  void holdSim(bool release = false);
  /// Publishes `initialpose` (mean, x/y/yaw covariance) and waits until the
  /// belief reflects it (or ~2 s of wall time).
  void resetBelief(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov);

  ros::NodeHandle nh_, pnh_;
  ExecutorNodeOptions opt_;
  execution::PlanExecutorOptions exec_opt_;
  std::unique_ptr<actionlib::SimpleActionServer<mptp::ExecutePlanAction>> server_;
  ros::Subscriber belief_sub_, collision_sub_, scan_sub_;
  ros::Publisher cmd_pub_, initial_pose_pub_, hold_pub_;
  std::mutex mutex_;
  bool have_belief_ = false;
  unsigned long belief_count_ = 0;  ///< belief messages received
  geometry_msgs::PoseWithCovarianceStamped belief_;
  int collisions_since_tick_ = 0;
  std::vector<Eigen::Vector2d> obstacles_;  ///< latest scan points within scan_range (robot frame)
  std::vector<Eigen::Vector2d> scan_all_;   ///< latest scan points at any range (robot frame)
  std::vector<Eigen::Vector2d> scan_free_;  ///< latest scan's rays without a hit, at range_max (robot frame)
  std::unique_ptr<world::World> world_;     ///< for telling walls from obstacles, if loaded
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_EXECUTOR_SERVER_H
