/**
 * @file planner_internal.h
 * @brief Private to the temporal planner (temporal_planner.h): the search
 *        node and the other search structures, and the declaration of
 *        TemporalPlanner::Impl, whose member functions are spread, as Fast
 *        Downward separates search engines from heuristics, over:
 *
 *  - temporal_planner.cpp: the public TemporalPlanner, Impl::setup() (the
 *    metric, accumulators, transit pruning, snap footprints, the relaxed task
 *    with the attachment's lower bounds) and Impl::solve() (the modes, and the
 *    result's status and message);
 *  - search_node.cpp: the search node's state key (duplicate detection),
 *    covariance dominance, heuristic values and the initial node;
 *  - successor_generator.cpp: conditions and effects, applying start and end
 *    snap actions, the semantic attachment's calls (batched per state, or
 *    deferred until a successor is popped), and the successor's STN with
 *    POPF's ordering (addStep);
 *  - search_engines.cpp: A*, anytime weighted A* and greedy best-first search
 *    (the loops over the open list), and the time and memory limits;
 *  - plan_extraction.cpp: from a goal node to the PlanResult's steps, the
 *    statistics, formatPlan, planStatusName, PlanResult::exitCode and
 *    PlanStep::actionString.
 *
 * Not installed: include it, as "planner_internal.h", only from those files.
 */
#ifndef MPTP_TASK_PLANNER_INTERNAL_H
#define MPTP_TASK_PLANNER_INTERNAL_H

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/common/thread_pool.h"
#include "mptp/pddl/grounding.h"
#include "mptp/task/relaxed_heuristic.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/task/stn.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace task {

using pddl::GroundAction;
using pddl::GroundCondition;
using pddl::GroundEffects;
using pddl::GroundTask;
using pddl::NumericEffect;
using pddl::NumericExpr;

