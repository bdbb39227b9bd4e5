#include "mptp/pddl/ast.h"

#include <set>

namespace mptp {
namespace pddl {

bool operator==(const TypedName& a, const TypedName& b) {
  return a.name == b.name && a.types == b.types;
}
bool operator==(const Term& a, const Term& b) {
  return a.name == b.name && a.variable == b.variable;
}
bool operator==(const AtomicFormula& a, const AtomicFormula& b) {
  return a.name == b.name && a.args == b.args;
}
bool operator==(const Expression& a, const Expression& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Expression::Kind::kNumber: return a.number == b.number;
    case Expression::Kind::kFunction: return a.function == b.function;
    case Expression::Kind::kDuration:
    case Expression::Kind::kTotalTime: return true;
    default: return a.operands == b.operands;
  }
}
bool operator==(const Condition& a, const Condition& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Condition::Kind::kAnd:
    case Condition::Kind::kNot: return a.children == b.children;
    case Condition::Kind::kAtom:
    case Condition::Kind::kEquality: return a.atom == b.atom;
    case Condition::Kind::kCompare:
      return a.comparison == b.comparison && a.lhs == b.lhs && a.rhs == b.rhs;
  }
  return false;
}
bool operator==(const TimedCondition& a, const TimedCondition& b) {
  return a.time == b.time && a.condition == b.condition;
}
bool operator==(const Effect& a, const Effect& b) {
  if (a.kind != b.kind || a.time != b.time || !(a.atom == b.atom)) return false;
  if (a.kind == Effect::Kind::kNumeric) return a.op == b.op && a.value == b.value;
  return true;
}
bool operator==(const DurationConstraint& a, const DurationConstraint& b) {
  return a.comparison == b.comparison && a.value == b.value;
}
bool operator==(const Action& a, const Action& b) {
  return a.name == b.name && a.durative == b.durative && a.parameters == b.parameters &&
         a.duration == b.duration && a.conditions == b.conditions && a.effects == b.effects;
}
bool operator==(const PredicateDecl& a, const PredicateDecl& b) {
  return a.name == b.name && a.parameters == b.parameters;
}
bool operator==(const FunctionDecl& a, const FunctionDecl& b) {
  return a.name == b.name && a.parameters == b.parameters;
}
bool operator==(const Domain& a, const Domain& b) {
  return a.name == b.name && a.requirements == b.requirements && a.types == b.types &&
         a.constants == b.constants && a.predicates == b.predicates &&
         a.functions == b.functions && a.actions == b.actions;
}
bool operator==(const NumericInit& a, const NumericInit& b) {
  return a.function == b.function && a.value == b.value;
}
bool operator==(const Metric& a, const Metric& b) {
  if (a.present != b.present) return false;
  return !a.present || (a.minimize == b.minimize && a.expression == b.expression);
}
bool operator==(const Problem& a, const Problem& b) {
  return a.name == b.name && a.domain_name == b.domain_name &&
         a.requirements == b.requirements && a.objects == b.objects &&
         a.init_facts == b.init_facts && a.init_values == b.init_values &&
         a.has_goal == b.has_goal && (!a.has_goal || a.goal == b.goal) && a.metric == b.metric;
}

const char* comparisonSymbol(Comparison c) {
  switch (c) {
    case Comparison::kLess: return "<";
    case Comparison::kLessEqual: return "<=";
    case Comparison::kEqual: return "=";
    case Comparison::kGreaterEqual: return ">=";
    case Comparison::kGreater: return ">";
  }
  return "?";
}

const char* timeSpecName(TimeSpec t) {
  switch (t) {
    case TimeSpec::kNone: return "";
    case TimeSpec::kAtStart: return "at start";
    case TimeSpec::kOverAll: return "over all";
    case TimeSpec::kAtEnd: return "at end";
  }
  return "?";
}

const char* assignOpName(AssignOp op) {
  switch (op) {
    case AssignOp::kAssign: return "assign";
    case AssignOp::kIncrease: return "increase";
    case AssignOp::kDecrease: return "decrease";
    case AssignOp::kScaleUp: return "scale-up";
    case AssignOp::kScaleDown: return "scale-down";
  }
  return "?";
}

const PredicateDecl* Domain::findPredicate(const std::string& n) const {
  for (const auto& p : predicates) if (p.name == n) return &p;
  return nullptr;
}
const FunctionDecl* Domain::findFunction(const std::string& n) const {
  for (const auto& f : functions) if (f.name == n) return &f;
  return nullptr;
}
const Action* Domain::findAction(const std::string& n) const {
  for (const auto& a : actions) if (a.name == n) return &a;
  return nullptr;
}

bool Domain::isSubtype(const std::string& sub, const std::string& super) const {
  if (sub == super || super == "object") return true;
  // Breadth-first over parents; the parser rejects cycles, the visited set
  // keeps this safe for hand-built domains too.
  std::set<std::string> visited{sub};
  std::vector<std::string> frontier{sub};
  while (!frontier.empty()) {
    std::string t = frontier.back();
    frontier.pop_back();
    for (const auto& decl : types) {
      if (decl.name != t) continue;
      for (const auto& parent : decl.types) {
        if (parent == super) return true;
        if (visited.insert(parent).second) frontier.push_back(parent);
      }
    }
  }
  return false;
}

bool Domain::isCompatible(const std::vector<std::string>& sub,
                          const std::vector<std::string>& super) const {
  for (const auto& s : sub) {
    bool ok = false;
    for (const auto& t : super) {
      if (isSubtype(s, t)) { ok = true; break; }
    }
    if (!ok) return false;
  }
  return true;
}

}  // namespace pddl
}  // namespace mptp
