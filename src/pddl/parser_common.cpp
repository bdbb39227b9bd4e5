#include "parser_common.h"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mptp/pddl/parser.h"

namespace mptp {
namespace pddl {

namespace {

const std::set<std::string>& supportedRequirements() {
  static const std::set<std::string> kSet{
      ":strips",          ":typing",           ":negative-preconditions",
      ":equality",        ":durative-actions", ":duration-inequalities",
      ":fluents",         ":numeric-fluents"};
  return kSet;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

std::string typeText(const std::vector<std::string>& types) {
  if (types.size() == 1) return types[0];
  return "(either " + join(types, " ") + ")";
}

/// True if both name the same types, in any order.
bool sameTypes(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return std::set<std::string>(a.begin(), a.end()) == std::set<std::string>(b.begin(), b.end());
}

}  // namespace

namespace detail {

// Constructs of PDDL outside the supported subset, rejected by name.
const std::set<std::string>& unsupportedConditionKeywords() {
  static const std::set<std::string> kSet{"or", "imply", "exists", "forall", "preference",
                                          "always", "sometime", "within", "at-most-once",
                                          "sometime-after", "sometime-before", "always-within",
                                          "hold-during", "hold-after"};
  return kSet;
}

// ---------------------------------------------------------------------------
// Typed lists
// ---------------------------------------------------------------------------

Status Parser::parseTypeSpec(std::vector<std::string>* types) {
  types->clear();
  if (atOpen()) {
    const Token open = next();
    if (!atSymbol("either")) return error(peek(), "'either' after '(' in a type");
    next();
    while (!atClose()) {
      std::string t;
      MPTP_TRY(expectName("a type name in (either ...)", &t));
      types->push_back(t);
    }
    if (types->empty()) return errorAt(open.loc, "expected at least one type in (either ...), found none");
    next();
    return Status::ok();
  }
  std::string t;
  MPTP_TRY(expectName("a type name after '-'", &t));
  types->push_back(t);
  return Status::ok();
}

Status Parser::checkTypesDefined(const std::vector<std::string>& types, const SourceLocation& loc) {
  for (const auto& t : types) {
    if (t == "object") continue;
    bool found = false;
    for (const auto& decl : domain_->types) {
      if (decl.name == t) { found = true; break; }
    }
    if (!found) return errorAt(loc, "undefined type '" + t + "'");
  }
  return Status::ok();
}

Status Parser::parseTypedListItems(bool variables, const std::string& what, std::vector<TypedName>* out) {
  std::vector<TypedName> pending;
  while (!atClose()) {
    const Token& t = peek();
    // "-goods": the lexer reads a name, but no name begins with '-' (numbers
    // such as -1 are lexed as numbers); VAL's lexer reads '-' as its own token.
    const bool glued = t.kind == Token::Kind::kSymbol && t.text.size() > 1 && t.text[0] == '-';
    if (t.kind == Token::Kind::kSymbol && (t.text == "-" || glued)) {
      const Token dash = next();
      if (pending.empty()) return error(dash, std::string(variables ? "a variable" : "a name") + " before '-'");
      std::vector<std::string> types;
      SourceLocation type_loc = peek().loc;
      if (glued) {
        const std::string type = dash.text.substr(1);
        if (type[0] == '?' || type[0] == ':' || type[0] == '-') return error(dash, "a type name after '-'");
        type_loc = dash.loc;
        ++type_loc.column;
        types.push_back(type);
        warn(dash.loc, "'" + dash.text + "' has '-' written against the type name; read as '- " + type + "'");
      } else {
        MPTP_TRY(parseTypeSpec(&types));
      }
      for (auto& p : pending) {
        p.types = types;
        p.type_loc = type_loc;
        out->push_back(std::move(p));
      }
      pending.clear();
      continue;
    }
    if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] == ':' ||
        (variables != (t.text[0] == '?')) || t.text == "?") {
      return error(t, variables ? "a ?variable in " + what : "a name in " + what);
    }
    TypedName n;
    n.name = t.text;
    n.loc = t.loc;
    n.type_loc = t.loc;
    pending.push_back(std::move(n));
    next();
  }
  for (auto& p : pending) out->push_back(std::move(p));
  return Status::ok();
}

Status Parser::parseTypedList(bool variables, const std::string& what, std::vector<TypedName>* out) {
  MPTP_TRY(parseTypedListItems(variables, what, out));
  // Duplicates within one list.
  std::set<std::string> seen;
  for (const auto& n : *out) {
    if (!seen.insert(n.name).second) {
      return errorAt(n.loc, "duplicate definition of '" + n.name + "' in " + what);
    }
  }
  return Status::ok();
}

// ---------------------------------------------------------------------------
// Sections of both domains and problems
// ---------------------------------------------------------------------------

Status Parser::parseRequirements(std::vector<std::string>* reqs) {
  while (!atClose()) {
    const Token& t = peek();
    if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] != ':') {
      return error(t, "a requirement flag such as :typing");
    }
    if (!supportedRequirements().count(t.text)) {
      return unsupported(t, "requirement " + t.text + " (supported: " +
                                join(std::vector<std::string>(supportedRequirements().begin(),
                                                              supportedRequirements().end()),
                                     " ") + ")");
    }
    reqs->push_back(t.text);
    next();
  }
  return Status::ok();
}

