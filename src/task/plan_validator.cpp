#include "mptp/task/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "mptp/pddl/printer.h"

namespace mptp {
namespace task {

using pddl::Action;
using pddl::AssignOp;
using pddl::AtomicFormula;
using pddl::Comparison;
using pddl::Condition;
using pddl::Effect;
using pddl::Expression;
using pddl::TimeSpec;

std::string ValidationReport::toString() const {
  std::ostringstream o;
  if (valid) {
    o << "valid plan";
    if (has_metric) o << "; metric " << metric;
    o << "; makespan " << makespan;
  } else {
    o << "invalid plan: " << reason;
  }
  return o.str();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  return buf;
}
std::string fmtValue(double v) {
  if (std::isnan(v)) return "undefined";
  return pddl::printNumber(v);
}

using Binding = std::map<std::string, std::string>;

/// The validator's own state: ground atoms and numeric values by name.
struct State {
  std::set<std::string> facts;
  std::map<std::string, double> values;
};

/// Indirect values visible while evaluating one step's effects.
using Overlay = std::map<std::string, double>;

struct Instance {
  const Action* schema = nullptr;
  Binding binding;
  double start = 0, end = 0, duration = 0;
  int start_group = -1, end_group = -1;
  Overlay indirect;  // values from the attachment for this step
};

enum class EventKind { kStart, kEnd, kInstant };

struct Event {
  double time = 0;
  int step = 0;
  EventKind kind = EventKind::kStart;
};

/// What one event reads and writes (ground names), for the mutex check.
struct Footprint {
  std::set<std::string> reads_facts, adds, dels;
  std::set<std::string> reads_vars;
  std::map<std::string, AssignOp> writes_vars;
};

class Validator {
 public:
  Validator(const pddl::Domain& d, const pddl::Problem& p, const ValidatorOptions& o)
      : d_(d), p_(p), opt_(o) {
    if (o.attachment) {
      indirect_ = o.attachment->indirectFunctions();
      trigger_ = o.attachment->triggerFunctions();
    }
    for (const auto& c : d.constants) objects_[c.name] = c.types;
    for (const auto& ob : p.objects) objects_[ob.name] = ob.types;
  }

  Result<ValidationReport> run(const pddl::Plan& plan);

 private:
  const pddl::Domain& d_;
  const pddl::Problem& p_;
  const ValidatorOptions& opt_;
  std::set<std::string> indirect_, trigger_;
  std::map<std::string, std::vector<std::string>> objects_;
  std::vector<Instance> inst_;
  const pddl::Plan* plan_ = nullptr;

  std::string stepName(int i) const {
    const auto& s = plan_->steps[static_cast<std::size_t>(i)];
    return "step " + std::to_string(i + 1) + " (" + s.loc.toString() + ": " + s.toString() + ")";
  }

  std::string ground(const AtomicFormula& a, const Binding& b) const {
    std::string s = "(" + a.name;
    for (const auto& t : a.args) {
      s += " ";
      if (t.variable) {
        auto it = b.find(t.name);
        s += it == b.end() ? t.name : it->second;
      } else {
        s += t.name;
      }
    }
    return s + ")";
  }

  double value(const State& s, const std::string& fn_name, const std::string& key, const Overlay* ov) const {
    if (indirect_.count(fn_name)) {
      if (ov) {
        auto it = ov->find(fn_name);
        if (it != ov->end()) return it->second;
      }
      auto it = s.values.find(key);
      return it == s.values.end() ? 0.0 : it->second;
    }
    auto it = s.values.find(key);
    if (it != s.values.end()) return it->second;
    if (trigger_.count(fn_name)) return 0.0;
    return kNaN;
  }

  double eval(const Expression& e, const Binding& b, const State& s, double duration,
              const Overlay* ov, std::string* undefined) const {
    switch (e.kind) {
      case Expression::Kind::kNumber: return e.number;
      case Expression::Kind::kDuration: return duration;
      case Expression::Kind::kTotalTime: return duration;  // the caller passes the makespan
      case Expression::Kind::kFunction: {
        const std::string k = ground(e.function, b);
        const double v = value(s, e.function.name, k, ov);
        if (std::isnan(v) && undefined && undefined->empty()) *undefined = k;
        return v;
      }
      case Expression::Kind::kNegate: return -eval(e.operands[0], b, s, duration, ov, undefined);
      default: break;
    }
    const double l = eval(e.operands[0], b, s, duration, ov, undefined);
    const double r = eval(e.operands[1], b, s, duration, ov, undefined);
    switch (e.kind) {
      case Expression::Kind::kAdd: return l + r;
      case Expression::Kind::kSub: return l - r;
      case Expression::Kind::kMul: return l * r;
      case Expression::Kind::kDiv: return r == 0.0 ? kNaN : l / r;
      default: return kNaN;
    }
  }