/// The planner's search structures and the helpers its files share. A named
/// namespace rather than an anonymous one, so that the types TemporalPlanner::Impl
/// uses are the same in each of those files; the using-declarations after it
/// make the names visible in mptp::task.
namespace planner_internal {

// ---------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------

/// @brief Sets bit `i` of the bitset `b` to `v`.
inline void setBit(std::vector<std::uint64_t>& b, int i, bool v) {
  const std::uint64_t m = std::uint64_t{1} << (static_cast<unsigned>(i) & 63u);
  if (v) b[static_cast<size_t>(i) >> 6] |= m;
  else b[static_cast<size_t>(i) >> 6] &= ~m;
}

/// @brief The process's resident memory [MB] (/proc/self/statm); 0 if unknown.
///        Defined in search_engines.cpp.
double residentMemoryMb();

/// @brief What one snap action needs, changes, reads and writes (for ordering).
struct SnapFootprint {
  std::vector<int> need_pos, need_neg;  ///< facts it requires true / false
  std::vector<int> add, del;
  std::vector<int> reads, writes;       ///< numeric variables (writes exclude commuting metric-only ones)
};

/// @brief Whether `v` contains `x`.
inline bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// ---------------------------------------------------------------------------
// Search structures
// ---------------------------------------------------------------------------

/// @brief A happening's kind: the start or end snap of a durative action, or a
///        classical (instantaneous) action.
enum class SnapKind : std::uint8_t { kStart, kEnd, kInstant };

/// @brief What the attachment said for a started action (kept for the plan output).
struct AttachmentRecord {
  AttachmentValues values;
  std::vector<Waypoint> motion_plan;
  bool feasible = true;
  std::string reason;
};

/// @brief A happening of the partial plan; a persistent list through `parent`.
struct StepNode {
  int action = -1;
  SnapKind kind = SnapKind::kInstant;
  int point = 0;         ///< STN time point (1-based; 0 is the origin)
  int start_point = -1;  ///< for kEnd: the point of its start
  double metric_delta = 0.0;
  std::vector<StnEdge> edges;  ///< constraints into `point`
  std::shared_ptr<const AttachmentRecord> record;
  std::shared_ptr<const StepNode> parent;
};

/// @brief A started durative action that has not ended: its start point, its
///        duration bounds and the values its effects and conditions read.
struct Running {
  int action = -1;
  int start_point = -1;
  double duration_lb = 0.0, duration_ub = 0.0;
  double duration = 0.0;  ///< the value effects use for ?duration
  std::vector<double> indirect;  ///< values of the indirect variables for this action
  bool operator==(const Running& o) const {
    return action == o.action && duration == o.duration && indirect == o.indirect;
  }
};

/**
 * @brief What the past of a partial plan can still impose on its future, when
 *        actions are running: for each running action r and each "role" point
 *        of the plan (the last change of a fact, its uses since then, the last
 *        write of a variable, its reads since then, the start of a running
 *        action), the longest path L from r's start to that point in the STN.
 *
 * A future happening is ordered only after role points (addStep), and the only
 * constraints from the future back into the past are the pending ends' upper
 * bounds t(end r) <= t(start r) + ub. A cycle through the past therefore runs
 * from a running start to a role point, and the future of two states with the
 * same facts, values and running actions is consistent in the same cases when
 * their L agree; a state whose L are all no larger than another's accepts
 * every future the other accepts. Without running actions nothing in the
 * future constrains the past, and the signature is empty. Duplicate detection
 * on facts alone (POPF's memoisation) merges states whose signatures differ,
 * and loses plans in which one agent's action must fit inside another's.
 */
struct TemporalSignature {
  std::vector<std::pair<int, double>> entries;  ///< (role id, L), sorted by role id; absent = -inf
  /// With a total-time metric (`timed`), what the past can still impose on
  /// the makespan: the earliest time of every role point (role id, E; absent
  /// = 0, the origin) — a future happening is ordered only after role points —
  /// and per running action k, the longest path from its start to any point
  /// (a late end pushes its start, and that path, later). A state whose E,
  /// reach and makespan are all no larger accepts every future with no larger
  /// makespan: earliest times are longest paths, monotone in these values.
  /// The makespan so far and the metric's other part (g without the
  /// total-time term) are compared apart: a lower sum alone does not make a
  /// state better once the future can raise the makespan.
  bool timed = false;
  std::vector<std::pair<int, double>> times;
  std::vector<double> reach;
  double makespan = 0.0, rest = 0.0;
  /// @brief Whether every future consistent after `o` is consistent after this:
  ///        each of this signature's entries is in `o` with an L no smaller.
  bool noTighterThan(const TemporalSignature& o) const;
  /// @brief Appends the entries' bytes to the key `k`.
  void appendTo(std::string* k) const;
};

struct Node;

/// @brief A start snap whose checks and attachment-free effects are done,
///        waiting for the attachment's answer.
struct PreparedStart {
  int action = -1;
  std::unique_ptr<Node> child;
  double lb = 0, ub = 0;
  GroundEffects indirect_effects;
  AttachmentQuery query;
  /// Deferred: its answer once computed, possibly before it is popped (a
  /// parallel batch, evaluateDeferred).
  std::unique_ptr<Result<AttachmentAnswer>> answer;
};


/// @brief A search state (facts, numeric values, running actions, geometric
///        context, the partial plan and its STN's earliest schedule), its
///        costs, and for a deferred successor the start it waits to finish.
struct Node {
  /// Deferred evaluation: a successor whose attachment call waits until it is
  /// popped; `g` is then a lower bound (the attachment's lower bound).
  std::shared_ptr<PreparedStart> deferred;
  const Node* parent = nullptr;
  std::vector<std::uint64_t> facts;
  std::vector<double> vars;
  std::vector<Running> running;  ///< sorted by action id
  GeometricContext context;
  std::shared_ptr<const StepNode> last;
  int num_points = 1;  ///< including the origin
  std::vector<double> earliest;
  double g = 0.0;   ///< metric so far
  double h = 0.0;
  double committed = 0.0;  ///< committedCost, set with h by admissibleH
  bool has_infeasible = false;
  bool superseded = false;  ///< a state with the same key, no larger g and a no tighter signature was admitted
  TemporalSignature signature;  ///< set by the search when the node is admitted
  long id = 0;
};

}  // namespace planner_internal

