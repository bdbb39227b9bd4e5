// A brute-force temporal planner for tests: the optimum of a small PDDL 2.1
// task found without the planner's search.
//
// It enumerates total orders of start and end happenings by depth-first
// search: a start when its at-start condition holds, an end when its at-end
// and over-all conditions hold, with every running action's over-all
// condition checked in each state between (it keeps its own fact set and
// numeric values over the ground task). No state is ever merged with another
// or pruned by a heuristic. Each order is scheduled with the STN (happening
// k+1 no earlier than happening k, and at least epsilon after every earlier
// happening it interferes with — PDDL 2.1's mutex: one's effects touch the
// other's conditions or effects, or one writes a variable the other reads
// or writes —, each end exactly a duration after its start) and pruned when
// that STN is inconsistent or when its cost or makespan so far cannot beat
// the best complete plan. A complete order is written as a plan and must pass
// the independent plan validator, whose metric or makespan is the value
// compared.
//
// Every PDDL 2.1 plan with epsilon between interfering happenings orders its
// happenings this way, so the value found is the optimum over such plans,
// for costs and for the makespan.
#ifndef MPTP_TEST_UNIT_BRUTE_FORCE_H
#define MPTP_TEST_UNIT_BRUTE_FORCE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "mptp/pddl/ast.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/stn.h"

namespace mptp {
namespace bruteforce {

enum class BruteObjective { kMetric, kMakespan };

struct BruteForceResult {
  bool found = false;
  double value = std::numeric_limits<double>::infinity();  ///< the validator's metric or makespan
  std::string plan;                                         ///< the best plan's text
  long orders = 0;                                          ///< complete orders validated
  long nodes = 0;                                           ///< prefixes visited
  bool complete = true;  ///< false: stopped at the node limit, `value` proves nothing
};

class BruteForce {
 public:
  BruteForce(const pddl::Domain& domain, const pddl::Problem& problem, const pddl::GroundTask& task,
             BruteObjective objective, int max_happenings, long max_nodes, double epsilon = 0.01)
      : domain_(domain), problem_(problem), task_(task), objective_(objective), max_(max_happenings),
        max_nodes_(max_nodes), eps_(epsilon) {}

  /// @brief The best value over all orders of at most max_happenings.
  BruteForceResult solve() {
    reset();
    dfs();
    return result_;
  }

  /// @brief Whether some order of at most max_happenings has a value below
  ///        `bound`: the best such, or found = false.
  BruteForceResult solveBelow(double bound) {
    reset();
    result_.value = bound;
    dfs();
    if (!result_.found) result_.value = std::numeric_limits<double>::infinity();
    return result_;
  }

  /// @brief The same when every metric increase is a whole number: iterative
  ///        deepening on the metric, 0, 1, ..., `limit` (kMetric only); the
  ///        first bound with a valid order gives the optimum.
  BruteForceResult solveIntegerMetric(int limit) {
    long orders = 0, nodes = 0;
    for (int c = 0; c <= limit; ++c) {
      reset();
      result_.value = c + 0.5;
      dfs();
      orders += result_.orders;
      nodes += result_.nodes;
      if (result_.found || !result_.complete) break;
    }
    if (!result_.found) result_.value = std::numeric_limits<double>::infinity();
    result_.orders = orders;
    result_.nodes = nodes;
    return result_;
  }

 private:
  struct Happening {
    int action;
    bool end;
    int start_index;  // for an end: the index of its start in seq_
    double duration;
  };
  struct Active {
    int action;
    int start_index;
    double duration;
  };

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const pddl::GroundTask& task_;
  BruteObjective objective_;
  int max_;
  long max_nodes_;
  double eps_;
  std::vector<char> facts_;
  std::vector<double> vars_;
  std::vector<Active> running_;
  std::vector<Happening> seq_;
  std::vector<double> times_;                 // earliest schedule of seq_
  std::vector<std::vector<double>> saved_;    // per happening: times_ before a reschedule, or empty
  std::vector<std::pair<std::vector<char>, std::vector<double>>> path_;  // states of this order with nothing running
  std::vector<char> metric_vars_;             // variables the metric reads
  std::vector<char> read_any_;                // variables some condition, duration, effect or the goal reads
  struct Footprint {
    std::vector<int> need, change, reads, writes;
  };
  std::vector<Footprint> fp_start_, fp_end_;  // per action: what its start and end need and change
  BruteForceResult result_;