  static bool cmp(double l, Comparison c, double r) {
    if (std::isnan(l) || std::isnan(r)) return false;
    switch (c) {
      case Comparison::kLess: return l < r;
      case Comparison::kLessEqual: return l <= r;
      case Comparison::kEqual: return l == r;
      case Comparison::kGreaterEqual: return l >= r;
      case Comparison::kGreater: return l > r;
    }
    return false;
  }

  // Evaluates a condition; on failure `why` names the failing literal.
  bool holds(const Condition& c, const Binding& b, const State& s, bool negated, std::string* why) const {
    switch (c.kind) {
      case Condition::Kind::kAnd:
        for (const auto& ch : c.children) if (!holds(ch, b, s, negated, why)) return false;
        return true;
      case Condition::Kind::kNot:
        return holds(c.children[0], b, s, !negated, why);
      case Condition::Kind::kAtom: {
        const std::string g = ground(c.atom, b);
        const bool v = s.facts.count(g) > 0;
        if (v == negated) {
          *why = negated ? "(not " + g + ") does not hold: " + g + " is true" : g + " does not hold";
          return false;
        }
        return true;
      }
      case Condition::Kind::kEquality: {
        auto name = [&](const pddl::Term& t) {
          if (!t.variable) return t.name;
          auto it = b.find(t.name);
          return it == b.end() ? t.name : it->second;
        };
        const std::string a0 = name(c.atom.args[0]), a1 = name(c.atom.args[1]);
        if ((a0 == a1) == negated) {
          *why = std::string(negated ? "(not (= " : "(= ") + a0 + " " + a1 + (negated ? "))" : ")") + " does not hold";
          return false;
        }
        return true;
      }
      case Condition::Kind::kCompare: {
        std::string undefined;
        const double l = eval(c.lhs, b, s, 0, nullptr, &undefined);
        const double r = eval(c.rhs, b, s, 0, nullptr, &undefined);
        const bool defined = !std::isnan(l) && !std::isnan(r);
        bool v = cmp(l, c.comparison, r);
        if (negated && defined) v = !v;
        if (!v) {
          std::string text = std::string("(") + pddl::comparisonSymbol(c.comparison) + " " +
                             groundExpr(c.lhs, b) + " " + groundExpr(c.rhs, b) + ")";
          if (negated) text = "(not " + text + ")";
          *why = text + " does not hold (" + fmtValue(l) + " " + pddl::comparisonSymbol(c.comparison) + " " +
                 fmtValue(r) + ")" + (undefined.empty() ? "" : "; " + undefined + " is undefined");
          return false;
        }
        return true;
      }
    }
    return false;
  }

  std::string groundExpr(const Expression& e, const Binding& b) const {
    switch (e.kind) {
      case Expression::Kind::kNumber: return pddl::printNumber(e.number);
      case Expression::Kind::kDuration: return "?duration";
      case Expression::Kind::kTotalTime: return "(total-time)";
      case Expression::Kind::kFunction: return ground(e.function, b);
      case Expression::Kind::kNegate: return "(- " + groundExpr(e.operands[0], b) + ")";
      default: break;
    }
    const char* op = e.kind == Expression::Kind::kAdd ? "+" : e.kind == Expression::Kind::kSub ? "-"
                     : e.kind == Expression::Kind::kMul ? "*" : "/";
    return std::string("(") + op + " " + groundExpr(e.operands[0], b) + " " + groundExpr(e.operands[1], b) + ")";
  }

  void collectReads(const Condition& c, const Binding& b, Footprint* f) const {
    if (c.kind == Condition::Kind::kAtom) f->reads_facts.insert(ground(c.atom, b));
    if (c.kind == Condition::Kind::kCompare) {
      collectReads(c.lhs, b, f);
      collectReads(c.rhs, b, f);
    }
    for (const auto& ch : c.children) collectReads(ch, b, f);
  }
  void collectReads(const Expression& e, const Binding& b, Footprint* f) const {
    if (e.kind == Expression::Kind::kFunction && !indirect_.count(e.function.name)) {
      f->reads_vars.insert(ground(e.function, b));
    }
    for (const auto& o : e.operands) collectReads(o, b, f);
  }

