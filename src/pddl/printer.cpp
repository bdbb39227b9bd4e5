#include "mptp/pddl/printer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace mptp {
namespace pddl {

std::string printNumber(double v) {
  // Every digit of the largest double (1.8e308) and 17 decimals: a shorter
  // buffer truncated 64-digit numbers, which then read back as others.
  char buf[400];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
    return buf;
  }
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*f", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

namespace {

std::string typedList(const std::vector<TypedName>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) out += " ";
    out += list[i].name;
    const bool last_of_group = i + 1 == list.size() || list[i + 1].types != list[i].types;
    if (last_of_group) {
      const auto& t = list[i].types;
      if (t.size() == 1) {
        out += " - " + t[0];
      } else {
        out += " - (either";
        for (const auto& x : t) out += " " + x;
        out += ")";
      }
    }
  }
  return out;
}

std::string indent(int n) { return std::string(static_cast<std::size_t>(n) * 2, ' '); }

std::string printEffect(const Effect& e) {
  std::string body;
  switch (e.kind) {
    case Effect::Kind::kAdd: body = printAtom(e.atom); break;
    case Effect::Kind::kDelete: body = "(not " + printAtom(e.atom) + ")"; break;
    case Effect::Kind::kNumeric:
      body = std::string("(") + assignOpName(e.op) + " " + printAtom(e.atom) + " " +
             printExpression(e.value) + ")";
      break;
  }
  if (e.time == TimeSpec::kNone) return body;
  return std::string("(") + timeSpecName(e.time) + " " + body + ")";
}

}  // namespace

std::string printAtom(const AtomicFormula& atom) {
  std::string out = "(" + atom.name;
  for (const auto& a : atom.args) out += " " + a.name;
  return out + ")";
}

std::string printExpression(const Expression& e) {
  switch (e.kind) {
    case Expression::Kind::kNumber: return printNumber(e.number);
    case Expression::Kind::kFunction: return printAtom(e.function);
    case Expression::Kind::kDuration: return "?duration";
    case Expression::Kind::kTotalTime: return "(total-time)";
    case Expression::Kind::kNegate: return "(- " + printExpression(e.operands[0]) + ")";
    case Expression::Kind::kAdd:
    case Expression::Kind::kSub:
    case Expression::Kind::kMul:
    case Expression::Kind::kDiv: {
      const char* op = e.kind == Expression::Kind::kAdd   ? "+"
                       : e.kind == Expression::Kind::kSub ? "-"
                       : e.kind == Expression::Kind::kMul ? "*"
                                                          : "/";
      return std::string("(") + op + " " + printExpression(e.operands[0]) + " " +
             printExpression(e.operands[1]) + ")";
    }
  }
  return "?";
}

std::string printCondition(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::kAnd: {
      std::string out = "(and";
      for (const auto& ch : c.children) out += " " + printCondition(ch);
      return out + ")";
    }
    case Condition::Kind::kNot: return "(not " + printCondition(c.children[0]) + ")";
    case Condition::Kind::kAtom: return printAtom(c.atom);
    case Condition::Kind::kEquality:
      return "(= " + c.atom.args[0].name + " " + c.atom.args[1].name + ")";
    case Condition::Kind::kCompare:
      return std::string("(") + comparisonSymbol(c.comparison) + " " + printExpression(c.lhs) +
             " " + printExpression(c.rhs) + ")";
  }
  return "?";
}

std::string printDomain(const Domain& d) {
  std::ostringstream o;
  o << "(define (domain " << d.name << ")\n";
  if (!d.requirements.empty()) {
    o << indent(1) << "(:requirements";
    for (const auto& r : d.requirements) o << " " << r;
    o << ")\n";
  }
  if (!d.types.empty()) o << indent(1) << "(:types " << typedList(d.types) << ")\n";
  if (!d.constants.empty()) o << indent(1) << "(:constants " << typedList(d.constants) << ")\n";
  if (!d.predicates.empty()) {
    o << indent(1) << "(:predicates\n";
    for (const auto& p : d.predicates) {
      o << indent(2) << "(" << p.name;
      if (!p.parameters.empty()) o << " " << typedList(p.parameters);
      o << ")\n";
    }
    o << indent(1) << ")\n";
  }
  if (!d.functions.empty()) {
    o << indent(1) << "(:functions\n";
    for (const auto& f : d.functions) {
      o << indent(2) << "(" << f.name;
      if (!f.parameters.empty()) o << " " << typedList(f.parameters);
      o << ") - number\n";
    }
    o << indent(1) << ")\n";
  }
  for (const auto& a : d.actions) {
    o << indent(1) << (a.durative ? "(:durative-action " : "(:action ") << a.name << "\n";
    o << indent(2) << ":parameters (" << typedList(a.parameters) << ")\n";
    if (a.durative) {
      o << indent(2) << ":duration (and";
      for (const auto& dc : a.duration) {
        o << " (" << comparisonSymbol(dc.comparison) << " ?duration " << printExpression(dc.value) << ")";
      }
      o << ")\n";
      o << indent(2) << ":condition (and";
      for (const auto& tc : a.conditions) {
        o << "\n" << indent(3) << "(" << timeSpecName(tc.time) << " " << printCondition(tc.condition) << ")";
      }
      o << ")\n";
    } else if (!a.conditions.empty()) {
      o << indent(2) << ":precondition " << printCondition(a.conditions[0].condition) << "\n";
    }
    o << indent(2) << ":effect (and";
    for (const auto& e : a.effects) o << "\n" << indent(3) << printEffect(e);
    o << ")\n";
    o << indent(1) << ")\n";
  }
  o << ")\n";
  return o.str();
}

std::string printProblem(const Problem& p) {
  std::ostringstream o;
  o << "(define (problem " << p.name << ")\n";
  o << indent(1) << "(:domain " << p.domain_name << ")\n";
  if (!p.requirements.empty()) {
    o << indent(1) << "(:requirements";
    for (const auto& r : p.requirements) o << " " << r;
    o << ")\n";
  }
  if (!p.objects.empty()) o << indent(1) << "(:objects " << typedList(p.objects) << ")\n";
  o << indent(1) << "(:init";
  for (const auto& f : p.init_facts) o << "\n" << indent(2) << printAtom(f);
  for (const auto& v : p.init_values) {
    o << "\n" << indent(2) << "(= " << printAtom(v.function) << " " << printNumber(v.value) << ")";
  }
  o << ")\n";
  if (p.has_goal) o << indent(1) << "(:goal " << printCondition(p.goal) << ")\n";
  if (p.metric.present) {
    o << indent(1) << "(:metric " << (p.metric.minimize ? "minimize " : "maximize ")
      << printExpression(p.metric.expression) << ")\n";
  }
  o << ")\n";
  return o.str();
}

}  // namespace pddl
}  // namespace mptp