  void reset() {
    facts_.assign(task_.facts.size(), 0);
    for (int f : task_.initial_facts) facts_[static_cast<size_t>(f)] = 1;
    vars_ = task_.initial_values;
    for (double& v : vars_)
      if (std::isnan(v)) v = 0.0;
    running_.clear();
    seq_.clear();
    times_.clear();
    saved_.clear();
    path_.clear();
    metric_vars_.assign(vars_.size(), 0);
    if (task_.metric.present)
      for (int v : task_.metric.expression.variables()) metric_vars_[static_cast<size_t>(v)] = 1;
    // ... that nothing else reads.
    auto unmark = [&](const pddl::NumericExpr& e) {
      for (int v : e.variables()) metric_vars_[static_cast<size_t>(v)] = 0;
    };
    auto unmarkCondition = [&](const pddl::GroundCondition& c) {
      for (const auto& nc : c.numeric) {
        unmark(nc.lhs);
        unmark(nc.rhs);
      }
    };
    unmarkCondition(task_.goal);
    for (const auto& ga : task_.actions) {
      for (const auto* c : {&ga.at_start, &ga.over_all, &ga.at_end}) unmarkCondition(*c);
      for (const auto& d : ga.duration) unmark(d.value);
      for (const auto* e : {&ga.start_effects, &ga.end_effects})
        for (const auto& ne : e->numeric) unmark(ne.value);
    }
    result_ = BruteForceResult();
    read_any_.assign(vars_.size(), 0);
    for (size_t v = 0; v < vars_.size(); ++v) read_any_[v] = computeReadAnywhere(static_cast<int>(v)) ? 1 : 0;
    fp_start_.clear();
    fp_end_.clear();
    for (size_t a = 0; a < task_.actions.size(); ++a) {
      fp_start_.push_back(makeFootprint({static_cast<int>(a), false, -1, 0.0}));
      fp_end_.push_back(makeFootprint({static_cast<int>(a), true, -1, 0.0}));
    }
  }

  bool holds(const pddl::GroundCondition& c, const std::vector<double>& vars, double duration) const {
    for (int f : c.positive)
      if (!facts_[static_cast<size_t>(f)]) return false;
    for (int f : c.negative)
      if (facts_[static_cast<size_t>(f)]) return false;
    for (const auto& nc : c.numeric) {
      const double l = nc.lhs.evaluate(vars, duration), r = nc.rhs.evaluate(vars, duration);
      if (!std::isfinite(l) || !std::isfinite(r) || !pddl::compare(l, nc.comparison, r)) return false;
    }
    return true;
  }

  static void applyNumeric(const pddl::GroundEffects& e, double duration, std::vector<double>* vars) {
    const std::vector<double> before = *vars;
    for (const auto& ne : e.numeric) {
      const double v = ne.value.evaluate(before, duration);
      double& x = (*vars)[static_cast<size_t>(ne.var)];
      switch (ne.op) {
        case pddl::AssignOp::kAssign: x = v; break;
        case pddl::AssignOp::kIncrease: x += v; break;
        case pddl::AssignOp::kDecrease: x -= v; break;
        case pddl::AssignOp::kScaleUp: x *= v; break;
        case pddl::AssignOp::kScaleDown: x /= v; break;
      }
    }
  }