Status Parser::registerObjects(const std::vector<TypedName>& list, const char* kind) {
  for (const auto& o : list) {
    MPTP_TRY(checkTypesDefined(o.types, o.type_loc));
    auto it = objects_.find(o.name);
    if (it != objects_.end()) {
      std::string why;
      if (domain_ != nullptr && std::string(kind) == "object") {
        for (const auto& c : domain_->constants) {
          if (c.name != o.name) continue;
          why = " (the domain declares it as a constant of type " + typeText(c.types) + " at " +
                c.loc.toString() + "; here it is of type " + typeText(o.types) + ")";
        }
      }
      return errorAt(o.loc, std::string("duplicate definition of ") + kind + " '" + o.name + "'" + why);
    }
    objects_[o.name] = o.types;
  }
  return Status::ok();
}

void Parser::dropRepeatedConstants(std::vector<TypedName>* objects) {
  std::vector<TypedName> kept;
  kept.reserve(objects->size());
  for (auto& o : *objects) {
    const TypedName* constant = nullptr;
    for (const auto& c : domain_->constants) {
      if (c.name == o.name) { constant = &c; break; }
    }
    if (constant != nullptr && sameTypes(constant->types, o.types)) {
      warn(o.loc, "object '" + o.name + "' repeats the domain's constant '" + o.name + "' (" +
                      constant->loc.toString() + ") of the same type " + typeText(o.types) +
                      "; read once, as the constant");
      continue;
    }
    kept.push_back(std::move(o));
  }
  *objects = std::move(kept);
}

const FunctionDecl* Parser::bareZeroAryFunction(const Token& t) const {
  if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] == '?' || t.text[0] == ':') return nullptr;
  const FunctionDecl* f = domain_->findFunction(t.text);
  return f != nullptr && f->parameters.empty() ? f : nullptr;
}

void Parser::parseBareFunction(AtomicFormula* head) {
  const Token t = next();
  head->name = t.text;
  head->loc = t.loc;
  warn(t.loc, "0-ary function '" + t.text + "' written without parentheses; read as (" + t.text + ")");
}

// ---------------------------------------------------------------------------
// Terms, atoms, expressions
// ---------------------------------------------------------------------------

