// TemporalPlanner (temporal_planner.h) and the outer layer of its Impl: the
// task analysis of setup() and the modes of solve(). The search node, the
// successor generator, the search engines and the plan extraction are in the
// files that planner_internal.h lists.
#include "planner_internal.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mptp/common/reclaimer.h"
#include "mptp/task/transit_pruning.h"

namespace mptp {
namespace task {

namespace {

void collectVars(const NumericExpr& e, std::vector<int>* out) {
  for (int v : e.variables())
    if (!contains(*out, v)) out->push_back(v);
}

}  // namespace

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
  // Parallel attachment calls: a pool when the module allows concurrent
  // calls, else as many as the module answers at once.
  if (attachment_ != nullptr && needs_attachment) {
    if (attachment_->concurrentEvaluate()) {
      parallel_calls_ = opt_.threads <= 0 ? ThreadPool::cores() : opt_.threads;
      if (parallel_calls_ > 1) pool_ = std::make_unique<ThreadPool>(parallel_calls_);
    } else {
      parallel_calls_ = std::max(1, attachment_->batchParallelism());
    }
  }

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
    if (metric_uses_time_) {
      // The coefficient of total-time, and whether the metric is linear in it.
      const double t1 = task_.metric.expression.evaluate(zero, 0.0, 1.0) - m0;
      const double t2 = task_.metric.expression.evaluate(zero, 0.0, 2.0) - m0;
      if (std::abs(t2 - 2 * t1) > 1e-9) metric_linear_ = false;
      time_coef_ = sign * t1;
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

  // The search never starts an action that is running (no self-overlap, as
  // in POPF), while PDDL 2.1 and VAL allow it. Find an action for which that
  // may lose a plan, so that the status does not claim more than it proves.
  // An action is safe when its start blocks a second start, or when a second,
  // overlapping instance can never help: it deletes nothing, no action
  // deletes what it adds (the first instance added it earlier), it writes
  // only metric accumulators, and it calls no attachment (whose context a
  // second call would move). Dropping the second instance then leaves every
  // fact and every value a condition reads unchanged, and the metric no larger.
  self_overlap_action_.clear();
  {
    std::vector<char> deleted(static_cast<size_t>(num_facts_), 0);
    for (const auto& a : task_.actions)
      for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
        for (int f : e->del) deleted[static_cast<size_t>(f)] = 1;
    for (const auto& a : task_.actions) {
      if (!a.durative) continue;
      bool blocks = false;
      for (int f : a.at_start.positive) blocks |= contains(a.start_effects.del, f) && !contains(a.start_effects.add, f);
      for (int f : a.at_start.negative) blocks |= contains(a.start_effects.add, f);
      for (int f : a.over_all.negative) blocks |= contains(a.start_effects.add, f);
      bool useless_twice = !a.uses_attachment;
      for (const GroundEffects* e : {&a.start_effects, &a.end_effects}) {
        useless_twice &= e->del.empty();
        for (int f : e->add) useless_twice &= !deleted[static_cast<size_t>(f)];
        for (const auto& ne : e->numeric) useless_twice &= metric_only_[static_cast<size_t>(ne.var)] != 0;
      }
      if (!blocks && !useless_twice) {
        self_overlap_action_ = a.toString();
        break;
      }
    }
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
  std::vector<AttachmentValues> lb_answers(na);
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
        lbvars[static_cast<size_t>(indirect_vars_[k])] = std::max(0.0, lb.get(indirect_names_[k]));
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
  lb_values_ = std::move(lb_answers);
  relaxed_ = RelaxedHeuristic(num_facts_, pre, add, cost, task_.goal.positive);
  if (metric_uses_time_ && time_coef_ > 0) setupTimeRelaxation();
  setupNumericConditions();
  return Status::ok();
}

void TemporalPlanner::Impl::setupTimeRelaxation() {
  // Each action as two relaxed actions, so that its start effects are not
  // charged its duration: the start (cost 0, its at-start condition, its
  // start adds) and the end (cost: a lower bound on the duration that holds
  // in every state; needs the at-start, over-all and at-end conditions).
  // h^max over these costs is then the earliest time at which the goals can
  // hold, with every fact true now available at time 0 (relaxed_time_).
  std::vector<std::vector<int>> pre, add;
  std::vector<double> cost;
  std::vector<char> written(task_.variables.size(), 0);
  for (const auto& a : task_.actions)
    for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
      for (const auto& ne : e->numeric) written[static_cast<size_t>(ne.var)] = 1;
  for (const auto& ga : task_.actions) {
    pre.push_back(ga.at_start.positive);
    std::vector<int> a = ga.start_effects.add;
    if (!ga.durative)
      for (int f : ga.end_effects.add)
        if (!contains(a, f)) a.push_back(f);
    add.push_back(a);
    cost.push_back(0.0);
    if (!ga.durative) continue;
    double lb = 0.0;
    for (const auto& d : ga.duration) {
      if (d.comparison != pddl::GroundComparison::kEqual && d.comparison != pddl::GroundComparison::kGreaterEqual &&
          d.comparison != pddl::GroundComparison::kGreater)
        continue;
      bool fixed = true;  // reads only variables that nothing changes
      for (int v : d.value.variables()) fixed &= !written[static_cast<size_t>(v)];
      if (!fixed) continue;
      const double v = d.value.evaluate(task_.initial_values, 0.0);
      if (std::isfinite(v)) lb = std::max(lb, v);
    }
    std::vector<int> p = ga.at_start.positive;
    for (const GroundCondition* c : {&ga.over_all, &ga.at_end})
      for (int f : c->positive)
        if (!contains(p, f)) p.push_back(f);
    pre.push_back(p);
    add.push_back(ga.end_effects.add);
    cost.push_back(lb);
  }
  relaxed_time_ = RelaxedHeuristic(num_facts_, pre, add, cost, task_.goal.positive);
  time_relaxation_ = true;
}

void TemporalPlanner::Impl::setupNumericConditions() {
  // Variables only constant positive increases change, and by which actions.
  const size_t nv = task_.variables.size();
  std::vector<char> written(nv, 0), monotone(nv, 1);
  for (const auto& a : task_.actions)
    for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
      for (const auto& ne : e->numeric) written[static_cast<size_t>(ne.var)] = 1;
  std::vector<std::vector<std::pair<int, double>>> increasers(nv);
  for (size_t ai = 0; ai < task_.actions.size(); ++ai) {
    const GroundAction& a = task_.actions[ai];
    for (const GroundEffects* e : {&a.start_effects, &a.end_effects})
      for (const auto& ne : e->numeric) {
        const size_t v = static_cast<size_t>(ne.var);
        bool constant = ne.op == pddl::AssignOp::kIncrease && !ne.uses_indirect;
        for (int r : ne.value.variables()) constant &= !written[static_cast<size_t>(r)];
        const double amount = constant ? ne.value.evaluate(task_.initial_values, 0.0) : 0.0;
        if (!constant || !std::isfinite(amount) || amount < 0) monotone[v] = 0;
        else if (amount > 0) increasers[v].push_back({static_cast<int>(ai), amount});
      }
  }
  std::vector<RelaxedNumericCondition> conds;
  auto convert = [&](const GroundCondition& c) {
    std::vector<int> ids;
    for (const auto& nc : c.numeric) {
      const NumericExpr* x = nullptr;
      const NumericExpr* k = nullptr;
      bool strict = false;
      const auto single = [](const NumericExpr& e) { return e.nodes.size() == 1 && e.nodes[0].op == NumericExpr::Op::kVar; };
      using C = pddl::GroundComparison;
      if (single(nc.lhs) && (nc.comparison == C::kGreaterEqual || nc.comparison == C::kGreater)) {
        x = &nc.lhs;
        k = &nc.rhs;
        strict = nc.comparison == C::kGreater;
      } else if (single(nc.rhs) && (nc.comparison == C::kLessEqual || nc.comparison == C::kLess)) {
        x = &nc.rhs;
        k = &nc.lhs;
        strict = nc.comparison == C::kLess;
      }
      if (x == nullptr) continue;
      const int var = x->nodes[0].var;
      if (!monotone[static_cast<size_t>(var)] || !written[static_cast<size_t>(var)]) continue;
      RelaxedNumericCondition r;
      r.var = var;
      r.strict = strict;
      const NumericExpr threshold = *k;
      r.threshold = [threshold](const std::vector<double>& vars) { return threshold.evaluate(vars, 0.0); };
      r.increasers = increasers[static_cast<size_t>(var)];
      ids.push_back(static_cast<int>(conds.size()));
      conds.push_back(std::move(r));
    }
    return ids;
  };
  std::vector<std::vector<int>> per_action(task_.actions.size());
  for (size_t ai = 0; ai < task_.actions.size(); ++ai) {
    const GroundAction& a = task_.actions[ai];
    for (const GroundCondition* c : {&a.at_start, &a.over_all, &a.at_end})
      for (int id : convert(*c)) per_action[ai].push_back(id);
  }
  std::vector<int> goal = convert(task_.goal);
  numeric_goals_seen_ = !conds.empty();
  relaxed_.setNumericConditions(std::move(conds), std::move(per_action), std::move(goal));
}

PlanResult TemporalPlanner::Impl::solve() {
  t0_ = Clock::now();
  // The time limit holds inside the attachment's calls too: a query still
  // running at it answers kTimeLimit (finishStart) and is not memoised.
  struct DeadlineGuard {
    SemanticAttachment* a = nullptr;
    ~DeadlineGuard() {
      if (a != nullptr) a->setDeadline(std::nullopt);
    }
  } deadline_guard;
  if (attachment_ != nullptr && opt_.time_limit > 0 && opt_.time_limit < 1e9) {
    attachment_->setDeadline(std::chrono::steady_clock::now() +
                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(opt_.time_limit)));
    deadline_guard.a = attachment_;
  }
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
    if (!out_of_time_ && !out_of_memory_ && !transport_failed_) {
      store.clear();
      PlanResult improved;
      // Improve with weighted A*; if the greedy phase found nothing (it gave
      // up on a plateau, or its space is exhausted), the first plan comes
      // from the admissible A*, as in the default mode.
      const double weight = first != nullptr ? opt_.anytime_weight : 1.0;
      const Node* g = astar(store, initialNode(), weight, bound, true, &improved);
      if (g != nullptr) {
        const auto prev = best.improvements;
        best = improved;
        best.improvements.insert(best.improvements.begin(), prev.begin(), prev.end());
        have_plan = true;
      }
    }
  }
  const bool exhausted = !out_of_time_ && !out_of_memory_ && !transport_failed_;
  if (have_plan) {
    result = best;
    // The lower bounds steer the search where a heuristic or deferred calls use them.
    const bool bounds_used = attachment_ != nullptr && (opt_.heuristic != HeuristicKind::kBlind || opt_.defer_attachment_calls);
    const bool bounds_hold = !bounds_used || stats_.lower_bound_violations == 0;
    // A total-time metric is optimised when it is linear in total-time with a
    // non-negative coefficient: g is then the schedule's makespan term, states
    // merge only when their role points are no later (TemporalSignature), and
    // the time relaxation bounds the rest.
    const bool time_ok = !metric_uses_time_ || (metric_linear_ && time_coef_ >= 0);
    const bool proof = exhausted && metric_monotone_ && time_ok && self_overlap_action_.empty() && bounds_hold;
    result.status = proof ? PlanStatus::kOptimal : PlanStatus::kBestFound;
    if (!exhausted)
      result.message = transport_failed_ ? "the motion module stopped answering (" + transport_message_ + "): best plan found so far"
                       : out_of_time_ ? "time limit reached: best plan found so far"
                                      : "memory limit reached: best plan found so far";
    else if (!metric_monotone_)
      result.message = "best found: the metric is not monotone (negative or non-additive cost changes), so optimality is not claimed";
    else if (!time_ok)
      result.message =
          "best found: the metric is not linear in total-time with a non-negative coefficient, so optimality is not "
          "claimed";
    else if (!bounds_hold)
      result.message = "best found: " + lb_violation_ + " (" + std::to_string(stats_.lower_bound_violations) +
                       " answers below their bounds), so the heuristic is not admissible and optimality is not claimed";
    else if (!self_overlap_action_.empty())
      result.message = "best found: optimal among plans in which no action overlaps itself; " + self_overlap_action_ +
                       " could start again while it runs, so optimality over all plans is not claimed";
    else {
      // What the proof rests on beyond exact argument, each named.
      std::ostringstream m;
      m << "optimal: cost-optimal for this attachment (search space exhausted with an admissible heuristic";
      if (dominance_epsilon_ > 0)
        m << "; states whose beliefs differ by less than " << dominance_epsilon_ << " m^2 + rad^2 are merged";
      if (metric_uses_time_)
        m << "; total-time is the makespan of the earliest schedule, with " << opt_.epsilon
          << " s between dependent happenings";
      const std::string lb = bounds_used ? attachment_->lowerBoundAssumption() : "";
      if (!lb.empty())
        m << "; admissible if " << lb << ": no answer of this search fell below its bound";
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
  } else if (transport_failed_) {
    result.status = PlanStatus::kTransportFailure;
    result.message = "the search stopped with no plan: " + transport_message_;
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
  // The search states (tens of thousands after a long search: tens of ms to
  // free) go on the reclaimer's thread, so that the caller's time limit does
  // not also pay for returning their memory.
  Reclaimer::instance().later(std::move(store));
  report(&result);
  return result;
}

}  // namespace task
}  // namespace mptp