  TimeSpec condTime(EventKind k) const {
    return k == EventKind::kStart ? TimeSpec::kAtStart : k == EventKind::kEnd ? TimeSpec::kAtEnd : TimeSpec::kNone;
  }
  TimeSpec effTime(EventKind k) const {
    return k == EventKind::kEnd ? TimeSpec::kAtEnd : k == EventKind::kStart ? TimeSpec::kAtStart : TimeSpec::kNone;
  }

  Footprint footprint(const Event& ev) const {
    const Instance& in = inst_[static_cast<std::size_t>(ev.step)];
    Footprint f;
    for (const auto& tc : in.schema->conditions) {
      if (tc.time == condTime(ev.kind)) collectReads(tc.condition, in.binding, &f);
    }
    if (ev.kind == EventKind::kStart) {
      for (const auto& dc : in.schema->duration) collectReads(dc.value, in.binding, &f);
    }
    for (const auto& e : in.schema->effects) {
      if (e.time != effTime(ev.kind)) continue;
      const std::string g = ground(e.atom, in.binding);
      if (e.kind == Effect::Kind::kAdd) f.adds.insert(g);
      else if (e.kind == Effect::Kind::kDelete) f.dels.insert(g);
      else {
        collectReads(e.value, in.binding, &f);
        auto it = f.writes_vars.find(g);
        if (it == f.writes_vars.end()) f.writes_vars[g] = e.op;
        else if (it->second != e.op) it->second = AssignOp::kAssign;  // mixed: not commutative
      }
    }
    return f;
  }

  static bool additive(AssignOp op) { return op == AssignOp::kIncrease || op == AssignOp::kDecrease; }

  // Returns a description of the conflict between two simultaneous events, or "".
  static std::string conflict(const Footprint& a, const Footprint& b) {
    for (const auto& f : a.adds) if (b.dels.count(f)) return "one adds and the other deletes " + f;
    for (const auto& f : a.dels) if (b.adds.count(f)) return "one deletes and the other adds " + f;
    for (const auto& f : a.adds) if (b.reads_facts.count(f)) return "one adds " + f + ", which the other reads";
    for (const auto& f : a.dels) if (b.reads_facts.count(f)) return "one deletes " + f + ", which the other reads";
    for (const auto& f : b.adds) if (a.reads_facts.count(f)) return "one reads " + f + ", which the other adds";
    for (const auto& f : b.dels) if (a.reads_facts.count(f)) return "one reads " + f + ", which the other deletes";
    for (const auto& kv : a.writes_vars) {
      if (b.reads_vars.count(kv.first)) return "one changes " + kv.first + ", which the other reads";
      auto it = b.writes_vars.find(kv.first);
      if (it != b.writes_vars.end() && !(additive(kv.second) && additive(it->second))) {
        return "both change " + kv.first + " non-commutatively";
      }
    }
    for (const auto& kv : b.writes_vars) {
      if (a.reads_vars.count(kv.first)) return "one reads " + kv.first + ", which the other changes";
    }
    return "";
  }

  // Accumulated effects of one happening, all evaluated in the state before it.
  struct Delta {
    std::set<std::string> adds, dels;
    std::map<std::string, double> additive;  // summed increments
    std::map<std::string, double> assigned;  // assign / scale results
  };

  // Evaluates the effects of `ev` in `s` into `delta`; returns "" or an error reason.
  std::string effects(const Event& ev, const State& s, Delta* delta) const {
    const Instance& in = inst_[static_cast<std::size_t>(ev.step)];
    for (const auto& e : in.schema->effects) {
      if (e.time != effTime(ev.kind)) continue;
      const std::string g = ground(e.atom, in.binding);
      if (e.kind == Effect::Kind::kAdd) { delta->adds.insert(g); continue; }
      if (e.kind == Effect::Kind::kDelete) { delta->dels.insert(g); continue; }
      std::string undefined;
      const double v = eval(e.value, in.binding, s, in.duration, &in.indirect, &undefined);
      const double cur = value(s, e.atom.name, g, nullptr);
      const std::string text = std::string("(") + pddl::assignOpName(e.op) + " " + g + " " +
                               groundExpr(e.value, in.binding) + ")";
      if (std::isnan(v)) {
        return "effect " + text + " reads an undefined value" + (undefined.empty() ? "" : " (" + undefined + ")") +
               (indirect_.empty() && !undefined.empty() ? "; does this domain need --attachment?" : "");
      }
      if (e.op != AssignOp::kAssign && std::isnan(cur)) {
        return "effect " + text + " updates " + g + ", which is undefined" +
               (trigger_.empty() ? "; does this domain need --attachment?" : "");
      }
      switch (e.op) {
        case AssignOp::kAssign: delta->assigned[g] = v; break;
        case AssignOp::kIncrease: delta->additive[g] += v; break;
        case AssignOp::kDecrease: delta->additive[g] -= v; break;
        case AssignOp::kScaleUp: delta->assigned[g] = cur * v; break;
        case AssignOp::kScaleDown:
          if (v == 0.0) return "effect " + text + " divides by zero";
          delta->assigned[g] = cur / v;
          break;
      }
    }
    return "";
  }