Status Parser::parseTerm(const Scope& scope, Term* term, std::vector<std::string>* types) {
  const Token& t = peek();
  if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] == ':' || t.text == "-") {
    return error(t, scope.ground ? "an object name" : "a ?variable or an object name");
  }
  term->name = t.text;
  term->loc = t.loc;
  term->variable = t.text[0] == '?';
  if (term->variable) {
    if (t.text == "?duration") {
      return errorAt(t.loc, "expected a ?variable or an object name, found '?duration' (allowed only in :duration and numeric effects)");
    }
    if (scope.ground || scope.variables == nullptr) {
      return errorAt(t.loc, "expected an object name, found variable '" + t.text + "' (variables are not allowed here)");
    }
    const TypedName* found = nullptr;
    for (const auto& v : *scope.variables) {
      if (v.name == t.text) { found = &v; break; }
    }
    if (!found) return errorAt(t.loc, "undefined variable '" + t.text + "'");
    *types = found->types;
  } else {
    auto it = objects_.find(t.text);
    if (it == objects_.end()) {
      return errorAt(t.loc, std::string("undefined ") + (scope.ground ? "object" : "constant") +
                                " '" + t.text + "'");
    }
    *types = it->second;
  }
  next();
  return Status::ok();
}

Status Parser::parseAtomArgs(const Scope& scope, const std::vector<TypedName>& params,
                             const std::string& kind, AtomicFormula* atom) {
  std::size_t i = 0;
  while (!atClose()) {
    if (peek().kind == Token::Kind::kEnd) return error(peek(), "')' to close (" + atom->name + " ...)");
    if (peek().kind == Token::Kind::kOpen || peek().kind == Token::Kind::kNumber) {
      return error(peek(), "an argument of " + kind + " '" + atom->name + "' (a ?variable or an object name)");
    }
    Term term;
    std::vector<std::string> types;
    MPTP_TRY(parseTerm(scope, &term, &types));
    // Objects must have a declared type; a variable may also be a supertype
    // of the declared type (only objects of the declared type ground it).
    bool compatible = i >= params.size() || domain_->isCompatible(types, params[i].types);
    if (!compatible && term.variable) {
      for (const auto& t : types) {
        for (const auto& u : params[i].types) compatible = compatible || domain_->isSubtype(u, t);
      }
    }
    if (!compatible) {
      return errorAt(term.loc, "type mismatch in argument " + std::to_string(i + 1) + " of " + kind +
                                   " '" + atom->name + "': expected " + typeText(params[i].types) +
                                   ", found '" + term.name + "' of type " + typeText(types));
    }
    atom->args.push_back(std::move(term));
    ++i;
  }
  if (atom->args.size() != params.size()) {
    return errorAt(atom->loc, "arity mismatch: " + kind + " '" + atom->name + "' expects " +
                                  std::to_string(params.size()) + " argument(s), found " +
                                  std::to_string(atom->args.size()));
  }
  next();  // ')'
  return Status::ok();
}

Status Parser::parsePredicateAtom(const Scope& scope, AtomicFormula* atom) {
  const Token& name = peek();
  if (name.kind != Token::Kind::kSymbol || name.text.empty() || name.text[0] == '?' || name.text[0] == ':') {
    return error(name, "a predicate name");
  }
  atom->name = name.text;
  atom->loc = name.loc;
  const PredicateDecl* decl = domain_->findPredicate(name.text);
  if (!decl) {
    if (domain_->findFunction(name.text)) {
      return errorAt(name.loc, "expected a predicate, found function '" + name.text + "'");
    }
    return errorAt(name.loc, "undefined predicate '" + name.text + "'");
  }
  next();
  return parseAtomArgs(scope, decl->parameters, "predicate", atom);
}