using planner_internal::AttachmentRecord;
using planner_internal::contains;
using planner_internal::Node;
using planner_internal::PreparedStart;
using planner_internal::residentMemoryMb;
using planner_internal::Running;
using planner_internal::setBit;
using planner_internal::SnapFootprint;
using planner_internal::SnapKind;
using planner_internal::StepNode;
using planner_internal::TemporalSignature;

// ---------------------------------------------------------------------------
// The planner
// ---------------------------------------------------------------------------

/// @brief The planner behind TemporalPlanner: its options, its analysis of the
///        task, its statistics, and the search. The file comment says which
///        file implements which member functions.
class TemporalPlanner::Impl {
 public:
  /// @brief Covariance dominance entries per key without belief: g, temporal
  ///        signature, covariance.
  struct DominanceEntry {
    double g;
    TemporalSignature signature;
    std::array<double, 9> covariance;
  };
  using DominanceTable = std::unordered_map<std::string, std::vector<DominanceEntry>>;

  /// @brief Keeps the task and the attachment (not owned); solve() does the work.
  Impl(const GroundTask& task, SemanticAttachment* attachment, PlannerOptions options)
      : task_(task), attachment_(attachment), opt_(std::move(options)) {}

  /// @brief setup(), then the search of the options' mode; the result with its
  ///        status, message and statistics (temporal_planner.cpp).
  PlanResult solve();

 private:
  using Clock = std::chrono::steady_clock;
  const GroundTask& task_;
  SemanticAttachment* attachment_;
  PlannerOptions opt_;
  Clock::time_point t0_;

  int num_facts_ = 0;
  size_t words_ = 0;
  std::vector<int> indirect_vars_;             ///< var ids of indirect functions
  std::vector<std::string> indirect_names_;    ///< their function names
  double dominance_epsilon_ = 0.0;             ///< resolved PlannerOptions::dominance_epsilon
  std::vector<char> disabled_;                 ///< action -> pruned (transit move)
  std::vector<char> metric_only_;              ///< var -> an accumulator: read only by the metric and its own increases
  std::vector<double> metric_coef_;            ///< var -> linear metric coefficient (minimisation sign)
  bool metric_linear_ = true;
  bool metric_uses_time_ = false;
  bool metric_monotone_ = true;                ///< all metric increases are non-negative
  bool minimize_ = true;
  std::vector<SnapFootprint> start_fp_, end_fp_;
  RelaxedHeuristic relaxed_;
  std::vector<std::vector<int>> relaxed_end_pre_, relaxed_end_add_;  ///< per action, for running ends
  std::unordered_map<std::string, double> h_cache_;
  bool unsafe_pruning_ = false;   ///< infeasible actions were pruned
  std::string self_overlap_action_;  ///< an action whose self-overlap may matter (setup()); empty if none
  SearchStats stats_;
  std::string message_;
  bool out_of_time_ = false, out_of_memory_ = false;
  /// An attachment answer was a kTransportFailure: the search stops.
  bool transport_failed_ = false;
  std::string transport_message_;
  /// In-process parallel evaluation (PlannerOptions::threads), when the
  /// attachment allows concurrent calls; null otherwise.
  std::unique_ptr<ThreadPool> pool_;
  int parallel_calls_ = 1;  ///< attachment calls one batch runs at once (pool or remote workers)
  /// @brief The attachment's answers to `queries` from `context`, in order:
  ///        on the pool if there is one, else one evaluateBatch().
  std::vector<Result<AttachmentAnswer>> evaluateAll(const std::vector<AttachmentQuery>& queries,
                                                    const GeometricContext& context);
  /// @brief As evaluateAll, query i from *contexts[i].
  std::vector<Result<AttachmentAnswer>> evaluateEach(const std::vector<AttachmentQuery>& queries,
                                                     const std::vector<const GeometricContext*>& contexts);

