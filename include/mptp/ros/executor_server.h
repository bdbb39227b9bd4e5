/**
 * @file executor_server.h
 * @brief executor_node's logic: the actionlib server `execute_plan`
 *        (mptp/ExecutePlan). It runs the core's PlanExecutor on the EKF belief
 *        (`belief`), sends `cmd_vel`, avoids obstacles seen in `scan`, watches
 *        `collisions`, gives feedback per step (action, progress, trace), and on
 *        a failure stops, asks the task planner for a new plan from the current
 *        belief and the facts achieved so far, and continues.
 */
#ifndef MPTP_ROS_EXECUTOR_SERVER_H
#define MPTP_ROS_EXECUTOR_SERVER_H

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <mptp/Collision.h>
#include <mptp/ExecutePlanAction.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mptp/execution/plan_executor.h"
#include "mptp/execution/scan_matcher.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

struct ExecutorNodeOptions {
  std::string plan_service = "/task_planner/plan";
  double rate = 20.0;               ///< control rate [Hz, sim time]
  double eta = 3.0;                 ///< trace budget during motion; <= 0: off
  double eta_factor = 1.5;          ///< fail when trace > eta * eta_factor (for eta_grace s)
  bool use_scan = true;             ///< local reactive avoidance from `scan`
  double scan_range = 1.5;          ///< obstacle points farther than this are ignored [m]
  double replan_time_limit = 60.0;  ///< [s]
  bool anytime = true;              ///< plan requests use the anytime mode (best plan within the limit)
  std::string path_follower_config = "config/path_follower.yaml";
  /// The world whose map tells wall points from other obstacles in the scan;
  /// "" treats every scan point as an obstacle to avoid.
  std::string world_file;
  /// A scan point (placed in the map with the current estimate) this close to
  /// an occupied map cell is a wall point [m]: covers the estimate's error.
  double wall_tolerance = 0.3;
  /// Localisation integrity (needs world_file): while a motion step runs, if
  /// fewer than map_match_min of the scan's points (at least
  /// map_check_min_points of them) fall on the map's walls, within
  /// max(wall_tolerance, map_check_sigmas x the belief's sigma at the point's
  /// range), for map_check_time s, the estimate disagrees with the map by more
  /// than the belief admits (an overconfident filter): the executor
  /// widens the belief (initialpose: the same mean, position sigma at least
  /// lost_position_sigma, heading sigma at least lost_heading_sigma) and
  /// replans from it, so that the new plan re-localises at landmarks.
  bool map_check = true;
  double map_match_min = 0.5;        ///< [-]
  int map_check_min_points = 40;     ///< [-]
  double map_check_time = 3.0;       ///< [s]
  double map_check_sigmas = 3.0;     ///< [-]
  double lost_position_sigma = 1.0;  ///< [m]
  double lost_heading_sigma = 0.2;   ///< [rad]
  /// Recovery by scan matching (needs world_file): when the follower has been
  /// held up by "obstacle" points for scan_match_after s (typically a wall
  /// where the estimate puts a doorway), the scan is matched against the map
  /// within the belief's error window (execution::matchScan); an accepted
  /// match re-initialises the belief (initialpose) and the executor replans.
  bool scan_match_recovery = true;
  double scan_match_after = 5.0;     ///< [s]
  double scan_match_retry = 15.0;    ///< [s] before another attempt after a rejected match
  /// Replanning around a parked obstacle (needs world_file): when a motion
  /// step times out (or is blocked) while the follower is held up by non-wall
  /// scan points, the executor records a blocked disc at them
  /// (execution::obstacleDisc: the points within obstacle_cluster of the
  /// nearest one, in the map frame by the belief mean; radius = their spread +
  /// obstacle_margin) and sends it, with the other discs recorded less than
  /// obstacle_memory s ago, as roadmap_edits "blocked:X,Y,R" with the replan.
  /// If no plan avoids them, it replans without them (waits it out).
  bool avoid_obstacles = true;
  double obstacle_cluster = 0.6;   ///< [m]
  double obstacle_margin = 0.15;   ///< [m]
  double obstacle_memory = 300.0;  ///< [s, sim time]
  /// After a rejected match, turn on the spot by this much (alternating
  /// sides) and match again with the new view [rad]; 0 disables.
  double look_around_turn = 1.2;
  double look_around_speed = 0.6;    ///< [rad/s]
  /// Lockstep with sim_node: while a goal runs, hold the simulator at most
  /// this far ahead of the control loop [s, sim time] (`sim_hold`,
  /// std_msgs/Time), so that the loop runs at `rate` of sim time however slow
  /// the machine, and sim time stands still while the executor replans or
  /// matches a scan; released when the goal ends. <= 0: no hold.
  double sim_hold_ahead = 0.25;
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
  bool requestPlan(const mptp::ExecutePlanGoal& goal, const execution::PlanExecutor* ex,
                   const std::vector<std::string>& roadmap_edits, std::vector<execution::ExecutionStep>* steps,
                   std::string* why);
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