  static void apply(const Delta& delta, State* s) {
    for (const auto& f : delta.dels) s->facts.erase(f);
    for (const auto& f : delta.adds) s->facts.insert(f);
    for (const auto& kv : delta.assigned) s->values[kv.first] = kv.second;
    for (const auto& kv : delta.additive) {
      auto it = s->values.find(kv.first);
      const double base = it == s->values.end() ? 0.0 : it->second;  // triggers default to 0
      s->values[kv.first] = base + kv.second;
    }
  }

  bool conditionsHold(const Instance& in, TimeSpec time, const State& s, std::string* why) const {
    for (const auto& tc : in.schema->conditions) {
      if (tc.time != time) continue;
      if (!holds(tc.condition, in.binding, s, false, why)) return false;
    }
    return true;
  }

  // Calls the attachment for a starting step; returns "" or an invalid-plan reason.
  Status callAttachment(int step, const State& s, GeometricContext* ctx, std::string* invalid);
};

Status Validator::callAttachment(int step, const State& s, GeometricContext* ctx, std::string* invalid) {
  Instance& in = inst_[static_cast<std::size_t>(step)];
  AttachmentQuery q;
  q.action = in.schema->name;
  for (const auto& prm : in.schema->parameters) q.args.push_back(in.binding.at(prm.name));
  bool reads_indirect = false;
  std::map<std::string, std::pair<TriggerAtom, double>> triggers;  // key -> atom, current value
  std::function<void(const Expression&)> scan = [&](const Expression& e) {
    if (e.kind == Expression::Kind::kFunction && indirect_.count(e.function.name)) reads_indirect = true;
    for (const auto& o : e.operands) scan(o);
  };
  std::map<std::string, double> trigger_after;
  std::vector<std::string> order;
  for (const auto& e : in.schema->effects) {
    if (e.kind != Effect::Kind::kNumeric) continue;
    scan(e.value);
    if (e.time != TimeSpec::kAtStart || !trigger_.count(e.atom.name)) continue;
    const std::string g = ground(e.atom, in.binding);
    if (!trigger_after.count(g)) {
      trigger_after[g] = value(s, e.atom.name, g, nullptr);
      order.push_back(g);
      TriggerAtom atom;
      atom.function = e.atom.name;
      for (const auto& t : e.atom.args) atom.args.push_back(t.variable ? in.binding.at(t.name) : t.name);
      triggers[g] = {atom, 0.0};
    }
    std::string undefined;
    const double v = eval(e.value, in.binding, s, in.duration, nullptr, &undefined);
    double& cur = trigger_after[g];
    switch (e.op) {
      case AssignOp::kAssign: cur = v; break;
      case AssignOp::kIncrease: cur += v; break;
      case AssignOp::kDecrease: cur -= v; break;
      case AssignOp::kScaleUp: cur *= v; break;
      case AssignOp::kScaleDown: cur = v == 0.0 ? kNaN : cur / v; break;
    }
  }
  if (order.empty() && !reads_indirect) return Status::ok();
  for (const auto& g : order) {
    TriggerAtom atom = triggers[g].first;
    atom.value = trigger_after[g];
    q.triggers.push_back(std::move(atom));
  }
  auto answer = opt_.attachment->evaluate(q, *ctx);
  if (!answer) {
    return Status(answer.status().code(), stepName(step) + ": attachment '" + opt_.attachment->name() +
                                              "': " + answer.status().message());
  }
  in.indirect = answer->values.byName();
  for (const auto& f : indirect_) {
    if (!in.indirect.count(f)) {
      return Status::internal(stepName(step) + ": attachment '" + opt_.attachment->name() +
                              "' returned no value for declared indirect function '" + f + "'");
    }
  }
  if (!answer->feasible) {
    *invalid = stepName(step) + ": attachment '" + opt_.attachment->name() + "' reports the motion infeasible" +
               (answer->reason.empty() ? "" : ": " + answer->reason);
  }
  *ctx = answer->successor;
  return Status::ok();
}

Result<ValidationReport> Validator::run(const pddl::Plan& plan) {
  plan_ = &plan;
  ValidationReport report;
  auto fail = [&](int step, const std::string& reason) {
    report.valid = false;
    report.failed_step = step;
    report.reason = reason;
    return report;
  };
  const double eps = opt_.epsilon;

  // Instantiate the steps.
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    const int si = static_cast<int>(i);
    Instance in;
    in.schema = d_.findAction(st.action);
    if (!in.schema) return fail(si, stepName(si) + ": unknown action '" + st.action + "'");
    if (st.args.size() != in.schema->parameters.size()) {
      return fail(si, stepName(si) + ": action '" + st.action + "' expects " +
                          std::to_string(in.schema->parameters.size()) + " argument(s), found " +
                          std::to_string(st.args.size()));
    }
    for (std::size_t k = 0; k < st.args.size(); ++k) {
      auto it = objects_.find(st.args[k]);
      if (it == objects_.end()) return fail(si, stepName(si) + ": unknown object '" + st.args[k] + "'");
      if (!d_.isCompatible(it->second, in.schema->parameters[k].types)) {
        return fail(si, stepName(si) + ": argument " + std::to_string(k + 1) + " '" + st.args[k] +
                            "' has the wrong type for parameter " + in.schema->parameters[k].name);
      }
      in.binding[in.schema->parameters[k].name] = st.args[k];
    }
    if (st.time < 0) return fail(si, stepName(si) + ": negative start time");
    in.start = st.time;
    if (in.schema->durative) {
      if (!st.has_duration) return fail(si, stepName(si) + ": durative action without a [duration]");
      if (!(st.duration >= eps)) {
        return fail(si, stepName(si) + ": duration " + fmt(st.duration) + " is shorter than epsilon " +
                            pddl::printNumber(eps));
      }
      in.duration = st.duration;
      in.end = st.time + st.duration;
    } else {
      if (st.has_duration) return fail(si, stepName(si) + ": classical action with a [duration]");
      in.end = st.time;
    }
    inst_.push_back(std::move(in));
  }

