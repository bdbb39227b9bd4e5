#include "mptp/pddl/parser.h"

#include <map>
#include <set>
#include <utility>

namespace mptp {
namespace pddl {

#define MPTP_TRY(expr)                 \
  do {                                 \
    ::mptp::Status mptp_s_ = (expr);   \
    if (!mptp_s_.isOk()) return mptp_s_; \
  } while (0)

namespace {

const std::set<std::string>& supportedRequirements() {
  static const std::set<std::string> kSet{
      ":strips",          ":typing",           ":negative-preconditions",
      ":equality",        ":durative-actions", ":duration-inequalities",
      ":fluents",         ":numeric-fluents"};
  return kSet;
}

// Constructs of PDDL outside the supported subset, rejected by name.
const std::set<std::string>& unsupportedConditionKeywords() {
  static const std::set<std::string> kSet{"or", "imply", "exists", "forall", "preference",
                                          "always", "sometime", "within", "at-most-once",
                                          "sometime-after", "sometime-before", "always-within",
                                          "hold-during", "hold-after"};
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

/// Scope of names that terms may refer to.
struct Scope {
  const std::vector<TypedName>* variables = nullptr;  // action parameters
  bool allow_duration = false;                         // ?duration allowed here
  bool allow_total_time = false;                       // total-time allowed here
  bool ground = false;                                 // no variables (init, goal, metric)
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, const Domain* domain)
      : tokens_(std::move(tokens)), domain_(domain) {}

  Status parseDomain(Domain* d);
  Status parseProblem(Problem* p);

 private:
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  const Domain* domain_;                       // domain being built or checked against
  std::map<std::string, std::vector<std::string>> objects_;  // constants + objects -> types

  const Token& peek(std::size_t k = 0) const {
    const std::size_t i = pos_ + k;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool atOpen() const { return peek().kind == Token::Kind::kOpen; }
  bool atClose() const { return peek().kind == Token::Kind::kClose; }
  bool atSymbol(const char* s) const {
    return peek().kind == Token::Kind::kSymbol && peek().text == s;
  }

  static Status error(const Token& t, const std::string& expected) {
    return Status::inputError(t.loc.toString() + ": expected " + expected + ", found " +
                              t.describe());
  }
  static Status errorAt(const SourceLocation& loc, const std::string& message) {
    return Status::inputError(loc.toString() + ": " + message);
  }
  static Status unsupported(const Token& t, const std::string& what) {
    return Status::inputError(t.loc.toString() + ": unsupported " + what);
  }

  Status expectOpen(const std::string& what) {
    if (!atOpen()) return error(peek(), "'(' to begin " + what);
    next();
    return Status::ok();
  }
  Status expectClose(const std::string& what) {
    if (!atClose()) return error(peek(), "')' to close " + what);
    next();
    return Status::ok();
  }
  Status expectKeyword(const char* kw) {
    if (!atSymbol(kw)) return error(peek(), std::string("'") + kw + "'");
    next();
    return Status::ok();
  }
  Status expectName(const std::string& what, std::string* out, Token* tok = nullptr) {
    const Token& t = peek();
    if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] == '?' ||
        t.text[0] == ':' || t.text == "-") {
      return error(t, what);
    }
    if (tok) *tok = t;
    *out = t.text;
    next();
    return Status::ok();
  }

  // Skips a balanced list starting at '(' (used only to locate, never to ignore).
  Status parseTypedList(bool variables, const std::string& what, std::vector<TypedName>* out);
  Status parseTypeSpec(std::vector<std::string>* types);
  Status checkTypesDefined(const std::vector<std::string>& types, const SourceLocation& loc);

  // Domain sections.
  Status parseRequirements(std::vector<std::string>* reqs);
  Status parseTypes(Domain* d);
  Status parsePredicates(Domain* d);
  Status parseFunctions(Domain* d);
  Status parseAction(Domain* d, bool durative);

