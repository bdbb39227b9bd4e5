#include "mptp/task/temporal_planner.h"
#include "mptp/task/transit_pruning.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iomanip>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <unistd.h>

#include "mptp/task/relaxed_heuristic.h"
#include "mptp/task/stn.h"

namespace mptp {
namespace task {

using pddl::GroundAction;
using pddl::GroundCondition;
using pddl::GroundEffects;
using pddl::GroundTask;
using pddl::NumericEffect;
using pddl::NumericExpr;

const char* planStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOptimal: return "optimal";
    case PlanStatus::kBestFound: return "best found";
    case PlanStatus::kUnsolvable: return "unsolvable";
    case PlanStatus::kNoFeasiblePlan: return "no feasible plan";
    case PlanStatus::kTimeLimit: return "time limit";
    case PlanStatus::kMemoryLimit: return "memory limit";
    case PlanStatus::kInputError: return "input error";
  }
  return "unknown";
}

int PlanResult::exitCode() const {
  switch (status) {
    case PlanStatus::kOptimal:
    case PlanStatus::kBestFound: return 0;
    case PlanStatus::kUnsolvable:
    case PlanStatus::kNoFeasiblePlan: return 2;
    case PlanStatus::kInputError: return 3;
    case PlanStatus::kTimeLimit: return 4;
    case PlanStatus::kMemoryLimit: return 5;
  }
  return 3;
}

std::string PlanStep::actionString() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

namespace {

// ---------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------

inline bool testBit(const std::vector<std::uint64_t>& b, int i) {
  return (b[static_cast<size_t>(i) >> 6] >> (static_cast<unsigned>(i) & 63u)) & 1u;
}
inline void setBit(std::vector<std::uint64_t>& b, int i, bool v) {
  const std::uint64_t m = std::uint64_t{1} << (static_cast<unsigned>(i) & 63u);
  if (v) b[static_cast<size_t>(i) >> 6] |= m;
  else b[static_cast<size_t>(i) >> 6] &= ~m;
}

double residentMemoryMb() {
  std::ifstream in("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(in >> pages_total >> pages_resident)) return 0.0;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void appendBytes(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }

/// What one snap action needs, changes, reads and writes (for ordering).
struct SnapFootprint {
  std::vector<int> need_pos, need_neg;  ///< facts it requires true / false
  std::vector<int> add, del;
  std::vector<int> reads, writes;       ///< numeric variables (writes exclude commuting metric-only ones)
};

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

void collectVars(const NumericExpr& e, std::vector<int>* out) {
  for (int v : e.variables())
    if (!contains(*out, v)) out->push_back(v);
}

// ---------------------------------------------------------------------------
// Search structures
// ---------------------------------------------------------------------------

enum class SnapKind : std::uint8_t { kStart, kEnd, kInstant };

/// What the attachment said for a started action (kept for the plan output).
struct AttachmentRecord {
  std::map<std::string, double> values;
  std::vector<Waypoint> motion_plan;
  bool feasible = true;
  std::string reason;
};

/// A happening of the partial plan; a persistent list through `parent`.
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

struct Node;

/// A start snap whose checks and attachment-free effects are done, waiting
/// for the attachment's answer.
struct PreparedStart {
  int action = -1;
  std::unique_ptr<Node> child;
  double lb = 0, ub = 0;
  GroundEffects indirect_effects;
  AttachmentQuery query;
};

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
  bool has_infeasible = false;
  long id = 0;
};

}  // namespace

// ---------------------------------------------------------------------------
// The planner
// ---------------------------------------------------------------------------

class TemporalPlanner::Impl {
 public:
  Impl(const GroundTask& task, SemanticAttachment* attachment, PlannerOptions options)
      : task_(task), attachment_(attachment), opt_(std::move(options)) {}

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
  SearchStats stats_;
  std::string message_;
  bool out_of_time_ = false, out_of_memory_ = false;

  Status setup();
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  bool limitsReached();

  // state evaluation
  double metricValue(const std::vector<double>& vars, double makespan) const;
  bool holds(const GroundCondition& c, const std::vector<uint64_t>& facts, const std::vector<double>& vars,
             double duration) const;
  bool invariantsHold(const Node& n, int skip_action) const;
  void applyEffects(const GroundEffects& e, const std::vector<double>& eval_vars, double duration,
                    Node* n) const;
  std::vector<double> withIndirect(const std::vector<double>& vars, const std::vector<double>& indirect) const;
  bool isGoal(const Node& n) const;

  // successors
  void successors(const Node& n, std::vector<std::unique_ptr<Node>>* out, bool defer = false);
  std::unique_ptr<Node> evaluateDeferred(Node& d);
  std::vector<double> action_lb_;  ///< per action: lower bound on its metric increase
  bool prepareStart(const Node& n, int a, PreparedStart* p);
  std::unique_ptr<Node> finishStart(const Node& n, PreparedStart& p, const Result<AttachmentAnswer>* ans);
  std::unique_ptr<Node> applyEnd(const Node& n, size_t running_index);
  bool addStep(const Node& parent, Node* child, int action, SnapKind kind, const SnapFootprint& fp,
               int start_point, double dur_lb, double dur_ub, std::shared_ptr<const AttachmentRecord> record,
               double metric_delta);

  // keys and heuristics
  std::string stateKey(const Node& n, bool with_belief) const;
  std::vector<RelaxedRunningEnd> relaxedRunning(const Node& n) const;
  double admissibleH(const Node& n);
  double ffH(const Node& n, std::vector<int>* helpful, std::vector<int>* helpful_running);
  bool dominated(const Node& n, std::unordered_map<std::string, std::vector<std::pair<double, std::array<double, 9>>>>& table);