Status Parser::parseFunctionHead(const Scope& scope, AtomicFormula* head) {
  if (!atOpen() && bareZeroAryFunction(peek())) {
    parseBareFunction(head);
    return Status::ok();
  }
  if (!atOpen()) return error(peek(), "'(' to begin a function term such as (f ?x)");
  next();
  const Token& name = peek();
  if (name.kind != Token::Kind::kSymbol || name.text.empty() || name.text[0] == '?' || name.text[0] == ':') {
    return error(name, "a function name");
  }
  head->name = name.text;
  head->loc = name.loc;
  const FunctionDecl* decl = domain_->findFunction(name.text);
  if (!decl) {
    if (domain_->findPredicate(name.text)) {
      return errorAt(name.loc, "expected a function, found predicate '" + name.text + "'");
    }
    return errorAt(name.loc, "undefined function '" + name.text + "'");
  }
  next();
  return parseAtomArgs(scope, decl->parameters, "function", head);
}

Status Parser::parseExpression(const Scope& scope, Expression* e) {
  const Token& t = peek();
  e->loc = t.loc;
  if (t.kind == Token::Kind::kNumber) {
    e->kind = Expression::Kind::kNumber;
    e->number = t.number;
    next();
    return Status::ok();
  }
  if (t.kind == Token::Kind::kSymbol) {
    if (t.text == "?duration") {
      if (!scope.allow_duration) {
        return errorAt(t.loc, "expected a numeric expression, found '?duration' (allowed only in :duration and effects of durative actions)");
      }
      e->kind = Expression::Kind::kDuration;
      next();
      return Status::ok();
    }
    if (t.text == "total-time" && scope.allow_total_time) {
      e->kind = Expression::Kind::kTotalTime;
      next();
      return Status::ok();
    }
    if (bareZeroAryFunction(t)) {
      e->kind = Expression::Kind::kFunction;
      parseBareFunction(&e->function);
      return Status::ok();
    }
    if (t.text == "#t") return unsupported(t, "continuous effect (#t)");
    return error(t, "a numeric expression (a number, ?duration or a parenthesised term)");
  }
  if (t.kind != Token::Kind::kOpen) return error(t, "a numeric expression");
  const Token& op = peek(1);
  if (op.kind == Token::Kind::kSymbol &&
      (op.text == "+" || op.text == "-" || op.text == "*" || op.text == "/")) {
    next();
    next();
    std::vector<Expression> operands;
    while (!atClose()) {
      if (peek().kind == Token::Kind::kEnd) return error(peek(), "')' to close (" + op.text + " ...)");
      Expression sub;
      MPTP_TRY(parseExpression(scope, &sub));
      operands.push_back(std::move(sub));
    }
    next();
    if (op.text == "-" && operands.size() == 1) {
      e->kind = Expression::Kind::kNegate;
      e->operands = std::move(operands);
      return Status::ok();
    }
    const bool nary = op.text == "+" || op.text == "*";
    if (operands.size() < 2 || (!nary && operands.size() != 2)) {
      return errorAt(op.loc, "expected " + std::string(nary ? "at least 2" : (op.text == "-" ? "1 or 2" : "2")) +
                                 " operands for '" + op.text + "', found " + std::to_string(operands.size()));
    }
    const Expression::Kind kind = op.text == "+"   ? Expression::Kind::kAdd
                                  : op.text == "-" ? Expression::Kind::kSub
                                  : op.text == "*" ? Expression::Kind::kMul
                                                   : Expression::Kind::kDiv;
    // n-ary + and * fold to the left: (+ a b c) == (+ (+ a b) c).
    Expression acc = std::move(operands[0]);
    for (std::size_t i = 1; i < operands.size(); ++i) {
      Expression bin;
      bin.kind = kind;
      bin.loc = op.loc;
      bin.operands.push_back(std::move(acc));
      bin.operands.push_back(std::move(operands[i]));
      acc = std::move(bin);
    }
    acc.loc = e->loc;
    *e = std::move(acc);
    return Status::ok();
  }
  if (op.kind == Token::Kind::kSymbol && op.text == "total-time" && scope.allow_total_time &&
      peek(2).kind == Token::Kind::kClose) {
    next();
    next();
    next();
    e->kind = Expression::Kind::kTotalTime;
    return Status::ok();
  }
  e->kind = Expression::Kind::kFunction;
  return parseFunctionHead(scope, &e->function);
}