  // Formulas.
  Status parseTerm(const Scope& scope, Term* term, std::vector<std::string>* types);
  Status parseAtomArgs(const Scope& scope, const std::vector<TypedName>& params,
                       const std::string& kind, AtomicFormula* atom);
  Status parsePredicateAtom(const Scope& scope, AtomicFormula* atom);  // after '('
  Status parseFunctionHead(const Scope& scope, AtomicFormula* head);   // at '(' or name
  Status parseExpression(const Scope& scope, Expression* e);
  Status parseCondition(const Scope& scope, Condition* c);
  Status parseConditionBody(const Scope& scope, const Token& open, Condition* c);  // after '('
  Status parseDurativeCondition(const Scope& scope, std::vector<TimedCondition>* out);
  Status parseTimeSpec(bool for_effect, TimeSpec* time);
  Status parseEffect(const Scope& scope, TimeSpec time, std::vector<Effect>* out);
  Status parseDurativeEffect(const Scope& scope, std::vector<Effect>* out);
  Status parseDurationConstraint(const Scope& scope, std::vector<DurationConstraint>* out);

  // Problem sections.
  Status parseInit(Problem* p);
  Status parseMetric(Problem* p);

  Status registerObjects(const std::vector<TypedName>& list, const char* kind);
};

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

Status Parser::parseTypedList(bool variables, const std::string& what, std::vector<TypedName>* out) {
  std::vector<TypedName> pending;
  while (!atClose()) {
    const Token& t = peek();
    if (t.kind == Token::Kind::kSymbol && t.text == "-") {
      const Token dash = next();
      if (pending.empty()) return error(dash, std::string(variables ? "a variable" : "a name") + " before '-'");
      std::vector<std::string> types;
      const SourceLocation type_loc = peek().loc;
      MPTP_TRY(parseTypeSpec(&types));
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
// Domain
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

Status Parser::parseTypes(Domain* d) {
  std::vector<TypedName> list;
  MPTP_TRY(parseTypedList(false, ":types", &list));
  for (const auto& t : list) {
    if (t.name == "object") return errorAt(t.loc, "type 'object' is predefined; expected a new type name, found 'object'");
  }
  d->types = list;
  for (const auto& t : d->types) MPTP_TRY(checkTypesDefined(t.types, t.type_loc));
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

Status Parser::registerObjects(const std::vector<TypedName>& list, const char* kind) {
  for (const auto& o : list) {
    MPTP_TRY(checkTypesDefined(o.types, o.type_loc));
    if (objects_.count(o.name)) {
      return errorAt(o.loc, std::string("duplicate definition of ") + kind + " '" + o.name + "'");
    }
    objects_[o.name] = o.types;
  }
  return Status::ok();
}

Status Parser::parseDomain(Domain* d) {
  domain_ = d;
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
    // (= t1 t2) on terms is equality of objects; anything numeric is a comparison.
    if (h == "=" && a1.kind == Token::Kind::kSymbol && a1.text != "?duration") {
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

}  // namespace

bool isSupportedRequirement(const std::string& requirement) {
  return supportedRequirements().count(requirement) > 0;
}

Result<Domain> parseDomain(const std::string& text, const std::string& file) {
  auto tokens = tokenize(text, file);
  if (!tokens) return tokens.status();
  Domain d;
  Parser parser(std::move(tokens).value(), &d);
  Status s = parser.parseDomain(&d);
  if (!s) return s;
  return d;
}

Result<Problem> parseProblem(const std::string& text, const std::string& file, const Domain& domain) {
  auto tokens = tokenize(text, file);
  if (!tokens) return tokens.status();
  Problem p;
  Parser parser(std::move(tokens).value(), &domain);
  Status s = parser.parseProblem(&p);
  if (!s) return s;
  return p;
}

Result<Domain> loadDomain(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.status();
  return parseDomain(*text, path);
}

Result<Problem> loadProblem(const std::string& path, const Domain& domain) {
  auto text = readTextFile(path);
  if (!text) return text.status();
  return parseProblem(*text, path, domain);
}

}  // namespace pddl
}  // namespace mptp
