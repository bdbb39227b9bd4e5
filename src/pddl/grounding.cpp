#include "mptp/pddl/grounding.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <unordered_set>

namespace mptp {
namespace pddl {

// ---------------------------------------------------------------------------
// NumericExpr
// ---------------------------------------------------------------------------

namespace {

double evalNode(const std::vector<NumericExpr::Node>& nodes, int i, const std::vector<double>& vars,
                double duration, double total_time) {
  const NumericExpr::Node& n = nodes[static_cast<std::size_t>(i)];
  switch (n.op) {
    case NumericExpr::Op::kConst: return n.value;
    case NumericExpr::Op::kVar:
      return n.var >= 0 && static_cast<std::size_t>(n.var) < vars.size()
                 ? vars[static_cast<std::size_t>(n.var)]
                 : std::numeric_limits<double>::quiet_NaN();
    case NumericExpr::Op::kDuration: return duration;
    case NumericExpr::Op::kTotalTime: return total_time;
    case NumericExpr::Op::kNeg: return -evalNode(nodes, n.lhs, vars, duration, total_time);
    case NumericExpr::Op::kAdd:
      return evalNode(nodes, n.lhs, vars, duration, total_time) + evalNode(nodes, n.rhs, vars, duration, total_time);
    case NumericExpr::Op::kSub:
      return evalNode(nodes, n.lhs, vars, duration, total_time) - evalNode(nodes, n.rhs, vars, duration, total_time);
    case NumericExpr::Op::kMul:
      return evalNode(nodes, n.lhs, vars, duration, total_time) * evalNode(nodes, n.rhs, vars, duration, total_time);
    case NumericExpr::Op::kDiv: {
      const double d = evalNode(nodes, n.rhs, vars, duration, total_time);
      if (d == 0.0) return std::numeric_limits<double>::quiet_NaN();  // undefined, as in PDDL 2.1
      return evalNode(nodes, n.lhs, vars, duration, total_time) / d;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double NumericExpr::evaluate(const std::vector<double>& vars, double duration, double total_time) const {
  if (nodes.empty()) return std::numeric_limits<double>::quiet_NaN();
  return evalNode(nodes, 0, vars, duration, total_time);
}

bool NumericExpr::reads(int var) const {
  for (const auto& n : nodes) if (n.op == Op::kVar && n.var == var) return true;
  return false;
}

std::vector<int> NumericExpr::variables() const {
  std::vector<int> out;
  for (const auto& n : nodes) if (n.op == Op::kVar) out.push_back(n.var);
  return out;
}

NumericExpr NumericExpr::constant(double v) {
  NumericExpr e;
  Node n;
  n.op = Op::kConst;
  n.value = v;
  e.nodes.push_back(n);
  return e;
}

bool compare(double lhs, GroundComparison cmp, double rhs) {
  if (std::isnan(lhs) || std::isnan(rhs)) return false;  // undefined values satisfy nothing
  switch (cmp) {
    case GroundComparison::kLess: return lhs < rhs;
    case GroundComparison::kLessEqual: return lhs <= rhs;
    case GroundComparison::kEqual: return lhs == rhs;
    case GroundComparison::kNotEqual: return lhs != rhs;
    case GroundComparison::kGreaterEqual: return lhs >= rhs;
    case GroundComparison::kGreater: return lhs > rhs;
  }
  return false;
}

const char* groundComparisonSymbol(GroundComparison cmp) {
  switch (cmp) {
    case GroundComparison::kLess: return "<";
    case GroundComparison::kLessEqual: return "<=";
    case GroundComparison::kEqual: return "=";
    case GroundComparison::kNotEqual: return "!=";
    case GroundComparison::kGreaterEqual: return ">=";
    case GroundComparison::kGreater: return ">";
  }
  return "?";
}

std::string GroundAction::toString() const {
  std::string s = "(" + name;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::string NumericVariable::toString() const {
  std::string s = "(" + function;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

int GroundTask::findFact(const std::string& name) const {
  auto it = fact_index.find(name);
  return it == fact_index.end() ? -1 : it->second;
}
int GroundTask::findVariable(const std::string& name) const {
  auto it = var_index.find(name);
  return it == var_index.end() ? -1 : it->second;
}
int GroundTask::findAction(const std::string& name) const {
  auto it = action_index.find(name);
  return it == action_index.end() ? -1 : it->second;
}

std::string describeCounts(const GroundTask& task) {
  std::ostringstream o;
  o << "facts " << task.stats.facts << ", numeric variables " << task.stats.variables
    << ", actions " << task.stats.actions << " (candidates " << task.stats.candidate_actions
    << ", pruned static " << task.stats.static_pruned << ", pruned unreachable "
    << task.stats.unreachable_pruned << ")";
  return o.str();
}

// ---------------------------------------------------------------------------
// Grounder
// ---------------------------------------------------------------------------

namespace {

GroundComparison toGround(Comparison c, bool negated) {
  switch (c) {
    case Comparison::kLess: return negated ? GroundComparison::kGreaterEqual : GroundComparison::kLess;
    case Comparison::kLessEqual: return negated ? GroundComparison::kGreater : GroundComparison::kLessEqual;
    case Comparison::kEqual: return negated ? GroundComparison::kNotEqual : GroundComparison::kEqual;
    case Comparison::kGreaterEqual: return negated ? GroundComparison::kLess : GroundComparison::kGreaterEqual;
    case Comparison::kGreater: return negated ? GroundComparison::kLessEqual : GroundComparison::kGreater;
  }
  return GroundComparison::kEqual;
}

/// A condition literal of a schema, flattened from the condition tree.
struct Literal {
  enum class Kind { kAtom, kEquality, kCompare };
  Kind kind = Kind::kAtom;
  TimeSpec time = TimeSpec::kNone;
  bool negated = false;
  bool is_static = false;
  int depth = 0;  // number of leading parameters that must be bound to evaluate it
  const Condition* cond = nullptr;
};

/// Ground action before fact ids are final: facts are temporary ids.
struct Candidate {
  GroundAction action;
  // Temporary fact ids for conditions/effects (mapped to final ids later).
  std::vector<int> pre_start, pre_over, pre_end;  // positive
  std::vector<int> neg_start, neg_over, neg_end;
  std::vector<int> add_start, add_end, del_start, del_end;
  bool started = false, complete = false;
};

/// The heap a candidate takes, roughly: its own size, its id vectors, its
/// argument names and its ground conditions and effects (GroundingOptions::
/// memory_limit_mb compares the sum with the limit).
double approxBytes(const Candidate& c) {
  std::size_t ids = c.pre_start.size() + c.pre_over.size() + c.pre_end.size() + c.neg_start.size() +
                    c.neg_over.size() + c.neg_end.size() + c.add_start.size() + c.add_end.size() +
                    c.del_start.size() + c.del_end.size();
  std::size_t bytes = sizeof(Candidate) + ids * sizeof(int) + c.action.name.capacity();
  for (const auto& arg : c.action.args) bytes += sizeof(std::string) + arg.capacity();
  bytes += c.action.duration.size() * sizeof(GroundDurationConstraint);
  return static_cast<double>(bytes);
}

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const GroundingOptions& o) : d_(d), p_(p), opt_(o) {}

  Result<GroundTask> run();

 private:
  const Domain& d_;
  const Problem& p_;
  const GroundingOptions& opt_;

  std::vector<std::string> objects_;
  std::vector<std::vector<std::string>> object_types_;
  std::set<std::string> fluent_predicates_, fluent_functions_;
  std::unordered_set<std::string> init_facts_;           // "(p a b)"
  std::unordered_map<std::string, double> init_values_;  // "(f a)" -> v

  // Temporary fact interning.
  std::unordered_map<std::string, int> tmp_fact_index_;
  std::vector<std::string> tmp_facts_;
  // Variables (compacted at the end).
  std::unordered_map<std::string, int> var_index_;
  std::vector<NumericVariable> vars_;

  bool isIndirect(const std::string& f) const { return opt_.indirect_functions.count(f) > 0; }
  bool isTrigger(const std::string& f) const { return opt_.trigger_functions.count(f) > 0; }
  bool isStaticFunction(const std::string& f) const {
    return !fluent_functions_.count(f) && !isIndirect(f) && !isTrigger(f);
  }

  // Functions that can never have a value: no init entry defines any
  // instance, no effect changes them, no attachment declares them.
  std::set<std::string> undefined_functions_;

  // The first read of an undefined function in `e` (or nullptr).
  const Expression* undefinedRead(const Expression& e) const {
    if (e.kind == Expression::Kind::kFunction && undefined_functions_.count(e.function.name)) return &e;
    for (const auto& o : e.operands) {
      if (const Expression* r = undefinedRead(o)) return r;
    }
    return nullptr;
  }
  const Expression* undefinedRead(const Condition& c) const {
    if (c.kind == Condition::Kind::kCompare) {
      if (const Expression* r = undefinedRead(c.lhs)) return r;
      if (const Expression* r = undefinedRead(c.rhs)) return r;
    }
    for (const auto& ch : c.children) {
      if (const Expression* r = undefinedRead(ch)) return r;
    }
    return nullptr;
  }
  // The first read of an undefined function by a schema: in its conditions,
  // numeric effects, then duration constraints.
  const Expression* undefinedRead(const Action& a) const {
    for (const auto& tc : a.conditions) {
      if (const Expression* r = undefinedRead(tc.condition)) return r;
    }
    for (const auto& e : a.effects) {
      if (e.kind != Effect::Kind::kNumeric) continue;
      if (const Expression* r = undefinedRead(e.value)) return r;
    }
    for (const auto& dc : a.duration) {
      if (const Expression* r = undefinedRead(dc.value)) return r;
    }
    return nullptr;
  }
  static Status undefinedFunctionError(const Expression& read) {
    return Status::inputError(read.loc.toString() + ": function '" + read.function.name +
                              "' has no initial value in the problem, no effect changes it and no "
                              "semantic attachment declares it (is an attachment missing?)");
  }

  int tmpFact(const std::string& name) {
    auto it = tmp_fact_index_.find(name);
    if (it != tmp_fact_index_.end()) return it->second;
    const int id = static_cast<int>(tmp_facts_.size());
    tmp_facts_.push_back(name);
    tmp_fact_index_.emplace(name, id);
    return id;
  }

  int variable(const std::string& key, const AtomicFormula& head, const std::vector<std::string>& args) {
    auto it = var_index_.find(key);
    if (it != var_index_.end()) return it->second;
    NumericVariable v;
    v.function = head.name;
    v.args = args;
    v.role = isIndirect(head.name) ? VariableRole::kIndirect
             : isTrigger(head.name) ? VariableRole::kTrigger
                                    : VariableRole::kDirect;
    const int id = static_cast<int>(vars_.size());
    vars_.push_back(std::move(v));
    var_index_.emplace(key, id);
    return id;
  }

  static std::string termName(const Term& t, const Action* a, const std::vector<int>& binding,
                              const std::vector<std::string>& objects) {
    if (!t.variable) return t.name;
    for (std::size_t i = 0; i < a->parameters.size(); ++i) {
      if (a->parameters[i].name == t.name) return objects[static_cast<std::size_t>(binding[i])];
    }
    return t.name;  // unreachable for checked domains
  }

  std::vector<std::string> groundArgs(const AtomicFormula& atom, const Action* a,
                                      const std::vector<int>& binding) const {
    std::vector<std::string> out;
    out.reserve(atom.args.size());
    for (const auto& t : atom.args) out.push_back(termName(t, a, binding, objects_));
    return out;
  }

  static std::string key(const std::string& name, const std::vector<std::string>& args) {
    std::string s = "(" + name;
    for (const auto& a : args) s += " " + a;
    return s + ")";
  }

  // Builds expression nodes; returns false if a static function is undefined.
  bool buildExpr(const Expression& e, const Action* a, const std::vector<int>& binding,
                 NumericExpr* out, int* index);

  bool isStaticExpr(const Expression& e) const {
    if (e.kind == Expression::Kind::kFunction) return isStaticFunction(e.function.name);
    if (e.kind == Expression::Kind::kDuration || e.kind == Expression::Kind::kTotalTime) return false;
    for (const auto& o : e.operands) if (!isStaticExpr(o)) return false;
    return true;
  }

  int maxParamIndex(const Term& t, const Action* a) const {
    if (!t.variable || !a) return 0;
    for (std::size_t i = 0; i < a->parameters.size(); ++i) {
      if (a->parameters[i].name == t.name) return static_cast<int>(i) + 1;
    }
    return 0;
  }
  int exprDepth(const Expression& e, const Action* a) const {
    int d = 0;
    if (e.kind == Expression::Kind::kFunction) {
      for (const auto& t : e.function.args) d = std::max(d, maxParamIndex(t, a));
    }
    for (const auto& o : e.operands) d = std::max(d, exprDepth(o, a));
    return d;
  }

  void flatten(const Condition& c, TimeSpec time, bool negated, const Action* a, std::vector<Literal>* out) const {
    switch (c.kind) {
      case Condition::Kind::kAnd:
        for (const auto& ch : c.children) flatten(ch, time, negated, a, out);
        return;
      case Condition::Kind::kNot:
        flatten(c.children[0], time, !negated, a, out);
        return;
      default: break;
    }
    Literal l;
    l.time = time;
    l.negated = negated;
    l.cond = &c;
    if (c.kind == Condition::Kind::kAtom) {
      l.kind = Literal::Kind::kAtom;
      l.is_static = !fluent_predicates_.count(c.atom.name);
      for (const auto& t : c.atom.args) l.depth = std::max(l.depth, maxParamIndex(t, a));
    } else if (c.kind == Condition::Kind::kEquality) {
      l.kind = Literal::Kind::kEquality;
      l.is_static = true;
      for (const auto& t : c.atom.args) l.depth = std::max(l.depth, maxParamIndex(t, a));
    } else {
      l.kind = Literal::Kind::kCompare;
      l.is_static = isStaticExpr(c.lhs) && isStaticExpr(c.rhs);
      l.depth = std::max(exprDepth(c.lhs, a), exprDepth(c.rhs, a));
    }
    out->push_back(l);
  }

  // Evaluates a static literal under a (partial) binding.
  bool staticHolds(const Literal& l, const Action* a, const std::vector<int>& binding) {
    const Condition& c = *l.cond;
    if (l.kind == Literal::Kind::kAtom) {
      const bool holds = init_facts_.count(key(c.atom.name, groundArgs(c.atom, a, binding))) > 0;
      return holds != l.negated;
    }
    if (l.kind == Literal::Kind::kEquality) {
      const bool eq = termName(c.atom.args[0], a, binding, objects_) == termName(c.atom.args[1], a, binding, objects_);
      return eq != l.negated;
    }
    NumericExpr lhs, rhs;
    int i0 = 0;
    if (!buildExpr(c.lhs, a, binding, &lhs, &i0)) return false;
    i0 = 0;
    if (!buildExpr(c.rhs, a, binding, &rhs, &i0)) return false;
    const std::vector<double> none;
    return compare(lhs.evaluate(none), toGround(c.comparison, l.negated), rhs.evaluate(none));
  }

  // Warns that every ground instance of `a`, which reads the undefined
  // function of `read`, is ruled out by static facts.
  void warnUnused(const Expression& read, const Action& a, GroundTask* task) const {
    task->warnings.push_back(read.loc.toString() + ": function '" + read.function.name +
                             "' has no initial value in the problem, no effect changes it and no "
                             "semantic attachment declares it; static facts rule out every ground action '" +
                             a.name + "' that reads it");
  }

  bool groundCondition(const std::vector<Literal>& lits, const Action* a, const std::vector<int>& binding,
                       Candidate* cand, GroundCondition* goal);
  bool groundEffects(const Action& a, const std::vector<int>& binding, Candidate* cand);
};

bool Grounder::buildExpr(const Expression& e, const Action* a, const std::vector<int>& binding,
                         NumericExpr* out, int* index) {
  const int idx = static_cast<int>(out->nodes.size());
  *index = idx;
  out->nodes.emplace_back();
  using Op = NumericExpr::Op;
  switch (e.kind) {
    case Expression::Kind::kNumber:
      out->nodes[static_cast<std::size_t>(idx)].op = Op::kConst;
      out->nodes[static_cast<std::size_t>(idx)].value = e.number;
      return true;
    case Expression::Kind::kDuration:
      out->nodes[static_cast<std::size_t>(idx)].op = Op::kDuration;
      return true;
    case Expression::Kind::kTotalTime:
      out->nodes[static_cast<std::size_t>(idx)].op = Op::kTotalTime;
      return true;
    case Expression::Kind::kFunction: {
      const auto args = groundArgs(e.function, a, binding);
      const std::string k = key(e.function.name, args);
      if (isStaticFunction(e.function.name)) {
        auto it = init_values_.find(k);
        if (it == init_values_.end()) return false;  // undefined static value
        out->nodes[static_cast<std::size_t>(idx)].op = Op::kConst;
        out->nodes[static_cast<std::size_t>(idx)].value = it->second;
        return true;
      }
      const int v = variable(k, e.function, args);
      out->nodes[static_cast<std::size_t>(idx)].op = Op::kVar;
      out->nodes[static_cast<std::size_t>(idx)].var = v;
      return true;
    }
    default: break;
  }
  Op op = Op::kAdd;
  switch (e.kind) {
    case Expression::Kind::kAdd: op = Op::kAdd; break;
    case Expression::Kind::kSub: op = Op::kSub; break;
    case Expression::Kind::kMul: op = Op::kMul; break;
    case Expression::Kind::kDiv: op = Op::kDiv; break;
    default: op = Op::kNeg; break;
  }
  out->nodes[static_cast<std::size_t>(idx)].op = op;
  int l = -1, r = -1;
  if (!buildExpr(e.operands[0], a, binding, out, &l)) return false;
  out->nodes[static_cast<std::size_t>(idx)].lhs = l;
  if (op != Op::kNeg) {
    if (!buildExpr(e.operands[1], a, binding, out, &r)) return false;
    out->nodes[static_cast<std::size_t>(idx)].rhs = r;
  }
  // Constant folding: children are the trailing nodes, so they can be dropped.
  const bool lc = out->nodes[static_cast<std::size_t>(l)].op == Op::kConst;
  const bool rc = op == Op::kNeg || out->nodes[static_cast<std::size_t>(r)].op == Op::kConst;
  if (lc && rc) {
    NumericExpr tmp;
    tmp.nodes.assign(out->nodes.begin() + idx, out->nodes.end());
    // Re-base child indices for evaluation.
    for (auto& n : tmp.nodes) {
      if (n.lhs >= 0) n.lhs -= idx;
      if (n.rhs >= 0) n.rhs -= idx;
    }
    const double v = tmp.evaluate({});
    out->nodes.resize(static_cast<std::size_t>(idx) + 1);
    out->nodes[static_cast<std::size_t>(idx)] = NumericExpr::Node{};
    out->nodes[static_cast<std::size_t>(idx)].op = Op::kConst;
    out->nodes[static_cast<std::size_t>(idx)].value = v;
  }
  return true;
}

// Grounds the fluent literals of `lits` into cand (or goal); static ones are
// re-checked (cheap) and false ones return false.
bool Grounder::groundCondition(const std::vector<Literal>& lits, const Action* a,
                               const std::vector<int>& binding, Candidate* cand, GroundCondition* goal) {
  for (const auto& l : lits) {
    if (l.is_static) {
      if (!staticHolds(l, a, binding)) return false;
      continue;
    }
    const Condition& c = *l.cond;
    if (l.kind == Literal::Kind::kAtom) {
      const int f = tmpFact(key(c.atom.name, groundArgs(c.atom, a, binding)));
      if (goal) {
        (l.negated ? goal->negative : goal->positive).push_back(f);
        continue;
      }
      std::vector<int>* target = nullptr;
      switch (l.time) {
        case TimeSpec::kNone:
        case TimeSpec::kAtStart: target = l.negated ? &cand->neg_start : &cand->pre_start; break;
        case TimeSpec::kOverAll: target = l.negated ? &cand->neg_over : &cand->pre_over; break;
        case TimeSpec::kAtEnd: target = l.negated ? &cand->neg_end : &cand->pre_end; break;
      }
      target->push_back(f);
      continue;
    }
    NumericCondition nc;
    int i0 = 0;
    if (!buildExpr(c.lhs, a, binding, &nc.lhs, &i0)) return false;
    if (!buildExpr(c.rhs, a, binding, &nc.rhs, &i0)) return false;
    nc.comparison = toGround(c.comparison, l.negated);
    GroundCondition* gc = goal;
    if (!gc) {
      gc = l.time == TimeSpec::kOverAll ? &cand->action.over_all
           : l.time == TimeSpec::kAtEnd ? &cand->action.at_end
                                        : &cand->action.at_start;
    }
    gc->numeric.push_back(std::move(nc));
  }
  return true;
}

bool Grounder::groundEffects(const Action& a, const std::vector<int>& binding, Candidate* cand) {
  for (const auto& e : a.effects) {
    const bool at_end = e.time == TimeSpec::kAtEnd;
    const auto args = groundArgs(e.atom, &a, binding);
    const std::string k = key(e.atom.name, args);
    if (e.kind == Effect::Kind::kAdd) {
      (at_end ? cand->add_end : cand->add_start).push_back(tmpFact(k));
    } else if (e.kind == Effect::Kind::kDelete) {
      (at_end ? cand->del_end : cand->del_start).push_back(tmpFact(k));
    } else {
      NumericEffect ne;
      ne.op = e.op;
      ne.var = variable(k, e.atom, args);
      int i0 = 0;
      if (!buildExpr(e.value, &a, binding, &ne.value, &i0)) return false;
      for (int v : ne.value.variables()) {
        if (vars_[static_cast<std::size_t>(v)].role == VariableRole::kIndirect) ne.uses_indirect = true;
      }
      if (ne.uses_indirect) cand->action.uses_attachment = true;
      if (!at_end && vars_[static_cast<std::size_t>(ne.var)].role == VariableRole::kTrigger) {
        cand->action.trigger_vars.push_back(ne.var);
      }
      (at_end ? cand->action.end_effects : cand->action.start_effects).numeric.push_back(std::move(ne));
    }
  }
  return true;
}

Result<GroundTask> Grounder::run() {
  for (const auto& c : d_.constants) { objects_.push_back(c.name); object_types_.push_back(c.types); }
  for (const auto& o : p_.objects) { objects_.push_back(o.name); object_types_.push_back(o.types); }
  for (const auto& a : d_.actions) {
    for (const auto& e : a.effects) {
      (e.kind == Effect::Kind::kNumeric ? fluent_functions_ : fluent_predicates_).insert(e.atom.name);
    }
  }
  for (const auto& f : p_.init_facts) {
    std::vector<std::string> args;
    for (const auto& t : f.args) args.push_back(t.name);
    init_facts_.insert(key(f.name, args));
  }
  for (const auto& v : p_.init_values) {
    std::vector<std::string> args;
    for (const auto& t : v.function.args) args.push_back(t.name);
    init_values_[key(v.function.name, args)] = v.value;
  }
  // A function that no init entry defines, no effect changes and no
  // attachment declares can never have a value. A ground action that reads
  // one and that static facts do not rule out is reported (below), not
  // silently pruned; so are a goal and a metric that read one. Actions that
  // static facts rule out anyway (IPC-2006 pathways: a reaction absent from
  // the problem) only earn a warning.
  {
    std::set<std::string> defined;
    for (const auto& v : p_.init_values) defined.insert(v.function.name);
    for (const auto& f : d_.functions) {
      if (isStaticFunction(f.name) && !defined.count(f.name)) undefined_functions_.insert(f.name);
    }
  }
  if (p_.has_goal) {
    if (const Expression* r = undefinedRead(p_.goal)) return undefinedFunctionError(*r);
  }
  if (p_.metric.present) {
    if (const Expression* r = undefinedRead(p_.metric.expression)) return undefinedFunctionError(*r);
  }
  // Initial fluent facts get the first temporary ids.
  for (const auto& f : p_.init_facts) {
    if (!fluent_predicates_.count(f.name)) continue;
    std::vector<std::string> args;
    for (const auto& t : f.args) args.push_back(t.name);
    tmpFact(key(f.name, args));
  }
  const std::size_t num_init_tmp = tmp_facts_.size();

  GroundTask task;
  std::vector<Candidate> cands;
  const double limit_bytes = opt_.memory_limit_mb > 0 ? opt_.memory_limit_mb * 1e6 : 0.0;
  const bool has_deadline = opt_.deadline != std::chrono::steady_clock::time_point::max();
  double kept_bytes = 0.0;
  std::size_t visits = 0;
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    const Action& a = d_.actions[ai];
    const Expression* undefined_read = undefinedRead(a);
    std::vector<Literal> lits;
    for (const auto& tc : a.conditions) flatten(tc.condition, tc.time, false, &a, &lits);
    // Candidate objects per parameter.
    std::vector<std::vector<int>> domains(a.parameters.size());
    for (std::size_t pi = 0; pi < a.parameters.size(); ++pi) {
      for (std::size_t oi = 0; oi < objects_.size(); ++oi) {
        if (d_.isCompatible(object_types_[oi], a.parameters[pi].types)) domains[pi].push_back(static_cast<int>(oi));
      }
    }
    // Static literals checked as soon as their parameters are bound (not
    // those reading an undefined function: they decide nothing, the error does).
    std::vector<std::vector<const Literal*>> checks(a.parameters.size() + 1);
    for (const auto& l : lits) {
      if (!l.is_static || (undefined_read && undefinedRead(*l.cond))) continue;
      checks[static_cast<std::size_t>(l.depth)].push_back(&l);
    }
    std::vector<int> binding(a.parameters.size(), -1);
    bool static_ok_at_root = true;
    for (const Literal* l : checks[0]) if (!staticHolds(*l, &a, binding)) static_ok_at_root = false;
    std::size_t leaf_count = 1;  // saturates instead of wrapping
    for (const auto& dom : domains) {
      if (dom.empty()) { leaf_count = 0; break; }
      leaf_count = leaf_count > std::numeric_limits<std::size_t>::max() / dom.size()
                       ? std::numeric_limits<std::size_t>::max() : leaf_count * dom.size();
    }
    if (!static_ok_at_root) {
      task.stats.candidate_actions += leaf_count;
      task.stats.static_pruned += leaf_count;
      if (undefined_read) warnUnused(*undefined_read, a, &task);
      continue;
    }
    if (limit_bytes > 0) {
      // No static fact can rule out a binding of this action: every one
      // becomes a candidate, so its count is known before enumerating.
      bool prunable = false;
      for (std::size_t level = 1; level < checks.size(); ++level) prunable = prunable || !checks[level].empty();
      const double at_least = static_cast<double>(leaf_count) * static_cast<double>(sizeof(Candidate));
      if (!prunable && kept_bytes + at_least > limit_bytes) {
        std::ostringstream m;
        m.precision(3);
        m << "grounding exceeds the memory limit of " << opt_.memory_limit_mb << " MB: action '" << a.name
          << "' has " << leaf_count << " parameter bindings, none ruled out by a static fact, and they need at least "
          << (kept_bytes + at_least) / 1e6
          << " MB (fewer objects per type, or static facts that rule bindings out, make it smaller)";
        return Status(StatusCode::kMemoryLimit, m.str());
      }
    }
    Status failure;
    const std::size_t action_first_candidate = task.stats.candidate_actions;
    const double action_first_bytes = kept_bytes;
    std::function<void(std::size_t)> rec = [&](std::size_t depth) {
      if (!failure.isOk()) return;
      if (has_deadline && (++visits & 1023u) == 0 && std::chrono::steady_clock::now() > opt_.deadline) {
        failure = Status(StatusCode::kTimeLimit,
                         "grounding reached the time limit while enumerating the bindings of action '" + a.name +
                             "' (" + std::to_string(task.stats.candidate_actions - action_first_candidate) +
                             " of at most " + std::to_string(leaf_count) + " enumerated)");
        return;
      }
      if (depth == a.parameters.size()) {
        if (undefined_read) {  // survived static pruning, yet can never be evaluated
          failure = undefinedFunctionError(*undefined_read);
          return;
        }
        ++task.stats.candidate_actions;
        Candidate cand;
        cand.action.schema = static_cast<int>(ai);
        cand.action.name = a.name;
        cand.action.durative = a.durative;
        for (int b : binding) cand.action.args.push_back(objects_[static_cast<std::size_t>(b)]);
        bool ok = groundCondition(lits, &a, binding, &cand, nullptr) && groundEffects(a, binding, &cand);
        for (const auto& dc : a.duration) {
          if (!ok) break;
          GroundDurationConstraint g;
          g.comparison = toGround(dc.comparison, false);
          int i0 = 0;
          ok = buildExpr(dc.value, &a, binding, &g.value, &i0);
          cand.action.duration.push_back(std::move(g));
        }
        if (!ok) { ++task.stats.static_pruned; return; }
        kept_bytes += approxBytes(cand);
        cands.push_back(std::move(cand));
        if (limit_bytes > 0 && kept_bytes > limit_bytes) {
          const double enumerated = static_cast<double>(task.stats.candidate_actions - action_first_candidate);
          const double share = enumerated / std::max(1.0, static_cast<double>(leaf_count));
          const double estimate = action_first_bytes + (kept_bytes - action_first_bytes) / std::max(share, 1e-12);
          std::ostringstream m;
          m.precision(3);
          m << "grounding exceeds the memory limit of " << opt_.memory_limit_mb << " MB: the " << cands.size()
            << " ground actions kept so far take about " << kept_bytes / 1e6 << " MB, after "
            << 100.0 * share << " % of the " << leaf_count << " parameter bindings of action '" << a.name
            << "'; at that rate grounding needs at least " << estimate / 1e6
            << " MB (fewer objects per type, or static facts that rule bindings out, make it smaller)";
          failure = Status(StatusCode::kMemoryLimit, m.str());
        }
        return;
      }
      for (int o : domains[depth]) {
        binding[depth] = o;
        bool ok = true;
        for (const Literal* l : checks[depth + 1]) {
          if (!staticHolds(*l, &a, binding)) { ok = false; break; }
        }
        if (ok) {
          rec(depth + 1);
        } else {
          std::size_t pruned = 1;
          for (std::size_t k = depth + 1; k < domains.size(); ++k) pruned *= domains[k].size();
          task.stats.candidate_actions += pruned;
          task.stats.static_pruned += pruned;
        }
      }
      binding[depth] = -1;
    };
    rec(0);
    if (!failure.isOk()) return failure;
    if (undefined_read) warnUnused(*undefined_read, a, &task);
  }

  // Goal.
  GroundCondition tmp_goal;
  bool goal_static_ok = true;
  if (p_.has_goal) {
    std::vector<Literal> lits;
    flatten(p_.goal, TimeSpec::kNone, false, nullptr, &lits);
    const std::vector<int> none;
    goal_static_ok = groundCondition(lits, nullptr, none, nullptr, &tmp_goal);
  }

  // Relaxed reachability over facts.
  std::vector<char> reached(tmp_facts_.size(), 0);
  for (std::size_t i = 0; i < num_init_tmp; ++i) reached[i] = 1;
  auto all = [&](const std::vector<int>& v) {
    for (int f : v) if (static_cast<std::size_t>(f) >= reached.size() || !reached[static_cast<std::size_t>(f)]) return false;
    return true;
  };
  reached.resize(tmp_facts_.size(), 0);
  if (opt_.prune_unreachable) {
    bool changed = true;
    while (changed) {
      changed = false;
      for (auto& c : cands) {
        if (c.complete) continue;
        if (!c.started && all(c.pre_start)) {
          c.started = true;
          changed = true;
          for (int f : c.add_start) reached[static_cast<std::size_t>(f)] = 1;
        }
        if (c.started && all(c.pre_over) && all(c.pre_end)) {
          c.complete = true;
          changed = true;
          for (int f : c.add_end) reached[static_cast<std::size_t>(f)] = 1;
        }
      }
    }
  } else {
    for (auto& c : cands) c.complete = true;
    std::fill(reached.begin(), reached.end(), 1);
  }

  // Final fact ids: reachable facts, in temporary order, plus unreachable positive goal facts.
  std::vector<int> final_id(tmp_facts_.size(), -1);
  auto assign = [&](int tmp) {
    if (final_id[static_cast<std::size_t>(tmp)] < 0) {
      final_id[static_cast<std::size_t>(tmp)] = static_cast<int>(task.facts.size());
      task.facts.push_back(tmp_facts_[static_cast<std::size_t>(tmp)]);
    }
    return final_id[static_cast<std::size_t>(tmp)];
  };
  for (std::size_t i = 0; i < tmp_facts_.size(); ++i) if (reached[i]) assign(static_cast<int>(i));
  for (std::size_t i = 0; i < num_init_tmp; ++i) task.initial_facts.push_back(final_id[i]);
  std::sort(task.initial_facts.begin(), task.initial_facts.end());

  auto mapList = [&](const std::vector<int>& in, std::vector<int>* out) {
    for (int f : in) {
      const int id = final_id[static_cast<std::size_t>(f)];
      if (id >= 0) out->push_back(id);  // unreachable facts never hold: drop deletes/negations
    }
    std::sort(out->begin(), out->end());
    out->erase(std::unique(out->begin(), out->end()), out->end());
  };

  for (auto& c : cands) {
    if (!c.complete) { ++task.stats.unreachable_pruned; continue; }
    GroundAction& ga = c.action;
    mapList(c.pre_start, &ga.at_start.positive);
    mapList(c.pre_over, &ga.over_all.positive);
    mapList(c.pre_end, &ga.at_end.positive);
    mapList(c.neg_start, &ga.at_start.negative);
    mapList(c.neg_over, &ga.over_all.negative);
    mapList(c.neg_end, &ga.at_end.negative);
    mapList(c.add_start, &ga.start_effects.add);
    mapList(c.add_end, &ga.end_effects.add);
    mapList(c.del_start, &ga.start_effects.del);
    mapList(c.del_end, &ga.end_effects.del);
    task.actions.push_back(std::move(ga));
  }

  task.goal_relaxed_reachable = goal_static_ok;
  for (int f : tmp_goal.positive) {
    if (final_id[static_cast<std::size_t>(f)] < 0) task.goal_relaxed_reachable = false;
    task.goal.positive.push_back(assign(f));
  }
  mapList(tmp_goal.negative, &task.goal.negative);
  task.goal.numeric = std::move(tmp_goal.numeric);
  if (!goal_static_ok) {
    // A static goal literal is false: represent it as an unsatisfiable comparison.
    NumericCondition never;
    never.lhs = NumericExpr::constant(0);
    never.comparison = GroundComparison::kGreater;
    never.rhs = NumericExpr::constant(1);
    task.goal.numeric.push_back(std::move(never));
  }

  if (p_.metric.present) {
    task.metric.present = true;
    task.metric.minimize = p_.metric.minimize;
    int i0 = 0;
    const std::vector<int> none;
    if (!buildExpr(p_.metric.expression, nullptr, none, &task.metric.expression, &i0)) {
      return Status::inputError(p_.metric.loc.toString() +
                                ": the metric reads a static function with no initial value");
    }
  }

  // Compact variables: keep those referenced by actions, goal and metric.
  std::vector<int> var_map(vars_.size(), -1);
  auto markExpr = [&](NumericExpr& e) {
    for (auto& n : e.nodes) {
      if (n.op != NumericExpr::Op::kVar) continue;
      if (var_map[static_cast<std::size_t>(n.var)] < 0) {
        var_map[static_cast<std::size_t>(n.var)] = static_cast<int>(task.variables.size());
        task.variables.push_back(vars_[static_cast<std::size_t>(n.var)]);
      }
      n.var = var_map[static_cast<std::size_t>(n.var)];
    }
  };
  auto markVar = [&](int& v) {
    if (var_map[static_cast<std::size_t>(v)] < 0) {
      var_map[static_cast<std::size_t>(v)] = static_cast<int>(task.variables.size());
      task.variables.push_back(vars_[static_cast<std::size_t>(v)]);
    }
    v = var_map[static_cast<std::size_t>(v)];
  };
  auto markCond = [&](GroundCondition& gc) {
    for (auto& nc : gc.numeric) { markExpr(nc.lhs); markExpr(nc.rhs); }
  };
  for (auto& a : task.actions) {
    markCond(a.at_start); markCond(a.over_all); markCond(a.at_end);
    for (auto* eff : {&a.start_effects, &a.end_effects}) {
      for (auto& ne : eff->numeric) { markVar(ne.var); markExpr(ne.value); }
    }
    for (auto& dc : a.duration) markExpr(dc.value);
    for (auto& tv : a.trigger_vars) tv = var_map[static_cast<std::size_t>(tv)];
  }
  markCond(task.goal);
  markExpr(task.metric.expression);

  for (const auto& v : task.variables) {
    auto it = init_values_.find(v.toString());
    if (it != init_values_.end()) {
      task.initial_values.push_back(it->second);
    } else if (v.role != VariableRole::kDirect) {
      task.initial_values.push_back(0.0);  // declared attachment functions default to 0
    } else {
      task.initial_values.push_back(std::numeric_limits<double>::quiet_NaN());
    }
  }

  for (std::size_t i = 0; i < task.facts.size(); ++i) task.fact_index.emplace(task.facts[i], static_cast<int>(i));
  for (std::size_t i = 0; i < task.variables.size(); ++i) task.var_index.emplace(task.variables[i].toString(), static_cast<int>(i));
  for (std::size_t i = 0; i < task.actions.size(); ++i) task.action_index.emplace(task.actions[i].toString(), static_cast<int>(i));
  task.stats.facts = task.facts.size();
  task.stats.variables = task.variables.size();
  task.stats.actions = task.actions.size();
  return task;
}

}  // namespace

Result<GroundTask> ground(const Domain& domain, const Problem& problem, const GroundingOptions& options) {
  Grounder g(domain, problem, options);
  return g.run();
}

}  // namespace pddl
}  // namespace mptp