// ---------------------------------------------------------------------------
// Conditions
// ---------------------------------------------------------------------------

Status Parser::parseCondition(const Scope& scope, Condition* c) {
  if (!atOpen()) return error(peek(), "'(' to begin a condition");
  const Token open = next();
  return parseConditionBody(scope, open, c);
}

Status Parser::parseConditionBody(const Scope& scope, const Token& open, Condition* c) {
  const Token& head = peek();
  c->loc = open.loc;
  if (head.kind != Token::Kind::kSymbol) return error(head, "a predicate name or a connective (and, not, =, <, <=, >, >=)");
  const std::string& h = head.text;
  if (h == "and") {
    next();
    c->kind = Condition::Kind::kAnd;
    while (!atClose()) {
      Condition sub;
      MPTP_TRY(parseCondition(scope, &sub));
      c->children.push_back(std::move(sub));
    }
    next();
    return Status::ok();
  }
  if (h == "not") {
    const Token not_tok = next();
    c->kind = Condition::Kind::kNot;
    Condition sub;
    MPTP_TRY(parseCondition(scope, &sub));
    if (sub.kind == Condition::Kind::kAnd) {
      return errorAt(sub.loc, "unsupported negated conjunction (not (and ...)) — a disjunction; expected a negated atom or comparison");
    }
    if (sub.kind == Condition::Kind::kNot) {
      return errorAt(sub.loc, "unsupported double negation (not (not ...)); expected a negated atom or comparison");
    }
    c->children.push_back(std::move(sub));
    return expectClose("(not ...)");
  }
  if (unsupportedConditionKeywords().count(h)) {
    return unsupported(head, "condition '" + h + "' (quantifiers, disjunctions and preferences are outside the supported PDDL 2.1 subset)");
  }
  if ((h == "at" || h == "over") && !domain_->findPredicate(h)) {
    return errorAt(head.loc, "expected a condition, found temporal qualifier '" + h +
                                 "' (allowed only at the top of a durative action's :condition)");
  }
  static const std::map<std::string, Comparison> kComparisons{
      {"<", Comparison::kLess}, {"<=", Comparison::kLessEqual}, {"=", Comparison::kEqual},
      {">=", Comparison::kGreaterEqual}, {">", Comparison::kGreater}};
  auto cmp = kComparisons.find(h);
  if (cmp != kComparisons.end()) {
    next();
    const Token& a1 = peek();
    // (= t1 t2) on terms is equality of objects; anything numeric is a
    // comparison, also (= f 0) over a 0-ary function f written bare.
    const bool bare_function = bareZeroAryFunction(a1) && !objects_.count(a1.text);
    if (h == "=" && a1.kind == Token::Kind::kSymbol && a1.text != "?duration" && !bare_function) {
      c->kind = Condition::Kind::kEquality;
      c->atom.name = "=";
      c->atom.loc = head.loc;
      for (int i = 0; i < 2; ++i) {
        if (peek().kind != Token::Kind::kSymbol) return error(peek(), "a ?variable or object name in (= t1 t2)");
        Term term;
        std::vector<std::string> types;
        MPTP_TRY(parseTerm(scope, &term, &types));
        c->atom.args.push_back(std::move(term));
      }
      return expectClose("(= t1 t2)");
    }
    c->kind = Condition::Kind::kCompare;
    c->comparison = cmp->second;
    MPTP_TRY(parseExpression(scope, &c->lhs));
    MPTP_TRY(parseExpression(scope, &c->rhs));
    return expectClose("the comparison (" + h + " ...)");
  }
  c->kind = Condition::Kind::kAtom;
  return parsePredicateAtom(scope, &c->atom);
}

}  // namespace detail

bool isSupportedRequirement(const std::string& requirement) {
  return supportedRequirements().count(requirement) > 0;
}

}  // namespace pddl
}  // namespace mptp