  void apply(const pddl::GroundEffects& e, double duration) {
    for (int f : e.del) facts_[static_cast<size_t>(f)] = 0;
    for (int f : e.add) facts_[static_cast<size_t>(f)] = 1;
    applyNumeric(e, duration, &vars_);
  }

  bool invariantsHold() const {
    for (const auto& r : running_)
      if (!holds(task_.actions[static_cast<size_t>(r.action)].over_all, vars_, r.duration)) return false;
    return true;
  }

  // What a happening needs and changes (facts; variables read and written).
  const Footprint& footprint(const Happening& h) const {
    return (h.end ? fp_end_ : fp_start_)[static_cast<size_t>(h.action)];
  }
  Footprint makeFootprint(const Happening& h) const {
    const pddl::GroundAction& ga = task_.actions[static_cast<size_t>(h.action)];
    const pddl::GroundEffects& e = h.end ? ga.end_effects : ga.start_effects;
    Footprint f;
    // The over-all condition counts at both ends, as POPF orders it.
    for (const pddl::GroundCondition* c : {h.end ? &ga.at_end : &ga.at_start, &ga.over_all}) {
      f.need.insert(f.need.end(), c->positive.begin(), c->positive.end());
      f.need.insert(f.need.end(), c->negative.begin(), c->negative.end());
      for (const auto& nc : c->numeric)
        for (const pddl::NumericExpr* x : {&nc.lhs, &nc.rhs})
          for (int v : x->variables()) f.reads.push_back(v);
    }
    f.change = e.add;
    f.change.insert(f.change.end(), e.del.begin(), e.del.end());
    for (const auto& ne : e.numeric) {
      // Increases of a variable nothing reads (a cost accumulator) commute.
      const bool commuting = (ne.op == pddl::AssignOp::kIncrease || ne.op == pddl::AssignOp::kDecrease) &&
                             !readAnywhere(ne.var);
      if (!commuting) f.writes.push_back(ne.var);
      for (int v : ne.value.variables()) f.reads.push_back(v);
    }
    for (const auto& d : ga.duration)
      for (int v : d.value.variables()) f.reads.push_back(v);
    return f;
  }
  bool readAnywhere(int v) const { return read_any_[static_cast<size_t>(v)] != 0; }
  // Whether any condition, duration, effect value or the goal reads v.
  bool computeReadAnywhere(int v) const {
    auto in = [&](const pddl::NumericExpr& x) {
      const auto vs = x.variables();
      return std::find(vs.begin(), vs.end(), v) != vs.end();
    };
    auto cond = [&](const pddl::GroundCondition& c) {
      for (const auto& nc : c.numeric)
        if (in(nc.lhs) || in(nc.rhs)) return true;
      return false;
    };
    if (cond(task_.goal)) return true;
    for (const auto& ga : task_.actions) {
      if (cond(ga.at_start) || cond(ga.over_all) || cond(ga.at_end)) return true;
      for (const auto& d : ga.duration)
        if (in(d.value)) return true;
      for (const auto* e : {&ga.start_effects, &ga.end_effects})
        for (const auto& ne : e->numeric)
          if (in(ne.value)) return true;
    }
    return false;
  }
  static bool meets(const std::vector<int>& a, const std::vector<int>& b) {
    for (int x : a)
      if (std::find(b.begin(), b.end(), x) != b.end()) return true;
    return false;
  }
  bool interfere(const Happening& a, const Happening& b) const {
    const Footprint& fa = footprint(a);
    const Footprint& fb = footprint(b);
    return meets(fa.change, fb.need) || meets(fa.change, fb.change) || meets(fb.change, fa.need) ||
           meets(fa.writes, fb.reads) || meets(fa.writes, fb.writes) || meets(fb.writes, fa.reads);
  }