  // Events, sorted by time (then plan order), grouped into happenings.
  std::vector<Event> events;
  for (std::size_t i = 0; i < inst_.size(); ++i) {
    const int si = static_cast<int>(i);
    if (inst_[i].schema->durative) {
      events.push_back({inst_[i].start, si, EventKind::kStart});
      events.push_back({inst_[i].end, si, EventKind::kEnd});
    } else {
      events.push_back({inst_[i].start, si, EventKind::kInstant});
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.time != b.time) return a.time < b.time;
    return a.step < b.step;
  });
  std::vector<std::vector<Event>> groups;
  const double tol = eps * 1e-6;  // so that events exactly epsilon apart stay apart
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (groups.empty() || events[i].time - groups.back().back().time >= eps - tol) groups.emplace_back();
    groups.back().push_back(events[i]);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const auto& ev : groups[g]) {
      Instance& in = inst_[static_cast<std::size_t>(ev.step)];
      if (ev.kind != EventKind::kEnd) in.start_group = static_cast<int>(g);
      if (ev.kind != EventKind::kStart) in.end_group = static_cast<int>(g);
    }
  }

  // Initial state.
  State state;
  for (const auto& f : p_.init_facts) state.facts.insert(ground(f, {}));
  for (const auto& v : p_.init_values) state.values[ground(v.function, {})] = v.value;
  GeometricContext ctx = opt_.initial_context;

  report.steps.resize(inst_.size());
  for (std::size_t i = 0; i < inst_.size(); ++i) {
    report.steps[i].start = inst_[i].start;
    report.steps[i].end = inst_[i].end;
  }

  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& group = groups[g];
    const double t = group.front().time;
    // 1. No conflicting simultaneous events.
    if (group.size() > 1) {
      std::vector<Footprint> fps;
      for (const auto& ev : group) fps.push_back(footprint(ev));
      for (std::size_t a = 0; a < group.size(); ++a) {
        for (std::size_t b = a + 1; b < group.size(); ++b) {
          if (group[a].step == group[b].step) continue;
          const std::string c = conflict(fps[a], fps[b]);
          if (!c.empty()) {
            const int later = std::max(group[a].step, group[b].step);
            const int other = std::min(group[a].step, group[b].step);
            return fail(later, stepName(later) + " and step " + std::to_string(other + 1) +
                                   " are mutex at time " + fmt(t) + " (within epsilon " +
                                   pddl::printNumber(eps) + "): " + c);
          }
        }
      }
    }
    // 2. Conditions and duration constraints, in the state before the happening.
    for (const auto& ev : group) {
      const Instance& in = inst_[static_cast<std::size_t>(ev.step)];
      std::string why;
      const TimeSpec ct = condTime(ev.kind);
      if (!conditionsHold(in, ct, state, &why)) {
        const std::string which = ev.kind == EventKind::kStart ? "at start condition"
                                  : ev.kind == EventKind::kEnd ? "at end condition"
                                                               : "precondition";
        return fail(ev.step, stepName(ev.step) + ": " + which + " fails at time " +
                                 fmt(ev.kind == EventKind::kEnd ? in.end : in.start) + ": " + why);
      }
      if (ev.kind == EventKind::kStart) {
        for (const auto& dc : in.schema->duration) {
          std::string undefined;
          const double v = eval(dc.value, in.binding, state, 0, nullptr, &undefined);
          bool ok = !std::isnan(v);
          if (ok && dc.comparison == Comparison::kEqual) ok = std::fabs(in.duration - v) <= opt_.duration_tolerance;
          if (ok && dc.comparison == Comparison::kLessEqual) ok = in.duration <= v + opt_.duration_tolerance;
          if (ok && dc.comparison == Comparison::kGreaterEqual) ok = in.duration >= v - opt_.duration_tolerance;
          if (!ok) {
            return fail(ev.step, stepName(ev.step) + ": duration " + fmt(in.duration) + " violates (" +
                                     pddl::comparisonSymbol(dc.comparison) + " ?duration " +
                                     groundExpr(dc.value, in.binding) + ") = " + fmtValue(v));
          }
        }
      }
    }
    // 3. Attachments for starting steps, in plan order.
    for (const auto& ev : group) {
      if (ev.kind == EventKind::kEnd || !opt_.attachment) continue;
      std::string invalid;
      Status s = callAttachment(ev.step, state, &ctx, &invalid);
      if (!s) return s;
      auto& rec = report.steps[static_cast<std::size_t>(ev.step)];
      rec.indirect_values = inst_[static_cast<std::size_t>(ev.step)].indirect;
      rec.attachment_called = !rec.indirect_values.empty();
      if (!invalid.empty()) return fail(ev.step, invalid);
    }
    // 4. Effects, all evaluated in the state before the happening.
    Delta delta;
    for (const auto& ev : group) {
      const std::string err = effects(ev, state, &delta);
      if (!err.empty()) return fail(ev.step, stepName(ev.step) + ": " + err);
    }
    apply(delta, &state);
    // 5. Invariants of every step whose interval spans this state.
    for (std::size_t i = 0; i < inst_.size(); ++i) {
      const Instance& in = inst_[i];
      if (!in.schema->durative) continue;
      if (in.start_group <= static_cast<int>(g) && static_cast<int>(g) < in.end_group) {
        std::string why;
        if (!conditionsHold(in, TimeSpec::kOverAll, state, &why)) {
          std::string culprits;
          for (const auto& ev : group) {
            if (static_cast<std::size_t>(ev.step) == i) continue;
            culprits += (culprits.empty() ? "" : ", ") + std::to_string(ev.step + 1);
          }
          return fail(static_cast<int>(i), stepName(static_cast<int>(i)) + ": over all condition is violated at time " +
                                               fmt(t) + ": " + why +
                                               (culprits.empty() ? "" : " (after step(s) " + culprits + ")"));
        }
      }
    }
  }

  // Goal and metric.
  double makespan = 0;
  for (const auto& in : inst_) makespan = std::max(makespan, in.end);
  report.makespan = makespan;
  if (p_.has_goal) {
    std::string why;
    if (!holds(p_.goal, {}, state, false, &why)) return fail(-1, "goal not satisfied at the end of the plan: " + why);
  }
  if (p_.metric.present) {
    std::string undefined;
    report.metric = eval(p_.metric.expression, {}, state, makespan, nullptr, &undefined);
    report.has_metric = !std::isnan(report.metric);
  }
  report.valid = true;
  return report;
}

}  // namespace

Result<ValidationReport> validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                                      const pddl::Plan& plan, const ValidatorOptions& options) {
  Validator v(domain, problem, options);
  return v.run(plan);
}

}  // namespace task
}  // namespace mptp