  /// @brief Analyses the task (metric coefficients, accumulators, monotonicity,
  ///        transit moves, snap footprints) and builds the relaxed task with the
  ///        attachment's lower bounds; an input error if an action needs an
  ///        attachment and there is none (temporal_planner.cpp).
  Status setup();
  /// @brief Gives h^FF the numeric conditions of the form x >= k on variables
  ///        that only constant increases change (temporal_planner.cpp).
  void setupNumericConditions();
  bool numeric_goals_seen_ = false;  ///< h^FF sees some numeric condition
  /// @brief The time relaxation of a total-time metric (relaxed_time_).
  void setupTimeRelaxation();
  double time_coef_ = 0.0;          ///< the metric's coefficient of total-time (minimisation sign)
  RelaxedHeuristic relaxed_time_;   ///< actions split into start (cost 0) and end (cost: duration lower bound)
  bool time_relaxation_ = false;
  /// @brief A lower bound on the rest of the metric's total-time term from n:
  ///        time_coef_ × max(0, T − makespan), T the relaxed earliest time of
  ///        the goals and of the running actions' ends.
  double timeH(const Node& n) const;
  /// @brief Seconds since solve() started.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  /// @brief Whether the time or memory limit is reached (sets out_of_time_ or
  ///        out_of_memory_; samples the peak memory; search_engines.cpp).
  bool limitsReached();

  // state evaluation (successor_generator.cpp)
  /// @brief The metric of `vars` with total-time `makespan`, negated when it is
  ///        maximised (lower is better); 0 without a metric.
  double metricValue(const std::vector<double>& vars, double makespan) const;
  /// @brief Whether `c` holds in `facts` and `vars`, with ?duration = `duration`.
  bool holds(const GroundCondition& c, const std::vector<uint64_t>& facts, const std::vector<double>& vars,
             double duration) const;
  /// @brief Whether the over-all conditions of n's running actions, except
  ///        `skip_action`'s, hold in n.
  bool invariantsHold(const Node& n, int skip_action) const;
  /// @brief Applies `e` to n: deletes, adds, then numeric effects evaluated on
  ///        `eval_vars` (the state before the happening).
  void applyEffects(const GroundEffects& e, const std::vector<double>& eval_vars, double duration,
                    Node* n) const;
  /// @brief `vars` with the indirect variables set to `indirect`.
  std::vector<double> withIndirect(const std::vector<double>& vars, const std::vector<double>& indirect) const;
  /// @brief Whether no action runs and the goal holds in n.
  bool isGoal(const Node& n) const;

  // successors (successor_generator.cpp)
  /// @brief n's successors (ends of its running actions, then starts) into `out`;
  ///        with `defer`, a start that calls the attachment becomes a deferred
  ///        node whose call waits until evaluateDeferred().
  void successors(const Node& n, std::vector<std::unique_ptr<Node>>* out, bool defer = false);
  /// @brief Calls the attachment for the deferred node `d` (unless a parallel
  ///        batch already did), in the same batch for the deferred nodes
  ///        `ahead` too; the successor `d` stands for, or nullptr if that is
  ///        pruned.
  std::unique_ptr<Node> evaluateDeferred(Node& d, const std::vector<Node*>& ahead);
  std::vector<double> action_lb_;  ///< per action: lower bound on its metric increase
  std::vector<AttachmentValues> lb_values_;  ///< per action: the attachment's lower bounds (setup())
  std::string lb_violation_;       ///< the first answer below its lower bound, described
  /// @brief Checks that action `a` can start in n and applies, into `p`, its
  ///        effects that do not read attachment values; fills the attachment
  ///        query. False if it cannot start.
  bool prepareStart(const Node& n, int a, PreparedStart* p);
  /// @brief Completes the prepared start `p` with the attachment's answer `ans`
  ///        (nullptr: none): indirect effects, invariants, the STN step, the
  ///        running entry and g. Nullptr if the start is pruned or rejected.
  std::unique_ptr<Node> finishStart(const Node& n, PreparedStart& p, const Result<AttachmentAnswer>* ans);
  /// @brief The successor of n that ends its running action `running_index`;
  ///        nullptr if its conditions fail or the STN rejects it.
  std::unique_ptr<Node> applyEnd(const Node& n, size_t running_index);
  /// @brief Appends the happening to `child`'s partial plan, ordered (by epsilon)
  ///        after the happenings of `parent` it depends on, with its duration
  ///        constraints for an end, and updates the earliest schedule. False
  ///        (counted in stn_rejected) if the STN becomes inconsistent.
  bool addStep(const Node& parent, Node* child, int action, SnapKind kind, const SnapFootprint& fp,
               int start_point, double dur_lb, double dur_ub, std::shared_ptr<const AttachmentRecord> record,
               double metric_delta);

