#include "mptp/pddl/parser.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mptp/pddl/lexer.h"
#include "parser_common.h"

namespace mptp {
namespace pddl {
namespace detail {

// ---------------------------------------------------------------------------
// Domain
// ---------------------------------------------------------------------------

Status Parser::parseTypes(Domain* d) {
  std::vector<TypedName> list;
  MPTP_TRY(parseTypedListItems(false, ":types", &list));
  // A type declared again adds its parents (multiple inheritance, as in
  // IPC-2006 storage: "area - object ... area crate - surface").
  std::vector<TypedName> merged;
  std::map<std::string, std::size_t> index;
  for (auto& t : list) {
    if (t.name == "object") return errorAt(t.loc, "type 'object' is predefined; expected a new type name, found 'object'");
    auto it = index.find(t.name);
    if (it == index.end()) {
      index.emplace(t.name, merged.size());
      merged.push_back(std::move(t));
      continue;
    }
    TypedName& first = merged[it->second];
    std::vector<std::string> parents = first.types;
    for (const auto& p : t.types) {
      if (std::find(parents.begin(), parents.end(), p) == parents.end()) parents.push_back(p);
    }
    // Every type is an object: "object" adds nothing beside another parent.
    if (parents.size() > 1) parents.erase(std::remove(parents.begin(), parents.end(), "object"), parents.end());
    std::string read_as;
    for (std::size_t i = 0; i < parents.size(); ++i) {
      read_as += (i == 0 ? "'" : i + 1 == parents.size() ? " and '" : ", '") + parents[i] + "'";
    }
    std::string added;
    for (const auto& p : t.types) added += (added.empty() ? "'" : ", '") + p + "'";
    warn(t.loc, "type '" + t.name + "' declared again with parent " + added + " (first declared at " +
                    first.loc.toString() + "); read as a subtype of " + read_as +
                    (parents.size() > 1 ? " (multiple inheritance)" : ""));
    first.types = std::move(parents);
  }
  // A supertype used but never declared is declared, a subtype of object
  // (IPC-2006 TPP: "(:types depot market - place ...)").
  d->types = merged;
  std::set<std::string> declared;
  for (const auto& t : merged) declared.insert(t.name);
  for (const auto& t : merged) {
    for (const auto& parent : t.types) {
      if (parent == "object" || !declared.insert(parent).second) continue;
      TypedName implicit;
      implicit.name = parent;
      implicit.loc = t.type_loc;
      implicit.type_loc = t.type_loc;
      d->types.push_back(std::move(implicit));
      warn(t.type_loc, "type '" + parent + "' is used as a supertype in :types but never declared; read as '" +
                           parent + " - object'");
    }
  }
  // Reject cycles: a type may not be its own ancestor.
  for (const auto& t : d->types) {
    for (const auto& parent : t.types) {
      if (parent != "object" && d->isSubtype(parent, t.name)) {
        return errorAt(t.loc, "cyclic type hierarchy: '" + t.name + "' is an ancestor of its parent '" + parent + "'");
      }
    }
  }
  return Status::ok();
}

Status Parser::parsePredicates(Domain* d) {
  while (!atClose()) {
    MPTP_TRY(expectOpen("a predicate declaration"));
    PredicateDecl p;
    Token name;
    MPTP_TRY(expectName("a predicate name", &p.name, &name));
    p.loc = name.loc;
    if (d->findPredicate(p.name)) return errorAt(p.loc, "duplicate definition of predicate '" + p.name + "'");
    if (p.name == "=") return errorAt(p.loc, "'=' is the built-in equality; expected a predicate name");
    MPTP_TRY(parseTypedList(true, "the parameters of predicate '" + p.name + "'", &p.parameters));
    for (const auto& prm : p.parameters) MPTP_TRY(checkTypesDefined(prm.types, prm.type_loc));
    MPTP_TRY(expectClose("the predicate declaration"));
    d->predicates.push_back(std::move(p));
  }
  return Status::ok();
}

Status Parser::parseFunctions(Domain* d) {
  while (!atClose()) {
    if (atSymbol("-")) {
      const Token dash = next();
      std::string type;
      Token tt;
      MPTP_TRY(expectName("'number' after '-'", &type, &tt));
      if (type != "number") return unsupported(tt, "function type '" + type + "' (object fluents); expected 'number'");
      (void)dash;
      continue;
    }
    if (atSymbol("-number")) {
      warn(peek().loc, "'-number' has '-' written against the type name; read as '- number'");
      next();
      continue;
    }
    MPTP_TRY(expectOpen("a function declaration"));
    FunctionDecl f;
    Token name;
    MPTP_TRY(expectName("a function name", &f.name, &name));
    f.loc = name.loc;
    if (d->findFunction(f.name)) return errorAt(f.loc, "duplicate definition of function '" + f.name + "'");
    if (d->findPredicate(f.name)) return errorAt(f.loc, "duplicate definition: '" + f.name + "' is already a predicate");
    MPTP_TRY(parseTypedList(true, "the parameters of function '" + f.name + "'", &f.parameters));
    for (const auto& prm : f.parameters) MPTP_TRY(checkTypesDefined(prm.types, prm.type_loc));
    MPTP_TRY(expectClose("the function declaration"));
    d->functions.push_back(std::move(f));
  }
  return Status::ok();
}

Status Parser::parseDomain(Domain* d) {
  domain_ = d;
  warnings_ = &d->warnings;
  MPTP_TRY(expectOpen("the domain definition"));
  if (!atSymbol("define")) return error(peek(), "'define'");
  d->loc = next().loc;
  MPTP_TRY(expectOpen("(domain NAME)"));
  if (atSymbol("problem")) return error(peek(), "'domain' (this file is a problem)");
  MPTP_TRY(expectKeyword("domain"));
  MPTP_TRY(expectName("a domain name", &d->name));
  MPTP_TRY(expectClose("(domain NAME)"));
  std::set<std::string> seen_sections;
  while (!atClose()) {
    if (peek().kind == Token::Kind::kEnd) return error(peek(), "')' to close the domain definition");
    MPTP_TRY(expectOpen("a domain section"));
    const Token key = next();
    if (key.kind != Token::Kind::kSymbol || key.text.empty() || key.text[0] != ':') {
      return error(key, "a section keyword such as :predicates or :durative-action");
    }
    const bool repeatable = key.text == ":action" || key.text == ":durative-action";
    if (!repeatable && !seen_sections.insert(key.text).second) {
      return errorAt(key.loc, "duplicate " + key.text + " section");
    }
    if (key.text == ":requirements") {
      MPTP_TRY(parseRequirements(&d->requirements));
    } else if (key.text == ":types") {
      MPTP_TRY(parseTypes(d));
    } else if (key.text == ":constants") {
      MPTP_TRY(parseTypedList(false, ":constants", &d->constants));
      MPTP_TRY(registerObjects(d->constants, "constant"));
    } else if (key.text == ":predicates") {
      MPTP_TRY(parsePredicates(d));
    } else if (key.text == ":functions") {
      MPTP_TRY(parseFunctions(d));
    } else if (key.text == ":action") {
      MPTP_TRY(parseAction(d, false));
    } else if (key.text == ":durative-action") {
      MPTP_TRY(parseAction(d, true));
    } else if (key.text == ":derived" || key.text == ":constraints" || key.text == ":process" ||
               key.text == ":event" || key.text == ":timeless") {
      return unsupported(key, "domain section " + key.text);
    } else {
      return error(key, "a domain section (:requirements, :types, :constants, :predicates, "
                        ":functions, :action or :durative-action)");
    }
    MPTP_TRY(expectClose("the " + key.text + " section"));
  }
  next();
  if (peek().kind != Token::Kind::kEnd) return error(peek(), "end of file after the domain");
  return Status::ok();
}

Status Parser::parseAction(Domain* d, bool durative) {
  Action a;
  a.durative = durative;
  Token name;
  MPTP_TRY(expectName("an action name", &a.name, &name));
  a.loc = name.loc;
  if (d->findAction(a.name)) return errorAt(a.loc, "duplicate definition of action '" + a.name + "'");
  bool have_params = false, have_cond = false, have_eff = false, have_dur = false;
  const std::string cond_key = durative ? ":condition" : ":precondition";
  Scope scope;
  scope.variables = &a.parameters;
  while (!atClose()) {
    const Token key = next();
    auto dup = [&](bool* flag) -> Status {
      if (*flag) return errorAt(key.loc, "duplicate " + key.text + " in action '" + a.name + "'");
      *flag = true;
      return Status::ok();
    };
    if (key.kind == Token::Kind::kSymbol && key.text == ":parameters") {
      MPTP_TRY(dup(&have_params));
      if (have_cond || have_eff || have_dur) return errorAt(key.loc, "expected :parameters before the body of action '" + a.name + "', found it after");
      MPTP_TRY(expectOpen("the parameter list"));
      MPTP_TRY(parseTypedList(true, "the parameters of action '" + a.name + "'", &a.parameters));
      for (const auto& prm : a.parameters) {
        MPTP_TRY(checkTypesDefined(prm.types, prm.type_loc));
        if (prm.name == "?duration") return errorAt(prm.loc, "'?duration' is reserved; expected another parameter name");
      }
      next();
    } else if (durative && key.kind == Token::Kind::kSymbol && key.text == ":duration") {
      MPTP_TRY(dup(&have_dur));
      Scope s = scope;
      s.allow_duration = true;
      MPTP_TRY(parseDurationConstraint(s, &a.duration));
    } else if (key.kind == Token::Kind::kSymbol && key.text == cond_key) {
      MPTP_TRY(dup(&have_cond));
      if (durative) {
        MPTP_TRY(parseDurativeCondition(scope, &a.conditions));
      } else {
        if (atOpen() && peek(1).kind == Token::Kind::kClose) {
          next();
          next();
        } else {
          TimedCondition tc;
          MPTP_TRY(parseCondition(scope, &tc.condition));
          a.conditions.push_back(std::move(tc));
        }
      }
    } else if (key.kind == Token::Kind::kSymbol && key.text == ":effect") {
      MPTP_TRY(dup(&have_eff));
      if (durative) {
        Scope s = scope;
        s.allow_duration = true;
        MPTP_TRY(parseDurativeEffect(s, &a.effects));
      } else {
        MPTP_TRY(parseEffect(scope, TimeSpec::kNone, &a.effects));
      }
    } else {
      return error(key, durative ? "':parameters', ':duration', ':condition' or ':effect'"
                                 : "':parameters', ':precondition' or ':effect'");
    }
  }
  if (durative && !have_dur) return error(peek(), "':duration' in durative action '" + a.name + "'");
  d->actions.push_back(std::move(a));
  return Status::ok();
}

// ---------------------------------------------------------------------------
// Timed conditions
// ---------------------------------------------------------------------------

Status Parser::parseTimeSpec(bool for_effect, TimeSpec* time) {
  const Token& t = peek();
  const std::string expected = for_effect ? "(at start ...) or (at end ...)"
                                          : "(at start ...), (over all ...) or (at end ...)";
  if (t.kind == Token::Kind::kSymbol && t.text == "at") {
    next();
    const Token& w = peek();
    if (w.kind == Token::Kind::kSymbol && w.text == "start") { *time = TimeSpec::kAtStart; next(); return Status::ok(); }
    if (w.kind == Token::Kind::kSymbol && w.text == "end") { *time = TimeSpec::kAtEnd; next(); return Status::ok(); }
    return error(w, "'start' or 'end' after 'at'");
  }
  if (t.kind == Token::Kind::kSymbol && t.text == "over") {
    next();
    const Token& w = peek();
    if (!(w.kind == Token::Kind::kSymbol && w.text == "all")) return error(w, "'all' after 'over'");
    if (for_effect) return unsupported(w, "'over all' effect (continuous change); expected " + expected);
    *time = TimeSpec::kOverAll;
    next();
    return Status::ok();
  }
  if (t.kind == Token::Kind::kSymbol && unsupportedConditionKeywords().count(t.text)) {
    return unsupported(t, "'" + t.text + "' in a durative action");
  }
  if (t.kind == Token::Kind::kSymbol && (t.text == "when" || t.text == "forall")) {
    return unsupported(t, "'" + t.text + "' in a durative action");
  }
  return error(t, "a time specifier: " + expected);
}

Status Parser::parseDurativeCondition(const Scope& scope, std::vector<TimedCondition>* out) {
  MPTP_TRY(expectOpen("a durative condition"));
  if (atClose()) { next(); return Status::ok(); }
  if (atSymbol("and")) {
    next();
    while (!atClose()) {
      if (atOpen() && peek(1).kind == Token::Kind::kSymbol && peek(1).text == "and") {
        MPTP_TRY(parseDurativeCondition(scope, out));  // nested (and ...)
        continue;
      }
      MPTP_TRY(expectOpen("a timed condition such as (at start ...)"));
      TimedCondition tc;
      MPTP_TRY(parseTimeSpec(false, &tc.time));
      MPTP_TRY(parseCondition(scope, &tc.condition));
      MPTP_TRY(expectClose("the timed condition"));
      out->push_back(std::move(tc));
    }
    next();
    return Status::ok();
  }
  TimedCondition tc;
  MPTP_TRY(parseTimeSpec(false, &tc.time));
  MPTP_TRY(parseCondition(scope, &tc.condition));
  MPTP_TRY(expectClose("the timed condition"));
  out->push_back(std::move(tc));
  return Status::ok();
}

// ---------------------------------------------------------------------------
// Effects
// ---------------------------------------------------------------------------

Status Parser::parseEffect(const Scope& scope, TimeSpec time, std::vector<Effect>* out) {
  MPTP_TRY(expectOpen("an effect"));
  const Token head = peek();
  if (head.kind == Token::Kind::kClose) { next(); return Status::ok(); }  // ()
  if (head.kind != Token::Kind::kSymbol) return error(head, "an effect (a literal, (not ...), (and ...) or a numeric update)");
  const std::string& h = head.text;
  if (h == "and") {
    next();
    while (!atClose()) MPTP_TRY(parseEffect(scope, time, out));
    next();
    return Status::ok();
  }
  if (h == "when" || h == "forall") return unsupported(head, std::string(h == "when" ? "conditional" : "universal") + " effect '" + h + "'");
  if ((h == "at" || h == "over") && !domain_->findPredicate(h)) {
    return errorAt(head.loc, "expected an effect, found temporal qualifier '" + h + "'" +
                                 (time == TimeSpec::kNone ? " in a classical action" : " nested inside another"));
  }
  Effect e;
  e.time = time;
  e.loc = head.loc;
  if (h == "not") {
    next();
    MPTP_TRY(expectOpen("the atom of (not ...)"));
    e.kind = Effect::Kind::kDelete;
    MPTP_TRY(parsePredicateAtom(scope, &e.atom));
    MPTP_TRY(expectClose("(not ...)"));
    out->push_back(std::move(e));
    return Status::ok();
  }
  static const std::map<std::string, AssignOp> kOps{
      {"assign", AssignOp::kAssign}, {"increase", AssignOp::kIncrease},
      {"decrease", AssignOp::kDecrease}, {"scale-up", AssignOp::kScaleUp},
      {"scale-down", AssignOp::kScaleDown}};
  auto op = kOps.find(h);
  if (op != kOps.end()) {
    next();
    e.kind = Effect::Kind::kNumeric;
    e.op = op->second;
    MPTP_TRY(parseFunctionHead(scope, &e.atom));
    if (atSymbol("#t") || (atOpen() && peek(1).kind == Token::Kind::kSymbol && peek(1).text == "*" &&
                           peek(2).kind == Token::Kind::kSymbol && peek(2).text == "#t")) {
      return unsupported(peek().kind == Token::Kind::kOpen ? peek(2) : peek(), "continuous effect (#t)");
    }
    MPTP_TRY(parseExpression(scope, &e.value));
    MPTP_TRY(expectClose("(" + h + " ...)"));
    out->push_back(std::move(e));
    return Status::ok();
  }
  e.kind = Effect::Kind::kAdd;
  MPTP_TRY(parsePredicateAtom(scope, &e.atom));
  out->push_back(std::move(e));
  return Status::ok();
}

Status Parser::parseDurativeEffect(const Scope& scope, std::vector<Effect>* out) {
  MPTP_TRY(expectOpen("a durative effect"));
  if (atClose()) { next(); return Status::ok(); }
  if (atSymbol("and")) {
    next();
    while (!atClose()) {
      if (atOpen() && peek(1).kind == Token::Kind::kSymbol && peek(1).text == "and") {
        MPTP_TRY(parseDurativeEffect(scope, out));
        continue;
      }
      MPTP_TRY(expectOpen("a timed effect such as (at end ...)"));
      TimeSpec time;
      MPTP_TRY(parseTimeSpec(true, &time));
      MPTP_TRY(parseEffect(scope, time, out));
      MPTP_TRY(expectClose("the timed effect"));
    }
    next();
    return Status::ok();
  }
  TimeSpec time;
  MPTP_TRY(parseTimeSpec(true, &time));
  MPTP_TRY(parseEffect(scope, time, out));
  return expectClose("the timed effect");
}

Status Parser::parseDurationConstraint(const Scope& scope, std::vector<DurationConstraint>* out) {
  MPTP_TRY(expectOpen("a duration constraint such as (= ?duration 10)"));
  const Token head = peek();
  if (head.kind == Token::Kind::kClose) { next(); return Status::ok(); }
  if (head.kind == Token::Kind::kSymbol && head.text == "and") {
    next();
    while (!atClose()) MPTP_TRY(parseDurationConstraint(scope, out));
    next();
    return Status::ok();
  }
  if (head.kind == Token::Kind::kSymbol && head.text == "at") {
    return unsupported(head, "timed duration constraint (at start/at end ...)");
  }
  DurationConstraint dc;
  dc.loc = head.loc;
  if (head.kind == Token::Kind::kSymbol && head.text == "=") dc.comparison = Comparison::kEqual;
  else if (head.kind == Token::Kind::kSymbol && head.text == "<=") dc.comparison = Comparison::kLessEqual;
  else if (head.kind == Token::Kind::kSymbol && head.text == ">=") dc.comparison = Comparison::kGreaterEqual;
  else return error(head, "'=', '<=' or '>=' in a duration constraint");
  next();
  if (!atSymbol("?duration")) return error(peek(), "'?duration' in the duration constraint");
  next();
  Scope s = scope;
  s.allow_duration = false;
  MPTP_TRY(parseExpression(s, &dc.value));
  MPTP_TRY(expectClose("the duration constraint"));
  out->push_back(std::move(dc));
  return Status::ok();
}

}  // namespace detail

Result<Domain> parseDomain(const std::string& text, const std::string& file) {
  auto tokens = tokenize(text, file);
  if (!tokens) return tokens.status();
  Domain d;
  detail::Parser parser(std::move(tokens).value(), &d);
  Status s = parser.parseDomain(&d);
  if (!s) return s;
  return d;
}

Result<Domain> loadDomain(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.status();
  return parseDomain(*text, path);
}

}  // namespace pddl
}  // namespace mptp
