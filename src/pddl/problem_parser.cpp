#include "mptp/pddl/parser.h"

#include <map>
#include <set>
#include <string>
#include <utility>

#include "mptp/pddl/lexer.h"
#include "parser_common.h"

namespace mptp {
namespace pddl {
namespace detail {

// ---------------------------------------------------------------------------
// Problem
// ---------------------------------------------------------------------------

Status Parser::parseInit(Problem* p) {
  Scope scope;
  scope.ground = true;
  std::map<std::string, SourceLocation> numeric_seen;
  while (!atClose()) {
    MPTP_TRY(expectOpen("an initial fact or (= (f ...) value)"));
    const Token head = peek();
    if (head.kind == Token::Kind::kSymbol && head.text == "=") {
      next();
      NumericInit ni;
      ni.loc = head.loc;
      MPTP_TRY(parseFunctionHead(scope, &ni.function));
      const Token& v = peek();
      if (v.kind != Token::Kind::kNumber) return error(v, "a number as the initial value of (" + ni.function.name + " ...)");
      ni.value = v.number;
      next();
      MPTP_TRY(expectClose("(= ...)"));
      std::string key = ni.function.name;
      for (const auto& a : ni.function.args) key += " " + a.name;
      auto it = numeric_seen.find(key);
      if (it != numeric_seen.end()) {
        return errorAt(ni.loc, "duplicate definition of the initial value of (" + key + "), first set at " + it->second.toString());
      }
      numeric_seen[key] = ni.loc;
      p->init_values.push_back(std::move(ni));
      continue;
    }
    if (head.kind == Token::Kind::kSymbol && head.text == "at" && peek(1).kind == Token::Kind::kNumber) {
      return unsupported(head, "timed initial literal (at " + peek(1).text + " ...)");
    }
    if (head.kind == Token::Kind::kSymbol && (head.text == "not" || head.text == "and")) {
      return error(head, "a positive ground atom in :init (the closed-world assumption makes negation implicit)");
    }
    AtomicFormula atom;
    MPTP_TRY(parsePredicateAtom(scope, &atom));
    p->init_facts.push_back(std::move(atom));
  }
  return Status::ok();
}

Status Parser::parseMetric(Problem* p) {
  const Token& dir = peek();
  if (dir.kind == Token::Kind::kSymbol && dir.text == "minimize") p->metric.minimize = true;
  else if (dir.kind == Token::Kind::kSymbol && dir.text == "maximize") p->metric.minimize = false;
  else return error(dir, "'minimize' or 'maximize'");
  p->metric.present = true;
  p->metric.loc = dir.loc;
  next();
  if (atOpen() && peek(1).kind == Token::Kind::kSymbol && peek(1).text == "is-violated") {
    return unsupported(peek(1), "metric term 'is-violated' (preferences)");
  }
  Scope scope;
  scope.ground = true;
  scope.allow_total_time = true;
  return parseExpression(scope, &p->metric.expression);
}

Status Parser::parseProblem(Problem* p) {
  warnings_ = &p->warnings;
  for (const auto& c : domain_->constants) objects_[c.name] = c.types;
  MPTP_TRY(expectOpen("the problem definition"));
  if (!atSymbol("define")) return error(peek(), "'define'");
  p->loc = next().loc;
  MPTP_TRY(expectOpen("(problem NAME)"));
  if (atSymbol("domain")) return error(peek(), "'problem' (this file is a domain)");
  MPTP_TRY(expectKeyword("problem"));
  MPTP_TRY(expectName("a problem name", &p->name));
  MPTP_TRY(expectClose("(problem NAME)"));
  std::set<std::string> seen;
  while (!atClose()) {
    if (peek().kind == Token::Kind::kEnd) return error(peek(), "')' to close the problem definition");
    MPTP_TRY(expectOpen("a problem section"));
    const Token key = next();
    if (key.kind != Token::Kind::kSymbol || key.text.empty() || key.text[0] != ':') {
      return error(key, "a section keyword such as :objects or :init");
    }
    if (!seen.insert(key.text).second) return errorAt(key.loc, "duplicate " + key.text + " section");
    if (key.text == ":domain") {
      Token name;
      MPTP_TRY(expectName("the domain name", &p->domain_name, &name));
      if (p->domain_name != domain_->name) {
        return errorAt(name.loc, "expected domain '" + domain_->name + "', found '" + p->domain_name + "'");
      }
    } else if (key.text == ":requirements") {
      MPTP_TRY(parseRequirements(&p->requirements));
    } else if (key.text == ":objects") {
      MPTP_TRY(parseTypedList(false, ":objects", &p->objects));
      dropRepeatedConstants(&p->objects);
      MPTP_TRY(registerObjects(p->objects, "object"));
    } else if (key.text == ":init") {
      MPTP_TRY(parseInit(p));
    } else if (key.text == ":goal") {
      Scope scope;
      scope.ground = true;
      p->has_goal = true;
      MPTP_TRY(parseCondition(scope, &p->goal));
    } else if (key.text == ":metric") {
      MPTP_TRY(parseMetric(p));
    } else if (key.text == ":constraints" || key.text == ":length") {
      return unsupported(key, "problem section " + key.text);
    } else {
      return error(key, "a problem section (:domain, :requirements, :objects, :init, :goal or :metric)");
    }
    MPTP_TRY(expectClose("the " + key.text + " section"));
  }
  if (!seen.count(":domain")) return error(peek(), "a (:domain NAME) section before the end of the problem");
  if (!p->has_goal) return error(peek(), "a (:goal ...) section before the end of the problem");
  next();
  if (peek().kind != Token::Kind::kEnd) return error(peek(), "end of file after the problem");
  return Status::ok();
}

}  // namespace detail

Result<Problem> parseProblem(const std::string& text, const std::string& file, const Domain& domain) {
  auto tokens = tokenize(text, file);
  if (!tokens) return tokens.status();
  Problem p;
  detail::Parser parser(std::move(tokens).value(), &domain);
  Status s = parser.parseProblem(&p);
  if (!s) return s;
  return p;
}

Result<Problem> loadProblem(const std::string& path, const Domain& domain) {
  auto text = readTextFile(path);
  if (!text) return text.status();
  return parseProblem(*text, path, domain);
}

}  // namespace pddl
}  // namespace mptp