  // keys and heuristics (search_node.cpp)
  /// @brief Duplicate-detection key: facts, non-accumulator values, running
  ///        actions, the infeasibility flag and the context's discrete part;
  ///        with `with_belief`, also its mean, covariance and extension.
  std::string stateKey(const Node& n, bool with_belief) const;
  /// @brief n's temporal signature (TemporalSignature); empty if nothing runs.
  TemporalSignature temporalSignature(const Node& n) const;
  /// @brief n's running actions as the relaxed task's pending ends, each costed
  ///        by the metric increase its end will cause.
  std::vector<RelaxedRunningEnd> relaxedRunning(const Node& n) const;
  /// @brief The admissible heuristic of the options (LM-cut, h^max or blind) of
  ///        n, cached by facts and pending ends.
  double admissibleH(Node& n);  ///< also sets n.committed
  /// @brief The metric increases the ends of n's running actions will cause
  ///        (0 unless the metric is monotone).
  double committedCost(const Node& n) const;
  /// @brief The ids of n's running actions, sorted (n.running is).
  static std::vector<int> runningActions(const Node& n);
  /// @brief The admissible relaxation's bound for `facts` with the ends of
  ///        `running_actions` (sorted ids) available at no cost; cached.
  double relaxedRestH(const std::vector<std::uint64_t>& facts, const std::vector<int>& running_actions);
  /// @brief h^FF of n; fills its helpful actions and running ends if not null.
  double ffH(const Node& n, std::vector<int>* helpful, std::vector<int>* helpful_running);
  /// @brief Whether `table` holds, under n's key without belief, a state with no
  ///        larger g, a no tighter temporal signature and a covariance no
  ///        larger than n's (up to dominance_epsilon_); records n if not. False when dominance is off
  ///        or n's covariance is zero.
  bool dominated(const Node& n, DominanceTable& table);

  // searches (search_engines.cpp; makePlan, report: plan_extraction.cpp;
  // initialNode: search_node.cpp)
  /// @brief The plan of the goal node: steps at the earliest schedule's times,
  ///        with their costs and attachment records, the makespan and cost.
  PlanResult makePlan(const Node& goal, PlanStatus status) const;
  /// @brief A* (weight 1) or weighted A* from `init`, nodes kept in `store`,
  ///        pruning at `bound`; stops at the first goal only for plain A*
  ///        (weight <= 1, not `anytime`), else goes on with the incumbent's cost
  ///        as the bound, writing each improved plan to `best` if not null.
  ///        The last goal found, or nullptr.
  const Node* astar(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init, double weight,
                    double bound, bool anytime, PlanResult* best);
  /// @brief Greedy best-first search on h^FF with helpful actions (dual queue)
  ///        from `init`, nodes kept in `store`; the first goal, or nullptr.
  const Node* gbfs(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init);
  /// @brief The node of the initial state and the options' initial context.
  std::unique_ptr<Node> initialNode() const;
  /// @brief Writes the statistics, the total time and the peak memory into `r`.
  void report(PlanResult* r) const;
};

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_PLANNER_INTERNAL_H
