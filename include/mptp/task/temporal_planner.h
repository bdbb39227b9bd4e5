/**
 * @file temporal_planner.h
 * @brief A POPF-style forward temporal planner (Coles, Coles, Fox & Long 2010)
 *        with semantic attachments (the paper's Algorithm 1; POPF-TIF,
 *        Bernardini et al. 2017).
 *
 * Durative actions are split into start and end snap actions. A search state
 * holds the facts, the numeric values, the running actions, the geometric
 * context of the semantic attachment, and a simple temporal network over the
 * plan's happenings, ordered as POPF orders them: a happening follows, by
 * epsilon, the happenings it depends on (achievers of what it needs, users of
 * what it deletes, writers and readers of the numeric variables it touches;
 * commuting increase/decrease of metric-only variables are not ordered). A
 * successor is kept only if its STN stays consistent, and the plan's times
 * are its earliest schedule.
 *
 * When a ground action that uses the attachment starts, the attachment is
 * called once with its trigger atoms and the state's context; its values feed
 * that action's effects and its successor context becomes the state's. The
 * context is part of duplicate detection; states with the same logical part
 * and roadmap position are also pruned by dominance (no larger cost and a
 * covariance no larger in the positive-semidefinite order).
 *
 * Modes: cost-optimal A* with the admissible LM-cut heuristic over the
 * attachment's lower bounds (default); anytime (greedy best-first with h^FF
 * and helpful actions for a fast first plan, then anytime weighted A* with
 * bound pruning until the space is exhausted, which proves the last plan
 * optimal); time and memory limits.
 *
 * Implementation (src/task/, sharing the private planner_internal.h, which
 * declares the search node and TemporalPlanner::Impl): temporal_planner.cpp
 * (this class, the task analysis and the modes), search_node.cpp (the state
 * key, dominance, heuristic values), successor_generator.cpp (snap actions,
 * attachment calls, the successor's STN), search_engines.cpp (A*, anytime
 * weighted A*, greedy best-first search) and plan_extraction.cpp (the
 * PlanResult of a goal node, formatPlan, planStatusName).
 */
