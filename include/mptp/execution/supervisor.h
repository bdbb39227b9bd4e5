/**
 * @file supervisor.h
 * @brief Execution supervision: the policy that keeps a mission going when the
 *        robot's estimate, the map and the world disagree. It wraps a
 *        PlanExecutor (which follows the plan step by step) and decides, each
 *        control tick, from a typed FailureKind and what the robot perceives,
 *        one of (as Nav2's behaviour tree decides its recoveries):
 *
 *  - continue: send the executor's (v, w);
 *  - re-localise: a scan matched against the map within the belief's window
 *    was accepted (held up in front of what the estimate calls open space, or
 *    blocked by a wall it did not expect): reset the belief to the match;
 *  - widen: the scan's points have disagreed with the map's walls for a while
 *    (an overconfident filter): reset the belief to the same mean with at
 *    least lost_position_sigma / lost_heading_sigma, then replan;
 *  - turn for a view: a scan match was rejected as ambiguous; turn on the
 *    spot (alternating sides) and match again with the new view;
 *  - replan with blocks: a step failed; replan from the current belief,
 *    keeping clear of the obstacles recorded when a step timed out, or was
 *    blocked, behind non-wall scan points (ObstacleMemory);
 *  - replan without: no plan avoids the blocks; forget them and wait it out;
 *  - abort: the executor gave up, or no plan could be had.
 *
 * ROS-free: the executor node turns the actions into messages (cmd_vel,
 * initialpose, the PlanTask call) and feeds the answers back.
 */
#ifndef MPTP_EXECUTION_SUPERVISOR_H
#define MPTP_EXECUTION_SUPERVISOR_H

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/execution/obstacle_memory.h"
#include "mptp/execution/plan_executor.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {

/// @brief The policy's parameters (config/executor.yaml documents each).
struct SupervisorOptions {
  bool use_scan = true;          ///< local reactive avoidance from the scan
  double wall_tolerance = 0.3;   ///< a scan point this close to a map wall is a wall point [m]
  bool map_check = true;
  double map_match_min = 0.5;     ///< [-]
  int map_check_min_points = 40;  ///< [-]
  double map_check_time = 3.0;    ///< [s]
  double map_check_sigmas = 3.0;  ///< [-]
  double lost_position_sigma = 1.0;  ///< [m]
  double lost_heading_sigma = 0.2;   ///< [rad]
  bool scan_match_recovery = true;
  double scan_match_after = 5.0;  ///< [s]
  double scan_match_retry = 15.0; ///< [s]
  bool avoid_obstacles = true;
  double obstacle_cluster = 0.6;   ///< [m]
  double obstacle_margin = 0.15;   ///< [m]
  double obstacle_memory = 300.0;  ///< [s]
  double look_around_turn = 1.2;   ///< [rad]; 0 disables
  double look_around_speed = 0.6;  ///< [rad/s]
};

/// @brief Checks ranges; kInputError naming the first bad key and why.
Status validateSupervisorOptions(const SupervisorOptions& o);

/// @brief What the robot perceives at one control tick (robot-frame points).
struct Perception {
  double now = 0.0;                      ///< [s]
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();   ///< belief mean (x, y, theta), map frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  bool collided = false;                 ///< a contact since the last tick
  std::vector<Eigen::Vector2d> near_points;  ///< scan points within the avoidance range
  std::vector<Eigen::Vector2d> scan_points;  ///< every scan point
  std::vector<Eigen::Vector2d> free_rays;    ///< rays without a hit, at the scan's range
};

/// @brief The supervisor's decisions.
enum class Decision {
  kContinue,          ///< send (v, w)
  kRelocalise,        ///< reset the belief to (pose, covariance): a scan match was accepted
  kWiden,             ///< reset the belief to (pose, covariance): the same mean, wider
  kTurnForView,       ///< send (v, w): a turn on the spot for another view
  kReplanWithBlocks,  ///< ask for a plan from the current belief with `edits` in force
  kReplanWithout,     ///< ask again with Action::edits: without the oldest block, or without any
  kDone,              ///< the mission is complete
  kAbort,             ///< give up: `why`
};
const char* decisionName(Decision d);

/// @brief One decision with what it needs.
struct Action {
  Decision decision = Decision::kContinue;
  double v = 0.0, w = 0.0;  ///< kContinue, kTurnForView
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();          ///< kRelocalise, kWiden
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();    ///< kRelocalise, kWiden
  std::vector<std::string> edits;  ///< kReplanWithBlocks: roadmap edits "blocked:X,Y,R"
  std::string why;                 ///< a log line: what was decided and why
};

/// @brief A tick's actions, in the order to carry them out (e.g. re-localise,
///        then replan), and the executor's tick (for feedback).
struct SupervisorTick {
  std::vector<Action> actions;
  std::vector<std::string> log;  ///< what was considered and not acted on (e.g. a rejected scan match)
  bool stop_first = false;  ///< the robot was stopped for a scan match this tick
  ExecutorTick executor;
};

class Supervisor {
 public:
  /// @param world the map that tells walls from other obstacles; nullptr: every
  ///        scan point is an obstacle, and no map check, scan matching or
  ///        obstacle recording is done.
  Supervisor(const world::World* world, SupervisorOptions options, PlanExecutorOptions executor_options);

  /// @brief PlanExecutor::restore: a mission resumed by a restarted executor.
  void restore(const std::vector<std::string>& achieved, int steps_executed, int replans, int collisions) {
    ex_.restore(achieved, steps_executed, replans, collisions);
  }

  /// @brief Starts on `steps`. One supervisor runs one mission (goal).
  Status start(const std::vector<ExecutionStep>& steps, const Eigen::Vector3d& estimate, double now);

  /// @brief One control tick. The last action is kContinue, kTurnForView,
  ///        kReplanWithBlocks, kDone or kAbort; a kRelocalise or kWiden may
  ///        precede it.
  SupervisorTick tick(const Perception& p);

  /**
   * @brief The planner's answer to a replan (kReplanWithBlocks or
   *        kReplanWithout): `planned` with `steps`, or not, with `why`.
   *        Returns kContinue (the new plan runs), kReplanWithout (no plan
   *        around the blocks: ask again with Action::edits, the blocks but
   *        the oldest while more than one is held, else none) or kAbort.
   */
  Action onReplan(bool planned, const std::vector<ExecutionStep>& steps, const std::string& why,
                  const Eigen::Vector3d& estimate, double now);

  const PlanExecutor& executor() const { return ex_; }
  const ObstacleMemory& obstacles() const { return blocked_; }

 private:
  /// Scan matching within the belief's window; an accepted match is a kRelocalise.
  bool tryRelocalise(const Perception& p, Action* out, std::string* log) const;

  const world::World* world_;
  SupervisorOptions opt_;
  PlanExecutor ex_;
  ObstacleMemory blocked_;
  double mismatch_since_ = -1.0;   ///< since the scan disagrees with the map [s]
  double scan_match_next_ = 0.0;   ///< no scan-match recovery before this time [s]
  double look_until_ = -1.0;       ///< turning on the spot until this time [s]
  bool look_match_pending_ = false;
  double look_sign_ = 1.0;
  std::string replan_note_;        ///< why the pending replan was asked
  std::string around_;             ///< the obstacle the pending replan keeps clear of
  std::vector<std::string> pending_edits_;
};

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_SUPERVISOR_H
