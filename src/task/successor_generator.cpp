// Successor generation (planner_internal.h): conditions and effects, start
// and end snap actions, the semantic attachment's calls (batched per state or
// deferred until popped), and the successor's STN with POPF's ordering.
#include "planner_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mptp {
namespace task {

namespace {

inline bool testBit(const std::vector<std::uint64_t>& b, int i) {
  return (b[static_cast<size_t>(i) >> 6] >> (static_cast<unsigned>(i) & 63u)) & 1u;
}

}  // namespace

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
    if (r.action == a) return false;  // no self-overlap (TemporalPlanner::Impl::setup finds where that loses plans)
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
    if (ans != nullptr && ans->status().code() == StatusCode::kTimeLimit) {
      // Cut short by the call's deadline: the time is up for the search too.
      out_of_time_ = true;
      return nullptr;
    }
    if (ans != nullptr && ans->status().code() == StatusCode::kTransportFailure) {
      // The module is gone: no answer says anything about this action, so
      // the search stops (limitsReached) rather than prune it.
      if (!transport_failed_) transport_message_ = ans->status().message();
      transport_failed_ = true;
      return nullptr;
    }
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
      indirect[k] = answer.values.get(indirect_names_[k]);
      if (indirect[k] < 0) metric_monotone_ = false;  // negative motion costs void the optimality proof
      // The heuristic and the deferred keys rest on the attachment's lower
      // bounds: check each answer against its own (relative 1e-9 for rounding).
      const double lbv = static_cast<size_t>(a) < lb_values_.size() ? lb_values_[static_cast<size_t>(a)].get(indirect_names_[k]) : 0.0;
      if (indirect[k] < lbv - 1e-9 * std::max(1.0, std::fabs(lbv))) {
        ++stats_.lower_bound_violations;
        if (lb_violation_.empty()) {
          std::ostringstream os;
          os << "the attachment answered (" << indirect_names_[k] << ") = " << indirect[k] << " for " << ga.toString()
             << ", below its lower bound " << lbv;
          lb_violation_ = os.str();
        }
      }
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
      // Deferred: the attachment is called only if this successor is popped
      // (or, with parallel calls, just before; evaluateDeferred).
      auto d = std::make_unique<Node>();
      d->parent = &n;
      d->g = n.g + action_lb_[a];
      d->h = std::max(0.0, n.g + n.h - d->g);
      if (opt_.heuristic != HeuristicKind::kBlind) {
        // The child's cost part without its answer: the parent's committed
        // ends, this action's cost at its lower bound (in g) and the
        // relaxation from the facts after its start, with it running.
        std::vector<int> ids = runningActions(n);
        if (task_.actions[a].durative)
          ids.insert(std::lower_bound(ids.begin(), ids.end(), static_cast<int>(a)), static_cast<int>(a));
        const double rest = relaxedRestH(p.child->facts, ids);
        if (!std::isfinite(rest)) continue;  // no completion: the real child's h is infinite too
        d->h = std::max(d->h, n.committed + rest);
      }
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
    answers = evaluateAll(queries, n.context);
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

std::vector<Result<AttachmentAnswer>> TemporalPlanner::Impl::evaluateAll(const std::vector<AttachmentQuery>& queries,
                                                                        const GeometricContext& context) {
  if (pool_ == nullptr || queries.size() < 2) return attachment_->evaluateBatch(queries, context);
  std::vector<const GeometricContext*> contexts(queries.size(), &context);
  return evaluateEach(queries, contexts);
}

std::vector<Result<AttachmentAnswer>> TemporalPlanner::Impl::evaluateEach(
    const std::vector<AttachmentQuery>& queries, const std::vector<const GeometricContext*>& contexts) {
  if (pool_ != nullptr && queries.size() > 1) {
    std::vector<std::unique_ptr<Result<AttachmentAnswer>>> slots(queries.size());
    pool_->run(queries.size(), [&](size_t i) {
      slots[i] = std::make_unique<Result<AttachmentAnswer>>(attachment_->evaluate(queries[i], *contexts[i]));
    });
    std::vector<Result<AttachmentAnswer>> out;
    out.reserve(queries.size());
    for (auto& s : slots) out.push_back(std::move(*s));
    return out;
  }
  return attachment_->evaluateEach(queries, contexts);
}

std::unique_ptr<Node> TemporalPlanner::Impl::evaluateDeferred(Node& d, const std::vector<Node*>& ahead) {
  PreparedStart& p = *d.deferred;
  if (p.answer == nullptr) {
    // This one and the deferred successors `ahead` (the next ones the open
    // list holds) in one parallel batch; their answers wait in their
    // PreparedStart until they are popped.
    std::vector<Node*> batch{&d};
    for (Node* a : ahead)
      if (a != &d && a->deferred != nullptr && a->deferred->answer == nullptr) batch.push_back(a);
    std::vector<AttachmentQuery> queries;
    std::vector<const GeometricContext*> contexts;
    for (const Node* b : batch) {
      queries.push_back(b->deferred->query);
      contexts.push_back(&b->parent->context);
    }
    const auto c0 = Clock::now();
    std::vector<Result<AttachmentAnswer>> ans = evaluateEach(queries, contexts);
    stats_.attachment_seconds += std::chrono::duration<double>(Clock::now() - c0).count();
    stats_.attachment_calls += static_cast<long>(queries.size());
    stats_.attachment_calls_ahead += static_cast<long>(queries.size()) - 1;
    for (size_t i = 0; i < batch.size(); ++i) batch[i]->deferred->answer = std::make_unique<Result<AttachmentAnswer>>(std::move(ans[i]));
  }
  auto child = finishStart(*d.parent, p, p.answer.get());
  d.deferred.reset();
  return child;
}

}  // namespace task
}  // namespace mptp
