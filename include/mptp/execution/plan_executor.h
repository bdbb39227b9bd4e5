/**
 * @file plan_executor.h
 * @brief The plan dispatcher (ROS-free): runs a task-motion plan step by step
 *        on a robot whose pose estimate it is given each tick. Motion steps
 *        (goto_region, goto_lift, goto_room, goto_door, goto_room_via_door,
 *        goto_*) follow the step's planned path with the core's PathFollower
 *        steering on the estimate; other steps (collect_document, ...) wait
 *        for their duration, scaled. It detects failures — a collision, the
 *        belief's trace above η, a blocked path, a step time-out — stops, and
 *        asks for a new plan from the current belief and the facts achieved
 *        so far. Every outcome is recorded as an event.
 */
#ifndef MPTP_EXECUTION_PLAN_EXECUTOR_H
#define MPTP_EXECUTION_PLAN_EXECUTOR_H

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/execution/path_follower.h"

namespace mptp {
namespace execution {

/// @brief One step of the plan to execute.
struct ExecutionStep {
  std::string action;                  ///< schema name
  std::vector<std::string> args;
  double duration = 0.0;               ///< planned duration [PDDL time units]
  std::vector<Eigen::Vector3d> path;   ///< planned waypoints (x, y, theta); empty: no motion
  std::vector<double> planned_trace;   ///< the plan's tr(Σ) at each waypoint (optional)
  /// @brief "(goto_region r s c3)".
  std::string toString() const;
};

struct PlanExecutorOptions {
  /// Execution fails when the belief's trace exceeds max(eta, trace_factor x
  /// the plan's trace at the current waypoint) for eta_grace seconds: the
  /// robot is then much less certain than the plan assumed. During a plan's
  /// first step the limit is at least trace_factor x the trace the plan
  /// started from (a plan from an uncertain belief starts above eta). <= 0
  /// disables.
  double eta = 3.0;                  ///< [m² + rad²]
  double trace_factor = 2.0;
  double eta_grace = 2.0;            ///< the trace must stay above eta this long to fail [s]
  double wait_scale = 0.25;          ///< a non-motion step waits duration * wait_scale [s]
  double step_timeout_base = 60.0;   ///< a motion step fails after base + factor * path length / speed [s]
  double step_timeout_factor = 3.0;
  double nominal_speed = 0.3;        ///< [m/s] for the time-out
  int max_replans = 5;               ///< give up after this many replans in a row without a step completed
  PathFollowerOptions follower;
};

/// @brief Why a step failed (Nav2 style: typed, not by message prefix).
enum class FailureKind {
  kNone,         ///< no step has failed
  kCollision,    ///< a contact was reported
  kTimeOut,      ///< the step's time-out passed
  kUncertainty,  ///< the belief's trace stayed above the limit for eta_grace
  kPathBlocked,  ///< the follower made no progress (PathFollower kBlocked)
  kAborted,      ///< failed from outside (abortStep: e.g. localisation lost)
};
/// @brief "collision", "time-out", ...
const char* failureKindName(FailureKind kind);

/// @brief What the executor asks the robot to do, and what happened.
struct ExecutorTick {
  enum class Status {
    kRunning,      ///< keep sending (v, w)
    kNeedReplan,   ///< stopped: ask the planner for a plan from `replan_reason`'s state
    kDone,         ///< every step done
    kFailed,       ///< gave up (too many replans)
  } status = Status::kRunning;
  double v = 0.0, w = 0.0;
  std::string event;  ///< non-empty when something happened this tick
};

class PlanExecutor {
 public:
  explicit PlanExecutor(PlanExecutorOptions options = {});

  /// @brief Carries over what an earlier executor of the same mission did
  ///        (a restarted executor node: execution/mission_record.h): the
  ///        achieved facts and the counters go on from these. Call before
  ///        setPlan; records the resumption as an event.
  void restore(const std::vector<std::string>& achieved, int steps_executed, int replans, int collisions);

  /// @brief Starts (or restarts after a replan) on `steps`, at time `now`.
  Status setPlan(const std::vector<ExecutionStep>& steps, const Eigen::Vector3d& estimate, double now);

  /**
   * @brief One control tick.
   * @param estimate    current pose estimate (x, y, theta), map frame
   * @param trace       trace of the current belief covariance
   * @param now         time [s]
   * @param collided    a contact was reported since the last tick
   * @param obstacles   optional obstacle points in the robot frame
   * @param static_points optional static-map (wall) points in the robot frame
   *                    (PathFollower::update)
   */
  ExecutorTick tick(const Eigen::Vector3d& estimate, double trace, double now, bool collided,
                    const std::vector<Eigen::Vector2d>* obstacles = nullptr,
                    const std::vector<Eigen::Vector2d>* static_points = nullptr);

  /// @brief Facts achieved so far, as the planner's request takes them:
  ///        "(collected c3)" after collect_document/collect_object, "(visited r2)"
  ///        after goto_room*, "(reached l)" after goto_lift.
  const std::vector<std::string>& achievedFacts() const { return achieved_; }
  const std::vector<std::string>& events() const { return events_; }
  size_t stepIndex() const { return index_; }
  size_t stepCount() const { return steps_.size(); }
  const ExecutionStep* currentStep() const { return index_ < steps_.size() ? &steps_[index_] : nullptr; }
  /// @brief Progress in [0, 1] along the current step.
  double progress() const;
  int replans() const { return replans_; }
  int stepsExecuted() const { return executed_; }
  int collisions() const { return collisions_; }
  /// @brief Fails the current step from outside (e.g. the localisation was
  ///        found inconsistent with the map): stops, records `why`, and asks
  ///        for a replan (or gives up after max_replans), as tick() does.
  ExecutorTick abortStep(const std::string& why);
  /// @brief Records that a replan was answered (counts towards max_replans).
  void noteReplan(const std::string& why);
  /// @brief Records an event from outside (e.g. the executor node's recoveries).
  void noteEvent(const std::string& event) { record(event); }
  const std::string& lastFailure() const { return last_failure_; }
  FailureKind lastFailureKind() const { return last_failure_kind_; }
  /// @brief For kPathBlocked: obstacle points (not walls) held the robot up.
  bool lastFailureObstacleAhead() const { return last_failure_obstacle_; }
  /// @brief The path follower of the motion steps (e.g. for heldSince()).
  const PathFollower& follower() const { return follower_; }

 private:
  void startStep(const Eigen::Vector3d& estimate, double now);
  void finishStep(const std::string& how);
  ExecutorTick fail(FailureKind kind, const std::string& why);
  void record(const std::string& e);

  PlanExecutorOptions opt_;
  PathFollower follower_;
  std::vector<ExecutionStep> steps_;
  size_t index_ = 0;
  double step_start_ = 0.0;
  double step_deadline_ = 0.0;
  double eta_since_ = -1.0;
  size_t path_offset_ = 0;  ///< waypoints skipped at the start of the current step
  bool waiting_ = false;
  double wait_until_ = 0.0;
  std::vector<std::string> achieved_;
  std::vector<std::string> events_;
  std::string last_failure_;
  FailureKind last_failure_kind_ = FailureKind::kNone;
  bool last_failure_obstacle_ = false;
  int replans_ = 0, executed_ = 0, collisions_ = 0;
  int replans_in_a_row_ = 0;  ///< since the last completed step
  double plan_start_trace_ = -1.0;  ///< the trace at the current plan's first tick
};

/// @brief True for the actions that move the robot (goto_*).
bool isMotionAction(const std::string& action);

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_PLAN_EXECUTOR_H