  // searches
  PlanResult makePlan(const Node& goal, PlanStatus status) const;
  const Node* astar(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init, double weight,
                    double bound, bool anytime, PlanResult* best);
  const Node* gbfs(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init);
  std::unique_ptr<Node> initialNode() const;
  void report(PlanResult* r) const;
};

TemporalPlanner::TemporalPlanner(const pddl::GroundTask& task, SemanticAttachment* attachment,
                                 PlannerOptions options)
    : impl_(new Impl(task, attachment, std::move(options))) {}
TemporalPlanner::~TemporalPlanner() = default;
PlanResult TemporalPlanner::solve() { return impl_->solve(); }

Status TemporalPlanner::Impl::setup() {
  num_facts_ = static_cast<int>(task_.facts.size());
  words_ = static_cast<size_t>((num_facts_ + 63) / 64) + 1;
  const size_t nv = task_.variables.size();
  for (size_t v = 0; v < nv; ++v) {
    if (task_.variables[v].role == pddl::VariableRole::kIndirect) {
      indirect_vars_.push_back(static_cast<int>(v));
      indirect_names_.push_back(task_.variables[v].function);
    }
  }
  bool needs_attachment = false;
  for (const auto& a : task_.actions) needs_attachment |= a.uses_attachment;
  if (needs_attachment && attachment_ == nullptr)
    return Status::inputError(
        "the domain's actions use semantic-attachment functions (e.g. (external)), but no attachment was "
        "given: pass --attachment NAME (e.g. table or belief_prm)");

  // The metric: linear coefficients by finite differences, and whether it reads total-time.
  minimize_ = !task_.metric.present || task_.metric.minimize;
  metric_coef_.assign(nv, 0.0);
  if (task_.metric.present) {
    for (const auto& node : task_.metric.expression.nodes)
      if (node.op == NumericExpr::Op::kTotalTime) metric_uses_time_ = true;
    std::vector<double> zero(nv, 0.0);
    const double sign = minimize_ ? 1.0 : -1.0;
    const double m0 = task_.metric.expression.evaluate(zero, 0.0, 0.0);
    for (int v : task_.metric.expression.variables()) {
      std::vector<double> e1 = zero, e2 = zero;
      e1[static_cast<size_t>(v)] = 1.0;
      e2[static_cast<size_t>(v)] = 2.0;
      const double d1 = task_.metric.expression.evaluate(e1, 0.0, 0.0) - m0;
      const double d2 = task_.metric.expression.evaluate(e2, 0.0, 0.0) - m0;
      if (std::abs(d2 - 2 * d1) > 1e-9) metric_linear_ = false;
      metric_coef_[static_cast<size_t>(v)] = sign * d1;
    }
  }
  // Accumulators: variables read by nothing but the metric and their own
  // commuting increase/decrease effects (e.g. act-cost, goal-trace). They
  // cannot change what is applicable later, so they stay out of the state
  // key (the metric's part is in g) and their increases are not ordered.
  metric_only_.assign(nv, 1);
  auto unmark_reads = [&](const NumericExpr& e) {
    for (int v : e.variables()) metric_only_[static_cast<size_t>(v)] = 0;
  };
  auto unmark_cond = [&](const GroundCondition& c) {
    for (const auto& nc : c.numeric) {
      unmark_reads(nc.lhs);
      unmark_reads(nc.rhs);
    }
  };
  for (const auto& nc : task_.goal.numeric) {
    unmark_reads(nc.lhs);
    unmark_reads(nc.rhs);
  }
  for (const auto& a : task_.actions) {
    unmark_cond(a.at_start);
    unmark_cond(a.over_all);
    unmark_cond(a.at_end);
    for (const auto& d : a.duration) unmark_reads(d.value);
    for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
      for (const auto& ne : e->numeric) {
        unmark_reads(ne.value);
        if (ne.op != pddl::AssignOp::kIncrease && ne.op != pddl::AssignOp::kDecrease)
          metric_only_[static_cast<size_t>(ne.var)] = 0;
      }
  }
  // Monotone metric: every effect on a metric variable raises the minimised
  // metric by a non-negative amount (indirect values are checked as they come).
  for (const auto& a : task_.actions)
    for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
      for (const auto& ne : e->numeric) {
        const double c = metric_coef_[static_cast<size_t>(ne.var)];
        if (c == 0.0) continue;
        if (ne.op != pddl::AssignOp::kIncrease && ne.op != pddl::AssignOp::kDecrease) {
          metric_monotone_ = false;
          continue;
        }
        bool other_vars = false;
        for (int v : ne.value.variables())
          if (task_.variables[static_cast<size_t>(v)].role != pddl::VariableRole::kIndirect) other_vars = true;
        if (other_vars) {
          metric_monotone_ = false;
          continue;
        }
        if (ne.value.isConstant()) {
          const double delta = (ne.op == pddl::AssignOp::kIncrease ? 1.0 : -1.0) * c * ne.value.nodes[0].value;
          if (delta < 0) metric_monotone_ = false;
        } else if (ne.op == pddl::AssignOp::kDecrease) {
          metric_monotone_ = false;
        }
      }
  if (!metric_linear_) metric_monotone_ = false;

  dominance_epsilon_ = opt_.dominance_epsilon >= 0 ? opt_.dominance_epsilon
                       : attachment_ != nullptr ? std::max(0.0, attachment_->beliefDominanceEpsilon())
                                                : 0.0;
  // Moves into transit facts (transit_pruning.h), if the module's costs compose.
  disabled_.assign(task_.actions.size(), 0);
  if (opt_.prune_transit && attachment_ != nullptr && attachment_->movesCompose() && metric_monotone_) {
    std::vector<char> ignorable(nv, 0), read(nv, 0);
    auto mark = [&](const GroundCondition& c) {
      for (const auto& nc : c.numeric)
        for (const NumericExpr* e : {&nc.lhs, &nc.rhs})
          for (int v : e->variables()) read[static_cast<size_t>(v)] = 1;
    };
    mark(task_.goal);
    for (const auto& a : task_.actions) {
      mark(a.at_start);
      mark(a.over_all);
      mark(a.at_end);
      for (const auto& d : a.duration)
        for (int v : d.value.variables()) read[static_cast<size_t>(v)] = 1;
    }
    for (size_t v = 0; v < nv; ++v)
      ignorable[v] = metric_only_[v] ||
                     (task_.variables[v].role == pddl::VariableRole::kTrigger && !read[v]) ? 1 : 0;
    for (int a : transitMoves(task_, ignorable)) disabled_[static_cast<size_t>(a)] = 1;
    stats_.transit_pruned = static_cast<long>(std::count(disabled_.begin(), disabled_.end(), 1));
  }

  // Snap footprints for ordering.
  const size_t na = task_.actions.size();
  start_fp_.resize(na);
  end_fp_.resize(na);
  auto footprint = [&](const std::vector<const GroundCondition*>& conds, const GroundEffects& eff,
                       const std::vector<const pddl::GroundDurationConstraint*>& durs, SnapFootprint* fp) {
    for (const GroundCondition* c : conds) {
      for (int f : c->positive)
        if (!contains(fp->need_pos, f)) fp->need_pos.push_back(f);
      for (int f : c->negative)
        if (!contains(fp->need_neg, f)) fp->need_neg.push_back(f);
      for (const auto& nc : c->numeric) {
        collectVars(nc.lhs, &fp->reads);
        collectVars(nc.rhs, &fp->reads);
      }
    }
    for (const auto* d : durs) collectVars(d->value, &fp->reads);
    fp->add = eff.add;
    fp->del = eff.del;
    for (const auto& ne : eff.numeric) {
      collectVars(ne.value, &fp->reads);
      if (metric_only_[static_cast<size_t>(ne.var)]) continue;  // commuting metric increases
      if (!contains(fp->writes, ne.var)) fp->writes.push_back(ne.var);
    }
  };
  for (size_t a = 0; a < na; ++a) {
    const GroundAction& ga = task_.actions[a];
    std::vector<const pddl::GroundDurationConstraint*> durs;
    for (const auto& d : ga.duration) durs.push_back(&d);
    if (ga.durative) {
      footprint({&ga.at_start, &ga.over_all}, ga.start_effects, durs, &start_fp_[a]);
      footprint({&ga.at_end, &ga.over_all}, ga.end_effects, {}, &end_fp_[a]);
    } else {
      footprint({&ga.at_start}, ga.start_effects, {}, &start_fp_[a]);
    }
  }

  // The relaxed task, with the attachment's lower bounds as costs.
  std::vector<std::vector<int>> pre(na), add(na);
  std::vector<double> cost(na, 0.0);
  relaxed_end_pre_.resize(na);
  relaxed_end_add_.resize(na);
  // The attachment's lower bounds, in one batch.
  std::vector<std::map<std::string, double>> lb_answers(na);
  if (attachment_ != nullptr) {
    std::vector<AttachmentQuery> qs;
    std::vector<size_t> which;
    for (size_t a = 0; a < na; ++a) {
      const GroundAction& ga = task_.actions[a];
      if (!ga.uses_attachment) continue;
      AttachmentQuery q;
      q.action = ga.name;
      q.args = ga.args;
      for (int tv : ga.trigger_vars) {
        TriggerAtom t;
        t.function = task_.variables[static_cast<size_t>(tv)].function;
        t.args = task_.variables[static_cast<size_t>(tv)].args;
        t.value = 1.0;
        q.triggers.push_back(t);
      }
      qs.push_back(q);
      which.push_back(a);
    }
    const auto bounds = attachment_->lowerBoundBatch(qs);
    for (size_t i = 0; i < which.size() && i < bounds.size(); ++i) lb_answers[which[i]] = bounds[i];
  }
  for (size_t a = 0; a < na; ++a) {
    const GroundAction& ga = task_.actions[a];
    pre[a] = ga.at_start.positive;
    for (const GroundCondition* c : {&ga.over_all, &ga.at_end})
      for (int f : c->positive)
        if (!contains(ga.start_effects.add, f) && !contains(pre[a], f)) pre[a].push_back(f);
    add[a] = ga.start_effects.add;
    for (int f : ga.end_effects.add)
      if (!contains(add[a], f)) add[a].push_back(f);
    relaxed_end_pre_[a] = ga.over_all.positive;
    for (int f : ga.at_end.positive)
      if (!contains(relaxed_end_pre_[a], f)) relaxed_end_pre_[a].push_back(f);
    relaxed_end_add_[a] = ga.end_effects.add;
    // Lower bound on the metric increase (attachment bounds filled below).
    std::vector<double> lbvars(task_.variables.size(), 0.0);
    if (ga.uses_attachment && a < lb_answers.size()) {
      const auto& lb = lb_answers[a];
      for (size_t k = 0; k < indirect_vars_.size(); ++k) {
        auto it = lb.find(indirect_names_[k]);
        lbvars[static_cast<size_t>(indirect_vars_[k])] = it == lb.end() ? 0.0 : std::max(0.0, it->second);
      }
    }
    double c = 0.0;
    for (const GroundEffects* e : {&ga.start_effects, &ga.end_effects})
      for (const auto& ne : e->numeric) {
        const double coef = metric_coef_[static_cast<size_t>(ne.var)];
        if (coef == 0.0) continue;
        if (ne.op != pddl::AssignOp::kIncrease && ne.op != pddl::AssignOp::kDecrease) continue;
        const double v = ne.value.evaluate(lbvars, 0.0);
        if (!std::isfinite(v)) continue;
        c += (ne.op == pddl::AssignOp::kIncrease ? 1.0 : -1.0) * coef * v;
      }
    cost[a] = metric_monotone_ ? std::max(0.0, c) : 0.0;
  }
  action_lb_ = cost;
  relaxed_ = RelaxedHeuristic(num_facts_, pre, add, cost, task_.goal.positive);
  return Status::ok();
}

bool TemporalPlanner::Impl::limitsReached() {
  if (opt_.time_limit > 0 && elapsed() >= opt_.time_limit) {
    out_of_time_ = true;
    return true;
  }
  if (opt_.memory_limit_mb > 0) {
    const double mb = residentMemoryMb();
    stats_.peak_memory_mb = std::max(stats_.peak_memory_mb, mb);
    if (mb >= opt_.memory_limit_mb) {
      out_of_memory_ = true;
      return true;
    }
  }
  return false;
}

double TemporalPlanner::Impl::metricValue(const std::vector<double>& vars, double makespan) const {
  if (!task_.metric.present) return 0.0;
  const double v = task_.metric.expression.evaluate(vars, 0.0, makespan);
  return minimize_ ? v : -v;
}

bool TemporalPlanner::Impl::holds(const GroundCondition& c, const std::vector<uint64_t>& facts,
                                  const std::vector<double>& vars, double duration) const {
  for (int f : c.positive)
    if (!testBit(facts, f)) return false;
  for (int f : c.negative)
    if (testBit(facts, f)) return false;
  for (const auto& nc : c.numeric) {
    const double l = nc.lhs.evaluate(vars, duration), r = nc.rhs.evaluate(vars, duration);
    if (!std::isfinite(l) || !std::isfinite(r) || !pddl::compare(l, nc.comparison, r)) return false;
  }
  return true;
}

std::vector<double> TemporalPlanner::Impl::withIndirect(const std::vector<double>& vars,
                                                        const std::vector<double>& indirect) const {
  std::vector<double> v = vars;
  for (size_t k = 0; k < indirect_vars_.size() && k < indirect.size(); ++k)
    v[static_cast<size_t>(indirect_vars_[k])] = indirect[k];
  return v;
}

bool TemporalPlanner::Impl::invariantsHold(const Node& n, int skip_action) const {
  for (const auto& r : n.running) {
    if (r.action == skip_action) continue;
    const GroundAction& ga = task_.actions[static_cast<size_t>(r.action)];
    if (!holds(ga.over_all, n.facts, withIndirect(n.vars, r.indirect), r.duration)) return false;
  }
  return true;
}

void TemporalPlanner::Impl::applyEffects(const GroundEffects& e, const std::vector<double>& eval_vars,
                                         double duration, Node* n) const {
  for (int f : e.del) setBit(n->facts, f, false);
  for (int f : e.add) setBit(n->facts, f, true);
  // Numeric effects read the state before the happening (simultaneous semantics).
  for (const auto& ne : e.numeric) {
    const double val = ne.value.evaluate(eval_vars, duration);
    double& x = n->vars[static_cast<size_t>(ne.var)];
    switch (ne.op) {
      case pddl::AssignOp::kAssign: x = val; break;
      case pddl::AssignOp::kIncrease: x += val; break;
      case pddl::AssignOp::kDecrease: x -= val; break;
      case pddl::AssignOp::kScaleUp: x *= val; break;
      case pddl::AssignOp::kScaleDown: x = val != 0.0 ? x / val : std::numeric_limits<double>::quiet_NaN(); break;
    }
  }
}

bool TemporalPlanner::Impl::isGoal(const Node& n) const {
  return n.running.empty() && holds(task_.goal, n.facts, n.vars, 0.0);
}

bool TemporalPlanner::Impl::addStep(const Node& parent, Node* child, int action, SnapKind kind,
                                    const SnapFootprint& fp, int start_point, double dur_lb, double dur_ub,
                                    std::shared_ptr<const AttachmentRecord> record, double metric_delta) {
  auto step = std::make_shared<StepNode>();
  step->action = action;
  step->kind = kind;
  step->point = parent.num_points;
  step->start_point = start_point;
  step->record = std::move(record);
  step->metric_delta = metric_delta;
  step->parent = parent.last;
  const double eps = opt_.epsilon;
  // Walk back over the plan's happenings, most recent first, and order the new
  // one after those it depends on.
  std::vector<int> open_pos = fp.need_pos, open_neg = fp.need_neg;
  std::vector<int> changed;  // facts of the new step's effects whose last change has been passed
  std::vector<int> touched_facts = fp.add;
  for (int f : fp.del)
    if (!contains(touched_facts, f)) touched_facts.push_back(f);
  std::vector<int> reads_open = fp.reads;
  for (int v : fp.writes)
    if (!contains(reads_open, v)) reads_open.push_back(v);
  std::vector<int> writes_done;  // written vars whose last writer has been passed
  for (const StepNode* s = parent.last.get(); s != nullptr; s = s->parent.get()) {
    const SnapFootprint& sf =
        s->kind == SnapKind::kEnd ? end_fp_[static_cast<size_t>(s->action)] : start_fp_[static_cast<size_t>(s->action)];
    bool depends = false;
    // Achievers of what it needs.
    for (auto it = open_pos.begin(); it != open_pos.end();) {
      if (contains(sf.add, *it)) {
        depends = true;
        it = open_pos.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = open_neg.begin(); it != open_neg.end();) {
      if (contains(sf.del, *it)) {
        depends = true;
        it = open_neg.erase(it);
      } else {
        ++it;
      }
    }
    // Users of facts it changes (since their last change), and that change.
    for (int f : touched_facts) {
      if (contains(changed, f)) continue;
      if (contains(sf.need_pos, f) || contains(sf.need_neg, f)) depends = true;
      if (contains(sf.add, f) || contains(sf.del, f)) {
        depends = true;
        changed.push_back(f);
      }
    }
    // Numeric variables: the last writer of what it reads or writes; the
    // readers since the last write of what it writes.
    for (auto it = reads_open.begin(); it != reads_open.end();) {
      if (contains(sf.writes, *it)) {
        depends = true;
        it = reads_open.erase(it);
      } else {
        ++it;
      }
    }
    for (int v : fp.writes) {
      if (contains(writes_done, v)) continue;
      if (contains(sf.reads, v)) depends = true;
      if (contains(sf.writes, v)) writes_done.push_back(v);
    }
    if (depends) step->edges.push_back(minDistance(s->point, step->point, eps));
  }
  if (kind == SnapKind::kEnd) {
    step->edges.push_back(minDistance(start_point, step->point, dur_lb));
    if (std::isfinite(dur_ub)) step->edges.push_back(maxDistance(start_point, step->point, dur_ub));
  }
  // Earliest time of the new point; a full Bellman-Ford only if an upper
  // bound would push earlier points.
  child->num_points = parent.num_points + 1;
  child->earliest = parent.earliest;
  double t = 0.0;
  for (const auto& e : step->edges)
    if (e.to == step->point) t = std::max(t, parent.earliest[static_cast<size_t>(e.from)] + e.weight);
  child->earliest.push_back(t);
  bool ok = true;
  for (const auto& e : step->edges)
    if (child->earliest[static_cast<size_t>(e.from)] + e.weight > child->earliest[static_cast<size_t>(e.to)] + 1e-9)
      ok = false;
  if (!ok) {
    std::vector<StnEdge> all;
    for (const StepNode* s = step.get(); s != nullptr; s = s->parent.get())
      all.insert(all.end(), s->edges.begin(), s->edges.end());
    if (!earliestSchedule(child->num_points, all, &child->earliest)) {
      ++stats_.stn_rejected;
      return false;
    }
  }
  child->last = std::move(step);
  return true;
}

bool TemporalPlanner::Impl::prepareStart(const Node& n, int a, PreparedStart* p) {
  const GroundAction& ga = task_.actions[static_cast<size_t>(a)];
  for (const auto& r : n.running)
    if (r.action == a) return false;  // no self-overlap
  if (!holds(ga.at_start, n.facts, n.vars, 0.0)) return false;
  // Duration bounds, in the state where it starts.
  double lb = 0.0, ub = std::numeric_limits<double>::infinity();
  if (ga.durative) {
    for (const auto& d : ga.duration) {
      const double v = d.value.evaluate(n.vars, 0.0);
      if (!std::isfinite(v)) return false;
      if (d.comparison == pddl::GroundComparison::kEqual) {
        lb = std::max(lb, v);
        ub = std::min(ub, v);
      } else if (d.comparison == pddl::GroundComparison::kGreaterEqual ||
                 d.comparison == pddl::GroundComparison::kGreater) {
        lb = std::max(lb, v);
      } else {
        ub = std::min(ub, v);
      }
    }
    if (lb > ub + 1e-9) return false;
    bool reads_duration = false;
    for (const GroundEffects* e : {&ga.start_effects, &ga.end_effects})
      for (const auto& ne : e->numeric)
        for (const auto& nd : ne.value.nodes) reads_duration |= nd.op == NumericExpr::Op::kDuration;
    for (const GroundCondition* c : {&ga.over_all, &ga.at_end})
      for (const auto& nc : c->numeric)
        for (const NumericExpr* ex : {&nc.lhs, &nc.rhs})
          for (const auto& nd : ex->nodes) reads_duration |= nd.op == NumericExpr::Op::kDuration;
    // Effects that read ?duration fix it at its lower bound, so the printed
    // schedule and the effects agree.
    if (reads_duration) ub = lb;
  }
  p->action = a;
  p->lb = lb;
  p->ub = ub;
  p->child = std::make_unique<Node>();
  Node* child = p->child.get();
  child->facts = n.facts;
  child->vars = n.vars;
  child->running = n.running;
  child->context = n.context;
  child->has_infeasible = n.has_infeasible;
  // Effects that do not read indirect values first: they set the trigger atoms.
  GroundEffects plain;
  plain.add = ga.start_effects.add;
  plain.del = ga.start_effects.del;
  for (const auto& ne : ga.start_effects.numeric) (ne.uses_indirect ? p->indirect_effects : plain).numeric.push_back(ne);
  applyEffects(plain, n.vars, lb, child);
  if (ga.uses_attachment) {
    p->query.action = ga.name;
    p->query.args = ga.args;
    for (int tv : ga.trigger_vars) {
      TriggerAtom t;
      t.function = task_.variables[static_cast<size_t>(tv)].function;
      t.args = task_.variables[static_cast<size_t>(tv)].args;
      t.value = child->vars[static_cast<size_t>(tv)];
      p->query.triggers.push_back(t);
    }
  }
  return true;
}

std::unique_ptr<Node> TemporalPlanner::Impl::finishStart(const Node& n, PreparedStart& p,
                                                         const Result<AttachmentAnswer>* ans) {
  const int a = p.action;
  const GroundAction& ga = task_.actions[static_cast<size_t>(a)];
  std::unique_ptr<Node> child = std::move(p.child);
  const double lb = p.lb, ub = p.ub;
  const double g_before = metricValue(n.vars, 0.0);
  std::vector<double> indirect(indirect_vars_.size(), 0.0);
  std::shared_ptr<AttachmentRecord> record;
  if (ga.uses_attachment) {
    if (ans == nullptr || !ans->isOk()) {
      // An error in the module for this action: report it once, treat the action as inapplicable here.
      if (message_.empty())
        message_ = "attachment '" + attachment_->name() + "' failed on " + ga.toString() + ": " +
                   (ans == nullptr ? std::string("no answer") : ans->status().message());
      ++stats_.infeasible_pruned;
      unsafe_pruning_ = true;
      return nullptr;
    }
    const AttachmentAnswer& answer = ans->value();
    record = std::make_shared<AttachmentRecord>();
    record->values = answer.values;
    record->motion_plan = answer.motion_plan;
    record->feasible = answer.feasible;
    record->reason = answer.reason;
    if (!answer.feasible) {
      if (opt_.feasibility == FeasibilityPolicy::kPrune) {
        ++stats_.infeasible_pruned;
        unsafe_pruning_ = true;
        return nullptr;
      }
      child->has_infeasible = true;
    }
    for (size_t k = 0; k < indirect_vars_.size(); ++k) {
      auto it = answer.values.find(indirect_names_[k]);
      indirect[k] = it == answer.values.end() ? 0.0 : it->second;
      if (indirect[k] < 0) metric_monotone_ = false;  // negative motion costs void the optimality proof
    }
    child->context = answer.successor;
  }
  if (!p.indirect_effects.numeric.empty())
    applyEffects(p.indirect_effects, withIndirect(n.vars, indirect), lb, child.get());
  if (ga.durative) {
    if (!holds(ga.over_all, child->facts, withIndirect(child->vars, indirect), lb)) return nullptr;
  }
  if (!invariantsHold(*child, -1)) return nullptr;
  const double delta = metricValue(child->vars, 0.0) - g_before;
  if (!addStep(n, child.get(), a, ga.durative ? SnapKind::kStart : SnapKind::kInstant,
               start_fp_[static_cast<size_t>(a)], -1, 0, 0, record, delta))
    return nullptr;
  if (ga.durative) {
    Running r;
    r.action = a;
    r.start_point = child->num_points - 1;
    r.duration_lb = lb;
    r.duration_ub = ub;
    r.duration = lb;
    r.indirect = indirect;
    auto pos = std::lower_bound(child->running.begin(), child->running.end(), r,
                                [](const Running& x, const Running& y) { return x.action < y.action; });
    child->running.insert(pos, r);
  }
  double makespan = 0.0;
  for (double t : child->earliest) makespan = std::max(makespan, t);
  child->g = metricValue(child->vars, metric_uses_time_ ? makespan : 0.0);
  return child;
}

std::unique_ptr<Node> TemporalPlanner::Impl::applyEnd(const Node& n, size_t ri) {
  const Running& r = n.running[ri];
  const GroundAction& ga = task_.actions[static_cast<size_t>(r.action)];
  const std::vector<double> eval = withIndirect(n.vars, r.indirect);
  if (!holds(ga.at_end, n.facts, eval, r.duration)) return nullptr;
  if (!holds(ga.over_all, n.facts, eval, r.duration)) return nullptr;
  auto child = std::make_unique<Node>();
  child->facts = n.facts;
  child->vars = n.vars;
  child->running = n.running;
  child->running.erase(child->running.begin() + static_cast<long>(ri));
  child->context = n.context;
  child->has_infeasible = n.has_infeasible;
  const double g_before = metricValue(n.vars, 0.0);
  applyEffects(ga.end_effects, eval, r.duration, child.get());
  if (!invariantsHold(*child, -1)) return nullptr;
  const double delta = metricValue(child->vars, 0.0) - g_before;
  if (!addStep(n, child.get(), r.action, SnapKind::kEnd, end_fp_[static_cast<size_t>(r.action)], r.start_point,
               r.duration_lb, r.duration_ub, nullptr, delta))
    return nullptr;
  double makespan = 0.0;
  for (double t : child->earliest) makespan = std::max(makespan, t);
  child->g = metricValue(child->vars, metric_uses_time_ ? makespan : 0.0);
  return child;
}

void TemporalPlanner::Impl::successors(const Node& n, std::vector<std::unique_ptr<Node>>* out, bool defer) {
  out->clear();
  for (size_t ri = 0; ri < n.running.size(); ++ri)
    if (auto c = applyEnd(n, ri)) out->push_back(std::move(c));
  // Starts: prepared first, so that the attachment answers all of this
  // state's queries in one batch (one round trip for a remote module).
  std::vector<PreparedStart> prepared;
  std::vector<AttachmentQuery> queries;
  std::vector<int> query_of;
  for (size_t a = 0; a < task_.actions.size(); ++a) {
    if (disabled_[a]) continue;  // a move into a transit fact (transit_pruning.h)
    PreparedStart p;
    if (!prepareStart(n, static_cast<int>(a), &p)) continue;
    if (defer && task_.actions[a].uses_attachment && attachment_ != nullptr) {
      // Deferred: the attachment is called only if this successor is popped.
      auto d = std::make_unique<Node>();
      d->parent = &n;
      d->g = n.g + action_lb_[a];
      d->h = std::max(0.0, n.g + n.h - d->g);
      d->has_infeasible = n.has_infeasible;
      d->deferred = std::make_shared<PreparedStart>(std::move(p));
      out->push_back(std::move(d));
      continue;
    }
    if (task_.actions[a].uses_attachment) {
      query_of.push_back(static_cast<int>(queries.size()));
      queries.push_back(p.query);
    } else {
      query_of.push_back(-1);
    }
    prepared.push_back(std::move(p));
  }
  std::vector<Result<AttachmentAnswer>> answers;
  if (!queries.empty() && attachment_ != nullptr) {
    const auto c0 = Clock::now();
    answers = attachment_->evaluateBatch(queries, n.context);
    stats_.attachment_seconds += std::chrono::duration<double>(Clock::now() - c0).count();
    stats_.attachment_calls += static_cast<long>(queries.size());
  }
  for (size_t i = 0; i < prepared.size(); ++i) {
    const int qi = query_of[i];
    const Result<AttachmentAnswer>* ans =
        qi >= 0 && static_cast<size_t>(qi) < answers.size() ? &answers[static_cast<size_t>(qi)] : nullptr;
    if (auto c = finishStart(n, prepared[i], ans)) out->push_back(std::move(c));
  }
  stats_.generated += static_cast<long>(out->size());
}

std::string TemporalPlanner::Impl::stateKey(const Node& n, bool with_belief) const {
  std::string k;
  k.reserve(n.facts.size() * 8 + n.vars.size() * 8 + 64);
  appendBytes(k, n.facts.data(), n.facts.size() * sizeof(std::uint64_t));
  for (size_t v = 0; v < n.vars.size(); ++v) {
    if (metric_only_[v]) continue;
    appendBytes(k, &n.vars[v], sizeof(double));
  }
  for (const auto& r : n.running) {
    appendBytes(k, &r.action, sizeof(int));
    appendBytes(k, &r.duration, sizeof(double));
    for (double x : r.indirect) appendBytes(k, &x, sizeof(double));
  }
  const char flag = n.has_infeasible ? 1 : 0;
  k.push_back(flag);
  const GeometricContext& c = n.context;
  k += c.location;
  k.push_back('\0');
  appendBytes(k, &c.roadmap_node, sizeof(int));
  for (const auto& e : c.roadmap_edits) {
    k += e;
    k.push_back('\0');
  }
  k += c.extension_key;
  k.push_back('\0');
  if (with_belief) {
    appendBytes(k, c.mean.data(), sizeof(double) * 3);
    appendBytes(k, c.covariance.data(), sizeof(double) * 9);
    for (double x : c.extension) appendBytes(k, &x, sizeof(double));
  }
  return k;
}

std::vector<RelaxedRunningEnd> TemporalPlanner::Impl::relaxedRunning(const Node& n) const {
  std::vector<RelaxedRunningEnd> out;
  for (const auto& r : n.running) {
    RelaxedRunningEnd e;
    e.ground_action = r.action;
    e.pre = relaxed_end_pre_[static_cast<size_t>(r.action)];
    e.add = relaxed_end_add_[static_cast<size_t>(r.action)];
    // The metric increase its end will cause, now that its values are known.
    const GroundAction& ga = task_.actions[static_cast<size_t>(r.action)];
    Node tmp;
    tmp.facts = n.facts;
    tmp.vars = n.vars;
    applyEffects(ga.end_effects, withIndirect(n.vars, r.indirect), r.duration, &tmp);
    e.cost = metric_monotone_ ? std::max(0.0, metricValue(tmp.vars, 0.0) - metricValue(n.vars, 0.0)) : 0.0;
    out.push_back(std::move(e));
  }
  return out;
}

double TemporalPlanner::Impl::admissibleH(const Node& n) {
  if (opt_.heuristic == HeuristicKind::kBlind) return 0.0;
  const auto running = relaxedRunning(n);
  std::string key;
  appendBytes(key, n.facts.data(), n.facts.size() * sizeof(std::uint64_t));
  for (const auto& r : running) {
    appendBytes(key, &r.ground_action, sizeof(int));
    appendBytes(key, &r.cost, sizeof(double));
  }
  auto it = h_cache_.find(key);
  if (it != h_cache_.end()) return it->second;
  ++stats_.heuristic_evaluations;
  const double h =
      opt_.heuristic == HeuristicKind::kLmCut ? relaxed_.lmcut(n.facts, running) : relaxed_.hmax(n.facts, running);
  if (h_cache_.size() < 2000000) h_cache_.emplace(std::move(key), h);
  return h;
}

double TemporalPlanner::Impl::ffH(const Node& n, std::vector<int>* helpful, std::vector<int>* helpful_running) {
  ++stats_.heuristic_evaluations;
  return relaxed_.hff(n.facts, relaxedRunning(n), helpful, helpful_running);
}

bool TemporalPlanner::Impl::dominated(
    const Node& n, std::unordered_map<std::string, std::vector<std::pair<double, std::array<double, 9>>>>& table) {
  if (!opt_.dominance) return false;
  const auto& cov = n.context.covariance;
  bool any = false;
  for (double x : cov) any |= x != 0.0;
  if (!any) return false;
  auto& entries = table[stateKey(n, false)];
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sn(cov.data());
  for (const auto& [g, c] : entries) {
    if (g > n.g + 1e-9) continue;
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> so(c.data());
    // Must be PSD: the other's covariance is no larger (up to ε·I).
    const Eigen::Matrix3d d = sn - so + dominance_epsilon_ * Eigen::Matrix3d::Identity();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (d + d.transpose()), Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() >= -1e-12) return true;
  }
  entries.push_back({n.g, cov});
  return false;
}

std::unique_ptr<Node> TemporalPlanner::Impl::initialNode() const {
  auto n = std::make_unique<Node>();
  n->facts.assign(words_, 0);
  for (int f : task_.initial_facts) setBit(n->facts, f, true);
  n->vars = task_.initial_values;
  for (int v : indirect_vars_) n->vars[static_cast<size_t>(v)] = 0.0;
  for (size_t v = 0; v < n->vars.size(); ++v)
    if (task_.variables[v].role != pddl::VariableRole::kDirect && std::isnan(n->vars[v])) n->vars[v] = 0.0;
  n->context = opt_.initial_context;
  n->earliest = {0.0};
  n->num_points = 1;
  n->g = metricValue(n->vars, 0.0);
  return n;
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

std::unique_ptr<Node> TemporalPlanner::Impl::evaluateDeferred(Node& d) {
  const auto c0 = Clock::now();
  std::vector<Result<AttachmentAnswer>> ans = attachment_->evaluateBatch({d.deferred->query}, d.parent->context);
  stats_.attachment_seconds += std::chrono::duration<double>(Clock::now() - c0).count();
  ++stats_.attachment_calls;
  auto child = finishStart(*d.parent, *d.deferred, ans.empty() ? nullptr : &ans.front());
  d.deferred.reset();
  return child;
}

// A* (weight 1) or weighted A*, with duplicate detection and reopening. In
// anytime mode it goes on after a goal, pruning by the incumbent's cost with
// the admissible heuristic, until the open list is empty.
const Node* TemporalPlanner::Impl::astar(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init,
                                         double weight, double bound, bool anytime, PlanResult* best) {
  struct Entry {
    double f, h;
    long id;
    Node* node;
  };
  auto cmp = [](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.id > b.id;  // FIFO among ties: deterministic
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> open(cmp);
  std::unordered_map<std::string, double> best_g;
  std::unordered_map<std::string, std::vector<std::pair<double, std::array<double, 9>>>> dom;
  long next_id = 0;
  init->h = admissibleH(*init);
  if (!std::isfinite(init->h)) return nullptr;
  best_g[stateKey(*init, true)] = init->g;
  (void)dominated(*init, dom);
  init->id = next_id++;
  store.push_back(std::move(init));
  open.push({store.back()->g + weight * store.back()->h, store.back()->h, store.back()->id, store.back().get()});
  const Node* goal = nullptr;
  double incumbent = bound;
  std::vector<std::unique_ptr<Node>> succ;
  long since_check = 0;
  auto enqueue = [&](std::unique_ptr<Node> c) {
    c->id = next_id++;
    store.push_back(std::move(c));
    Node* cn = store.back().get();
    open.push({cn->g + weight * cn->h, cn->h, cn->id, cn});
  };
  // A fully evaluated successor: duplicate and dominance checks, heuristic,
  // bound pruning, then the open list.
  auto admit = [&](std::unique_ptr<Node> c) {
    const std::string key = stateKey(*c, true);
    auto bg = best_g.find(key);
    if (bg != best_g.end() && bg->second <= c->g + 1e-12) {
      ++stats_.duplicates;
      return;
    }
    if (dominated(*c, dom)) {
      ++stats_.dominated;
      return;
    }
    c->h = admissibleH(*c);
    if (!std::isfinite(c->h) || c->g + c->h >= incumbent - 1e-9) return;
    best_g[key] = c->g;
    enqueue(std::move(c));
  };
  while (!open.empty()) {
    if (++since_check >= 64) {
      since_check = 0;
      if (limitsReached()) return goal;
    }
    const Entry e = open.top();
    open.pop();
    Node* n = e.node;
    if (n->deferred) {
      // Evaluate the attachment now, and queue the real successor.
      if (n->g + n->h >= incumbent - 1e-9) continue;
      if (std::unique_ptr<Node> c = evaluateDeferred(*n)) admit(std::move(c));
      continue;
    }
    auto it = best_g.find(stateKey(*n, true));
    if (it != best_g.end() && it->second < n->g - 1e-12) continue;  // stale
    if (n->g + n->h >= incumbent - 1e-9) continue;                   // cannot improve
    if (isGoal(*n)) {
      goal = n;
      incumbent = n->g;
      if (stats_.first_plan_seconds < 0) stats_.first_plan_seconds = elapsed();
      if (best != nullptr) {
        *best = makePlan(*n, PlanStatus::kBestFound);
        best->improvements.push_back({elapsed(), best->cost});
        if (opt_.on_plan) {
          PlanResult copy = *best;
          report(&copy);
          opt_.on_plan(copy);
        }
      }
      if (!anytime && weight <= 1.0) return goal;
      continue;
    }
    ++stats_.expanded;
    successors(*n, &succ, opt_.defer_attachment_calls);
    for (auto& c : succ) {
      if (c->deferred) {
        // Queued on its lower bound; evaluated (and admitted) when popped.
        if (c->g + c->h >= incumbent - 1e-9) continue;
        enqueue(std::move(c));
        continue;
      }
      admit(std::move(c));
    }
  }
  return goal;
}

// Greedy best-first search on h^FF with helpful actions (dual queue), for the
// anytime mode's fast first plan.
const Node* TemporalPlanner::Impl::gbfs(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init) {
  struct Entry {
    double h;
    long id;
    Node* node;
  };
  auto cmp = [](const Entry& a, const Entry& b) { return a.h != b.h ? a.h > b.h : a.id > b.id; };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> open(cmp), preferred(cmp);
  std::unordered_set<std::string> seen;
  long next_id = 0;
  std::vector<int> helpful, helpful_running;
  init->h = ffH(*init, &helpful, &helpful_running);
  if (!std::isfinite(init->h)) return nullptr;
  seen.insert(stateKey(*init, true));
  init->id = next_id++;
  store.push_back(std::move(init));
  open.push({store.back()->h, store.back()->id, store.back().get()});
  std::vector<std::unique_ptr<Node>> succ;
  long since_check = 0;
  int turn = 0;
  while (!open.empty() || !preferred.empty()) {
    if (++since_check >= 64) {
      since_check = 0;
      if (limitsReached()) return nullptr;
    }
    auto& q = (!preferred.empty() && (turn++ % 3 != 2 || open.empty())) ? preferred : open;
    const Entry e = q.top();
    q.pop();
    Node* n = e.node;
    if (isGoal(*n)) {
      if (stats_.first_plan_seconds < 0) stats_.first_plan_seconds = elapsed();
      return n;
    }
    ++stats_.expanded;
    helpful.clear();
    helpful_running.clear();
    (void)ffH(*n, &helpful, &helpful_running);
    std::set<int> help_actions(helpful.begin(), helpful.end());
    std::set<int> help_ends;
    for (int k : helpful_running) help_ends.insert(n->running[static_cast<size_t>(k)].action);
    successors(*n, &succ);
    for (auto& c : succ) {
      if (!seen.insert(stateKey(*c, true)).second) {
        ++stats_.duplicates;
        continue;
      }
      c->h = ffH(*c, nullptr, nullptr);
      if (!std::isfinite(c->h)) continue;
      const int act = c->last->action;
      const bool is_helpful = c->last->kind == SnapKind::kEnd ? help_ends.count(act) > 0 : help_actions.count(act) > 0;
      c->id = next_id++;
      store.push_back(std::move(c));
      Node* cn = store.back().get();
      (is_helpful ? preferred : open).push({cn->h, cn->id, cn});
      if (is_helpful) open.push({cn->h, cn->id, cn});
    }
  }
  return nullptr;
}

PlanResult TemporalPlanner::Impl::solve() {
  t0_ = Clock::now();
  PlanResult result;
  Status s = setup();
  if (!s) {
    result.status = PlanStatus::kInputError;
    result.message = s.message();
    report(&result);
    return result;
  }
  if (!task_.goal_relaxed_reachable) {
    result.status = PlanStatus::kUnsolvable;
    result.message = "proven unsolvable: the goal is not reachable even in the delete relaxation";
    report(&result);
    return result;
  }
  std::deque<std::unique_ptr<Node>> store;
  PlanResult best;
  bool have_plan = false;
  if (opt_.mode == SearchMode::kOptimal) {
    const Node* goal = astar(store, initialNode(), 1.0, std::numeric_limits<double>::infinity(), false, nullptr);
    if (goal != nullptr) {
      best = makePlan(*goal, PlanStatus::kOptimal);
      best.improvements.push_back({elapsed(), best.cost});
      have_plan = true;
    }
  } else {
    const Node* first = gbfs(store, initialNode());
    double bound = std::numeric_limits<double>::infinity();
    if (first != nullptr) {
      best = makePlan(*first, PlanStatus::kBestFound);
      best.improvements.push_back({elapsed(), best.cost});
      have_plan = true;
      bound = first->g;
      if (opt_.on_plan) {
        PlanResult copy = best;
        report(&copy);
        opt_.on_plan(copy);
      }
    }
    if (!out_of_time_ && !out_of_memory_) {
      store.clear();
      PlanResult improved;
      const Node* g = astar(store, initialNode(), opt_.anytime_weight, bound, true, &improved);
      if (g != nullptr) {
        const auto prev = best.improvements;
        best = improved;
        best.improvements.insert(best.improvements.begin(), prev.begin(), prev.end());
        have_plan = true;
      }
    }
  }
  const bool exhausted = !out_of_time_ && !out_of_memory_;
  if (have_plan) {
    result = best;
    const bool proof = exhausted && metric_monotone_;
    result.status = proof ? PlanStatus::kOptimal : PlanStatus::kBestFound;
    if (!exhausted)
      result.message = out_of_time_ ? "time limit reached: best plan found so far" : "memory limit reached: best plan found so far";
    else if (!metric_monotone_)
      result.message = "best found: the metric is not monotone (negative or non-additive cost changes), so optimality is not claimed";
    else {
      std::ostringstream m;
      m << "optimal: cost-optimal for this attachment (search space exhausted with an admissible heuristic";
      if (dominance_epsilon_ > 0)
        m << "; states whose beliefs differ by less than " << dominance_epsilon_ << " m^2 + rad^2 are merged";
      result.message = m.str() + ")";
    }
    if (opt_.feasibility == FeasibilityPolicy::kCheckFinal) {
      for (size_t i = 0; i < result.steps.size(); ++i) {
        if (!result.steps[i].feasible) {
          std::ostringstream os;
          os << "no feasible plan on this roadmap: the " << (result.status == PlanStatus::kOptimal ? "optimal" : "best")
             << " plan's step " << (i + 1) << " " << result.steps[i].actionString() << " is infeasible ("
             << result.steps[i].infeasible_reason << ")";
          PlanResult rejected;
          rejected.status = PlanStatus::kNoFeasiblePlan;
          rejected.message = os.str();
          rejected.steps = result.steps;
          rejected.cost = result.cost;
          rejected.makespan = result.makespan;
          rejected.improvements = result.improvements;
          result = rejected;
          break;
        }
      }
    }
  } else if (out_of_time_) {
    result.status = PlanStatus::kTimeLimit;
    result.message = "time limit of " + std::to_string(opt_.time_limit) + " s reached before any plan was found";
  } else if (out_of_memory_) {
    result.status = PlanStatus::kMemoryLimit;
    result.message = "memory limit of " + std::to_string(opt_.memory_limit_mb) + " MB reached before any plan was found";
  } else if (unsafe_pruning_) {
    result.status = PlanStatus::kNoFeasiblePlan;
    result.message = "no feasible plan on this roadmap: every plan needs an action the attachment reports infeasible";
    if (!message_.empty()) result.message += "; " + message_;
  } else {
    result.status = PlanStatus::kUnsolvable;
    result.message = "proven unsolvable: the search space was exhausted without reaching the goal";
  }
  report(&result);
  return result;
}

std::string formatPlan(const PlanResult& result, double epsilon, bool with_step_comments) {
  int decimals = 3;
  if (epsilon > 0) decimals = std::max(3, static_cast<int>(std::ceil(-std::log10(epsilon))) + 1);
  std::ostringstream os;
  os << std::fixed;
  for (const auto& s : result.steps) {
    os << std::setprecision(decimals) << s.start << ": " << s.actionString();
    if (s.durative) os << " [" << std::setprecision(decimals) << s.duration << "]";
    if (with_step_comments) {
      os << " ; cost " << std::setprecision(3) << s.cost;
      auto len = s.attachment_values.find("length");
      if (len != s.attachment_values.end()) os << ", length " << std::setprecision(2) << len->second << " m";
      if (!s.feasible) os << ", INFEASIBLE: " << s.infeasible_reason;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace task
}  // namespace mptp
