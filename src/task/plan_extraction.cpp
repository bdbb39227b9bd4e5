// Plan extraction (planner_internal.h): from a goal node to the PlanResult,
// the statistics, and the plan's and status's text.
#include "planner_internal.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/pddl/plan.h"

namespace mptp {
namespace task {

const char* planStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOptimal: return "optimal";
    case PlanStatus::kBestFound: return "best found";
    case PlanStatus::kUnsolvable: return "unsolvable";
    case PlanStatus::kNoFeasiblePlan: return "no feasible plan";
    case PlanStatus::kTimeLimit: return "time limit";
    case PlanStatus::kMemoryLimit: return "memory limit";
    case PlanStatus::kInputError: return "input error";
    case PlanStatus::kTransportFailure: return "transport failure";
  }
  return "unknown";
}

StatusCode PlanResult::statusCode() const {
  switch (status) {
    case PlanStatus::kOptimal:
    case PlanStatus::kBestFound: return StatusCode::kOk;
    case PlanStatus::kUnsolvable:
    case PlanStatus::kNoFeasiblePlan: return StatusCode::kUnsolvable;
    case PlanStatus::kInputError: return StatusCode::kInputError;
    case PlanStatus::kTimeLimit: return StatusCode::kTimeLimit;
    case PlanStatus::kMemoryLimit: return StatusCode::kMemoryLimit;
    case PlanStatus::kTransportFailure: return StatusCode::kTransportFailure;
  }
  return StatusCode::kInputError;
}

int PlanResult::exitCode() const { return static_cast<int>(statusCode()); }

std::string PlanStep::actionString() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

PlanResult TemporalPlanner::Impl::makePlan(const Node& goal, PlanStatus status) const {
  PlanResult r;
  r.status = status;
  std::vector<const StepNode*> chain;
  for (const StepNode* s = goal.last.get(); s != nullptr; s = s->parent.get()) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  std::map<int, size_t> step_of_point;
  for (const StepNode* s : chain) {
    const GroundAction& ga = task_.actions[static_cast<size_t>(s->action)];
    if (s->kind == SnapKind::kEnd) {
      auto it = step_of_point.find(s->start_point);
      if (it == step_of_point.end()) continue;
      PlanStep& ps = r.steps[it->second];
      ps.duration = goal.earliest[static_cast<size_t>(s->point)] - ps.start;
      ps.cost += s->metric_delta;
      continue;
    }
    PlanStep ps;
    ps.ground_action = s->action;
    ps.action = ga.name;
    ps.args = ga.args;
    ps.start = goal.earliest[static_cast<size_t>(s->point)];
    ps.durative = ga.durative;
    ps.cost = s->metric_delta;
    if (s->record) {
      ps.attachment_called = true;
      ps.attachment_values = s->record->values;
      ps.motion_plan = s->record->motion_plan;
      ps.feasible = s->record->feasible;
      ps.infeasible_reason = s->record->reason;
    }
    step_of_point[s->point] = r.steps.size();
    r.steps.push_back(std::move(ps));
  }
  std::stable_sort(r.steps.begin(), r.steps.end(),
                   [](const PlanStep& a, const PlanStep& b) { return a.start < b.start - 1e-12; });
  for (double t : goal.earliest) r.makespan = std::max(r.makespan, t);
  r.cost = minimize_ ? goal.g : -goal.g;
  if (task_.metric.present && metric_uses_time_) r.cost = task_.metric.expression.evaluate(goal.vars, 0.0, r.makespan);
  return r;
}

void TemporalPlanner::Impl::report(PlanResult* r) const {
  r->stats = stats_;
  r->stats.total_seconds = elapsed();
  r->stats.peak_memory_mb = std::max(stats_.peak_memory_mb, residentMemoryMb());
}

std::string formatPlan(const PlanResult& result, double epsilon, bool with_step_comments) {
  int decimals = 3;
  if (epsilon > 0) decimals = std::max(3, static_cast<int>(std::ceil(-std::log10(epsilon))) + 1);
  std::ostringstream os;
  os << std::fixed;
  for (const auto& s : result.steps) {
    // More decimals where `decimals` would not read back as planned (e.g. a
    // domain's (= ?duration 356.799988)).
    os << pddl::printPlanNumber(s.start, decimals) << ": " << s.actionString();
    if (s.durative) os << " [" << pddl::printPlanNumber(s.duration, decimals) << "]";
    if (with_step_comments) {
      os << " ; cost " << std::setprecision(3) << s.cost;
      if (s.attachment_values.length)
        os << ", length " << std::setprecision(2) << *s.attachment_values.length << " m";
      if (!s.feasible) os << ", INFEASIBLE: " << s.infeasible_reason;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace task
}  // namespace mptp
