#include "mptp/execution/plan_executor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mptp {
namespace execution {

std::string ExecutionStep::toString() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

bool isMotionAction(const std::string& action) { return action.rfind("goto", 0) == 0; }

PlanExecutor::PlanExecutor(PlanExecutorOptions options) : opt_(std::move(options)), follower_(opt_.follower) {}

void PlanExecutor::record(const std::string& e) { events_.push_back(e); }

void PlanExecutor::restore(const std::vector<std::string>& achieved, int steps_executed, int replans, int collisions) {
  achieved_ = achieved;
  executed_ = steps_executed;
  replans_ = replans;
  collisions_ = collisions;
  std::ostringstream os;
  os << "resumed after " << steps_executed << " steps (" << achieved.size() << " facts achieved)";
  record(os.str());
}

Status PlanExecutor::setPlan(const std::vector<ExecutionStep>& steps, const Eigen::Vector3d& estimate, double now) {
  for (size_t i = 0; i < steps.size(); ++i)
    if (isMotionAction(steps[i].action) && steps[i].path.empty())
      return Status::inputError("step " + std::to_string(i + 1) + " " + steps[i].toString() +
                                " moves the robot but has no path");
  steps_ = steps;
  index_ = 0;
  eta_since_ = -1.0;
  plan_start_trace_ = -1.0;  // taken at the plan's first tick
  std::ostringstream os;
  os << "plan with " << steps.size() << " steps";
  record(os.str());
  if (!steps_.empty()) startStep(estimate, now);
  return Status::ok();
}

void PlanExecutor::startStep(const Eigen::Vector3d& estimate, double now) {
  const ExecutionStep& s = steps_[index_];
  step_start_ = now;
  eta_since_ = -1.0;
  record("start " + s.toString());
  if (isMotionAction(s.action)) {
    waiting_ = false;
    double length = 0.0;
    for (size_t k = 1; k < s.path.size(); ++k) length += (s.path[k].head<2>() - s.path[k - 1].head<2>()).norm();
    step_deadline_ = now + opt_.step_timeout_base + opt_.step_timeout_factor * length / std::max(0.05, opt_.nominal_speed);
    // The first waypoint is where the plan believed the robot to be: skip it
    // when the robot is already there.
    std::vector<Eigen::Vector3d> path = s.path;
    path_offset_ = 0;
    if (path.size() > 1 && (path.front().head<2>() - estimate.head<2>()).norm() < opt_.follower.waypoint_tolerance) {
      path.erase(path.begin());
      path_offset_ = 1;
    }
    (void)follower_.setPath(path, estimate, now);
  } else {
    waiting_ = true;
    wait_until_ = now + s.duration * opt_.wait_scale;
    step_deadline_ = wait_until_ + opt_.step_timeout_base;
  }
}

void PlanExecutor::finishStep(const std::string& how) {
  const ExecutionStep& s = steps_[index_];
  record("done " + s.toString() + (how.empty() ? "" : " (" + how + ")"));
  ++executed_;
  replans_in_a_row_ = 0;
  if ((s.action == "collect_document" || s.action == "collect_object") && !s.args.empty())
    achieved_.push_back("(collected " + s.args.back() + ")");
  if (s.action.rfind("goto_room", 0) == 0 && s.args.size() >= 2) achieved_.push_back("(visited " + s.args[1] + ")");
  if (s.action == "goto_lift" && !s.args.empty()) achieved_.push_back("(reached " + s.args.back() + ")");
  ++index_;
}

const char* failureKindName(FailureKind kind) {
  switch (kind) {
    case FailureKind::kNone: return "none";
    case FailureKind::kCollision: return "collision";
    case FailureKind::kTimeOut: return "time-out";
    case FailureKind::kUncertainty: return "uncertainty";
    case FailureKind::kPathBlocked: return "path blocked";
    case FailureKind::kAborted: return "aborted";
  }
  return "?";
}

ExecutorTick PlanExecutor::fail(FailureKind kind, const std::string& why) {
  last_failure_obstacle_ = kind == FailureKind::kPathBlocked && follower_.obstacleAhead();
  follower_.cancel();
  last_failure_ = why;
  last_failure_kind_ = kind;
  record("failure: " + why);
  ExecutorTick t;
  t.event = why;
  t.status = replans_in_a_row_ >= opt_.max_replans ? ExecutorTick::Status::kFailed : ExecutorTick::Status::kNeedReplan;
  if (t.status == ExecutorTick::Status::kFailed)
    record("giving up after " + std::to_string(replans_in_a_row_) + " replans without completing a step");
  return t;
}

ExecutorTick PlanExecutor::abortStep(const std::string& why) {
  if (index_ >= steps_.size()) {
    ExecutorTick t;
    t.status = ExecutorTick::Status::kDone;
    return t;
  }
  return fail(FailureKind::kAborted, why + " during " + steps_[index_].toString());
}

void PlanExecutor::noteReplan(const std::string& why) {
  ++replans_;
  ++replans_in_a_row_;
  record("replanned: " + why);
}

double PlanExecutor::progress() const {
  if (index_ >= steps_.size()) return 1.0;
  const ExecutionStep& s = steps_[index_];
  if (!isMotionAction(s.action)) return 0.0;
  if (s.path.empty()) return 0.0;
  return std::min(1.0, static_cast<double>(follower_.currentWaypoint()) / static_cast<double>(s.path.size()));
}

ExecutorTick PlanExecutor::tick(const Eigen::Vector3d& estimate, double trace, double now, bool collided,
                                const std::vector<Eigen::Vector2d>* obstacles,
                                const std::vector<Eigen::Vector2d>* static_points) {
  ExecutorTick t;
  if (index_ >= steps_.size()) {
    t.status = ExecutorTick::Status::kDone;
    return t;
  }
  if (collided) {
    ++collisions_;
    return fail(FailureKind::kCollision, "collision during " + steps_[index_].toString());
  }
  if (now > step_deadline_) return fail(FailureKind::kTimeOut, "time-out of " + steps_[index_].toString());
  const ExecutionStep& s = steps_[index_];
  if (waiting_) {
    if (now >= wait_until_) {
      finishStep("");
      t.event = "done " + s.toString();
      if (index_ < steps_.size()) startStep(estimate, now);
      else t.status = ExecutorTick::Status::kDone;
    }
    return t;
  }
  // Motion: the belief must stay within the budget, or near what the plan expected.
  if (plan_start_trace_ < 0.0) plan_start_trace_ = trace;
  double limit = opt_.eta;
  // A plan made from an uncertain belief (e.g. after a replan for the
  // uncertainty) starts above the budget: its first step is what brings the
  // trace down, and fails only if the trace grows well beyond where it began.
  if (index_ == 0) limit = std::max(limit, opt_.trace_factor * plan_start_trace_);
  if (!s.planned_trace.empty()) {
    const size_t k = std::min(s.planned_trace.size() - 1, follower_.currentWaypoint() + path_offset_);
    limit = std::max(limit, opt_.trace_factor * s.planned_trace[k]);
  }
  if (opt_.eta > 0 && trace > limit) {
    if (eta_since_ < 0) eta_since_ = now;
    if (now - eta_since_ >= opt_.eta_grace) {
      std::ostringstream os;
      os << "uncertainty above eta: trace " << trace << " > " << limit << " during " << s.toString();
      return fail(FailureKind::kUncertainty, os.str());
    }
  } else {
    eta_since_ = -1.0;
  }
  const FollowCommand c = follower_.update(estimate, now, obstacles, static_points);
  t.v = c.v;
  t.w = c.w;
  if (c.status == FollowStatus::kBlocked)
    return fail(FailureKind::kPathBlocked, "path blocked during " + s.toString() + ": " + follower_.statusMessage());
  if (c.status == FollowStatus::kReached) {
    finishStep("");
    t.event = "done " + s.toString();
    t.v = t.w = 0.0;
    if (index_ < steps_.size()) startStep(estimate, now);
    else t.status = ExecutorTick::Status::kDone;
  }
  return t;
}

}  // namespace execution
}  // namespace mptp