  // The earliest schedule of seq_ (times of its happenings), or false if the
  // STN is inconsistent.
  bool schedule(std::vector<double>* times) const {
    const int n = static_cast<int>(seq_.size());
    std::vector<task::StnEdge> edges;
    for (int k = 1; k < n; ++k) edges.push_back(task::minDistance(k, k + 1, 0.0));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < j; ++i)
        if (interfere(seq_[static_cast<size_t>(i)], seq_[static_cast<size_t>(j)]))
          edges.push_back(task::minDistance(i + 1, j + 1, eps_));
    for (int k = 0; k < n; ++k)
      if (seq_[static_cast<size_t>(k)].end) {
        const int s = seq_[static_cast<size_t>(k)].start_index + 1;
        const double d = seq_[static_cast<size_t>(k)].duration;
        edges.push_back(task::minDistance(s, k + 1, d));
        edges.push_back(task::maxDistance(s, k + 1, d));
      }
    std::vector<double> earliest;
    if (!task::earliestSchedule(n + 1, edges, &earliest)) return false;
    times->assign(earliest.begin() + 1, earliest.end());
    return true;
  }

  double metricOf(const std::vector<double>& vars) const {
    if (!task_.metric.present) return 0.0;
    const double v = task_.metric.expression.evaluate(vars, 0.0, 0.0);
    return task_.metric.minimize ? v : -v;
  }

  // A lower bound on the value of every completion of the prefix (whose STN
  // is consistent). Requires metric increases >= 0.
  double bound() const {
    const std::vector<double>& t = times_;
    if (objective_ == BruteObjective::kMetric) {
      // What is paid so far, and what the running actions' ends will pay.
      double m = metricOf(vars_);
      for (const auto& r : running_) {
        std::vector<double> after = vars_;
        applyNumeric(task_.actions[static_cast<size_t>(r.action)].end_effects, r.duration, &after);
        m += std::max(0.0, metricOf(after) - metricOf(vars_));
      }
      return m;
    }
    double m = 0.0;
    for (double x : t) m = std::max(m, x);
    for (const auto& r : running_) m = std::max(m, t[static_cast<size_t>(r.start_index)] + r.duration);
    return m;
  }

  // Appends h to the order and its time to the earliest schedule: at least
  // epsilon after the previous happening, an end exactly its duration after
  // its start (the whole STN is rescheduled when that pushes the start).
  // False, with nothing appended, if the STN becomes inconsistent.
  bool push(const Happening& h) {
    double after = times_.empty() ? 0.0 : times_.back();
    for (size_t i = 0; i < seq_.size(); ++i)
      if (interfere(seq_[i], h)) after = std::max(after, times_[i] + eps_);
    seq_.push_back(h);
    saved_.push_back({});
    if (!h.end) {
      times_.push_back(after);
      return true;
    }
    const double due = times_[static_cast<size_t>(h.start_index)] + h.duration;
    if (due >= after - 1e-12) {
      times_.push_back(due);
      return true;
    }
    saved_.back() = times_;
    std::vector<double> t;
    if (!schedule(&t)) {
      seq_.pop_back();
      saved_.pop_back();
      return false;
    }
    times_ = t;
    return true;
  }

  void pop() {
    seq_.pop_back();
    if (!saved_.back().empty()) times_ = saved_.back();
    else times_.pop_back();
    saved_.pop_back();
  }

  void leaf() {
    const std::vector<double>& t = times_;
    std::string text;
    char buf[64];
    for (size_t k = 0; k < seq_.size(); ++k) {
      const Happening& h = seq_[k];
      if (h.end) continue;
      const pddl::GroundAction& ga = task_.actions[static_cast<size_t>(h.action)];
      std::snprintf(buf, sizeof(buf), "%.6f: ", t[k]);
      text += buf + ga.toString();
      if (ga.durative) {
        std::snprintf(buf, sizeof(buf), " [%.6f]", h.duration);
        text += buf;
      }
      text += "\n";
    }
    ++result_.orders;
    auto plan = pddl::parsePlan(text, "brute-force plan");
    if (!plan) return;
    task::ValidatorOptions vopt;
    vopt.epsilon = eps_ / 2;
    auto report = task::validatePlan(domain_, problem_, *plan, vopt);
    if (!report || !report->valid) return;
    const double v = objective_ == BruteObjective::kMetric ? report->metric : report->makespan;
    if (v < result_.value - 1e-9) {
      result_.found = true;
      result_.value = v;
      result_.plan = text;
    }
  }