#ifndef MPTP_TASK_TEMPORAL_PLANNER_H
#define MPTP_TASK_TEMPORAL_PLANNER_H

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/grounding.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace task {

enum class SearchMode { kOptimal, kAnytime };
/// kPrune: an action the module reports infeasible is not applied in that
/// state (it may be in another). kCheckFinal: the paper's policy — search
/// ignoring feasibility, then reject the optimal plan if one of its actions is
/// infeasible.
enum class FeasibilityPolicy { kPrune, kCheckFinal };
enum class HeuristicKind { kLmCut, kHmax, kBlind };

struct PlannerOptions {
  SearchMode mode = SearchMode::kOptimal;
  double time_limit = 0.0;        ///< [s] wall-clock; 0 = none
  double memory_limit_mb = 0.0;   ///< resident memory; 0 = none
  double epsilon = 0.01;          ///< [s] separation of dependent happenings
  FeasibilityPolicy feasibility = FeasibilityPolicy::kPrune;
  bool dominance = true;          ///< covariance dominance pruning
  /// Dominance tolerance ε [m² + rad²]: a state is pruned by one with the same
  /// facts, roadmap node and edits, no larger g and Σ_other ⪯ Σ + ε·I.
  /// 0 = exact PSD dominance; ε > 0 merges states whose beliefs differ by less
  /// than ε (the plan is then optimal up to the future cost of that
  /// difference, and the status message says so). < 0: the attachment's
  /// SemanticAttachment::beliefDominanceEpsilon (the belief-PRM's own
  /// dominance_epsilon, so one ε means "alike" at both levels).
  double dominance_epsilon = -1.0;
  /// Skip ground moves into transit facts (transit_pruning.h) when the
  /// attachment says its move costs compose (SemanticAttachment::movesCompose).
  bool prune_transit = true;
  HeuristicKind heuristic = HeuristicKind::kLmCut;  ///< admissible heuristic of A* / the bound
  double anytime_weight = 2.0;    ///< weight of the anytime phase's weighted A*
  /// Anytime mode: the greedy first phase gives up after this many expansions
  /// without a lower h^FF, and the admissible A* finds the first plan instead;
  /// 0 = never give up.
  long greedy_stall_expansions = 30;
  /// A*: call the attachment for a successor only when it is popped (its key
  /// until then uses the attachment's lower bound); saves the calls of
  /// successors that are never expanded. Batches a state's calls otherwise.
  bool defer_attachment_calls = true;
  /// Attachment calls evaluated at once: an expansion's batch, or a popped
  /// deferred successor with its cheapest unevaluated siblings. In-process
  /// on this many threads (0 = the number of cores) when the attachment allows
  /// concurrent calls (SemanticAttachment::concurrentEvaluate); a remote
  /// module with several workers sets its own (batchParallelism). The plan is
  /// the same for every value: an answer depends only on its query.
  int threads = 0;
  GeometricContext initial_context;
  /// Called with every improved plan in anytime mode (and the final plan).
  std::function<void(const struct PlanResult&)> on_plan;
};

/// @brief One action of the plan.
struct PlanStep {
  int ground_action = -1;
  std::string action;               ///< schema name
  std::vector<std::string> args;
  double start = 0.0;               ///< [s]
  double duration = 0.0;            ///< [s]; 0 for a classical action
  bool durative = true;
  double cost = 0.0;                ///< metric increase caused by this action
  bool attachment_called = false;
  AttachmentValues attachment_values;
  std::vector<Waypoint> motion_plan;
  bool feasible = true;
  std::string infeasible_reason;
  /// @brief "(goto_region r s c1)".
  std::string actionString() const;
};

struct SearchStats {
  long expanded = 0;
  long generated = 0;
  long duplicates = 0;
  long dominated = 0;
  long infeasible_pruned = 0;
  long transit_pruned = 0;  ///< ground moves into transit facts skipped (transit_pruning.h)
  long stn_rejected = 0;
  long heuristic_evaluations = 0;
  long attachment_calls = 0;
  long attachment_calls_ahead = 0;
  /// Answers whose indirect values fell below the attachment's context-free
  /// lower bound (SemanticAttachment::lowerBound): its heuristic is then not
  /// admissible, and "optimal" is not claimed.
  long lower_bound_violations = 0;  ///< of those, made for a deferred successor before it was popped (parallel batches)
  double attachment_seconds = 0.0;
  long loop_iterations = 0;  ///< petlon_loop: task-planning rounds (0: the attachment search)
  long motion_queries = 0;   ///< petlon_loop: motion plans of plan steps (the attachment's evaluations)
  double first_plan_seconds = -1.0;
  long greedy_stalled_after = 0;  ///< anytime: expansions after which the greedy phase gave up (0: it did not)
  double total_seconds = 0.0;
  double peak_memory_mb = 0.0;
};

enum class PlanStatus {
  kOptimal,         ///< a plan, proven cost-optimal for this attachment
  kBestFound,       ///< a plan, not proven optimal (time/memory limit, or no proof possible)
  kUnsolvable,      ///< proven: no plan exists
  kNoFeasiblePlan,  ///< no plan whose actions are all feasible on this roadmap
  kTimeLimit,       ///< time limit reached with no plan
  kMemoryLimit,     ///< memory limit reached with no plan
  kInputError,
  kTransportFailure,  ///< the attachment's remote module stopped answering (StatusCode::kTransportFailure)
};
const char* planStatusName(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kUnsolvable;
  std::string message;
  std::vector<PlanStep> steps;
  double cost = 0.0;       ///< metric value of the plan
  double makespan = 0.0;
  SearchStats stats;
  /// (seconds since start, cost) of every plan found, in order.
  std::vector<std::pair<double, double>> improvements;
  /// What the planning facade decided on the request's behalf (plan_request.h),
  /// e.g. the region that stands for a start belief between regions.
  std::vector<std::string> notes;
  /// The ground task's size (pddl::describeCounts), set by the facade.
  std::string ground_counts;
  bool hasPlan() const { return status == PlanStatus::kOptimal || status == PlanStatus::kBestFound; }
  /// @brief The outcome as the one status enum: kOk (a plan), kUnsolvable (no
  ///        plan, or no feasible one), kInputError, kTimeLimit, kMemoryLimit,
  ///        kTransportFailure.
  StatusCode statusCode() const;
  /// @brief static_cast<int>(statusCode()): mptp_plan's exit code and the plan
  ///        service's status (0 plan, 2 no plan, 3 input error, 4 time, 5 memory,
  ///        9 transport failure).
  int exitCode() const;
};

class TemporalPlanner {
 public:
  /// @param attachment optional, not owned; required if an action uses one.
  TemporalPlanner(const pddl::GroundTask& task, SemanticAttachment* attachment, PlannerOptions options);
  ~TemporalPlanner();
  TemporalPlanner(const TemporalPlanner&) = delete;
  TemporalPlanner& operator=(const TemporalPlanner&) = delete;

  /// @brief Searches; never throws. An input problem (e.g. an action needs an
  ///        attachment and there is none) is a kInputError result.
  PlanResult solve();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// @brief The plan in the common temporal format ("0.000: (a x) [10.000]"),
///        with times and durations printed with enough decimals for `epsilon`
///        and more where needed to read back exactly (pddl::printPlanNumber:
///        a duration of 356.799988 prints as such, not as 356.800).
std::string formatPlan(const PlanResult& result, double epsilon, bool with_step_comments = true);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_TEMPORAL_PLANNER_H