  void dfs() {
    if (++result_.nodes > max_nodes_) {
      result_.complete = false;
      return;
    }
    if (bound() >= result_.value - 1e-9) return;
    if (running_.empty() && holds(task_.goal, vars_, 0.0)) {
      leaf();
      return;  // a longer plan through a goal state costs no less (increases are >= 0), nor ends sooner
    }
    if (static_cast<int>(seq_.size()) >= max_) return;
    // A return, with nothing running, to facts and values (other than the
    // metric's, or for the makespan other than those nothing reads) that
    // this order had before with nothing running: the loop between only adds
    // cost, and only adds ordering constraints (the happenings after it can
    // be no earlier with it than without it), and with nothing running the
    // past constrains the future only through those orderings, so the order
    // without the loop is as good.
    if (running_.empty()) {
      const std::pair<std::vector<char>, std::vector<double>> here{facts_, nonMetricValues()};
      if (std::find(path_.begin(), path_.end(), here) != path_.end()) return;
      path_.push_back(here);
    }
    expand();
    if (running_.empty()) path_.pop_back();
  }

  std::vector<double> nonMetricValues() const {
    std::vector<double> v = vars_;
    for (size_t i = 0; i < v.size(); ++i)
      if (objective_ == BruteObjective::kMetric ? metric_vars_[i] != 0 : read_any_[i] == 0) v[i] = 0.0;
    return v;
  }

  void expand() {
    // Ends of running actions.
    for (size_t i = 0; i < running_.size(); ++i) {
      const Active r = running_[i];
      const pddl::GroundAction& ga = task_.actions[static_cast<size_t>(r.action)];
      if (!holds(ga.at_end, vars_, r.duration) || !holds(ga.over_all, vars_, r.duration)) continue;
      const auto facts = facts_;
      const auto vars = vars_;
      running_.erase(running_.begin() + static_cast<long>(i));
      apply(ga.end_effects, r.duration);
      if (invariantsHold() && push({r.action, true, r.start_index, r.duration})) {
        dfs();
        pop();
      }
      facts_ = facts;
      vars_ = vars;
      running_.insert(running_.begin() + static_cast<long>(i), r);
    }
    // Starts (every happening still to come needs room for its end).
    if (static_cast<int>(seq_.size() + running_.size()) + 2 > max_) return;
    for (size_t a = 0; a < task_.actions.size(); ++a) {
      const pddl::GroundAction& ga = task_.actions[a];
      bool runs = false;  // no self-overlap, as the planner (whose status says where that matters)
      for (const auto& r : running_) runs |= r.action == static_cast<int>(a);
      if (runs || !holds(ga.at_start, vars_, 0.0)) continue;
      double duration = 0.0;
      bool fixed = true;
      for (const auto& d : ga.duration) {
        if (d.comparison != pddl::GroundComparison::kEqual) fixed = false;
        duration = d.value.evaluate(vars_, 0.0);
      }
      if (!ga.durative || !fixed || !std::isfinite(duration)) continue;  // fixed durations only
      const auto facts = facts_;
      const auto vars = vars_;
      apply(ga.start_effects, duration);
      Active r{static_cast<int>(a), static_cast<int>(seq_.size()), duration};
      running_.push_back(r);
      if (invariantsHold() && push({r.action, false, -1, duration})) {
        dfs();
        pop();
      }
      running_.pop_back();
      facts_ = facts;
      vars_ = vars;
    }
  }
};

}  // namespace bruteforce
}  // namespace mptp

#endif  // MPTP_TEST_UNIT_BRUTE_FORCE_H
