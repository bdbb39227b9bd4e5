/**
 * @file parser_common.h
 * @brief Private to src/pddl: the recursive-descent PDDL parser shared by
 *        domain_parser.cpp and problem_parser.cpp.
 *
 * One Parser class walks the token stream of either a domain or a problem.
 * Its members are defined in three files: the token cursor, error helpers
 * and the parts both files need (typed lists, :requirements, object
 * registration, terms, atoms, numeric expressions and conditions) in
 * parser_common.cpp; the domain sections, actions, timed conditions, effects
 * and duration constraints in domain_parser.cpp; :init, :metric and the
 * problem definition in problem_parser.cpp.
 */
#ifndef MPTP_PDDL_PARSER_COMMON_H
#define MPTP_PDDL_PARSER_COMMON_H

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/ast.h"
#include "mptp/pddl/lexer.h"

/// @brief Evaluates a Status expression and returns it from the enclosing
///        function if it is not ok.
#define MPTP_TRY(expr)                 \
  do {                                 \
    ::mptp::Status mptp_s_ = (expr);   \
    if (!mptp_s_.isOk()) return mptp_s_; \
  } while (0)

namespace mptp {
namespace pddl {
namespace detail {

/// @brief Constructs of PDDL outside the supported subset, rejected by name
///        (quantifiers, disjunction, preferences, trajectory constraints).
const std::set<std::string>& unsupportedConditionKeywords();

/// @brief Scope of names that terms may refer to.
struct Scope {
  const std::vector<TypedName>* variables = nullptr;  ///< action parameters
  bool allow_duration = false;                         ///< ?duration allowed here
  bool allow_total_time = false;                       ///< total-time allowed here
  bool ground = false;                                 ///< no variables (init, goal, metric)
};

/// @brief Recursive-descent parser and checker over the tokens of one file.
class Parser {
 public:
  /// @brief Takes the tokens (terminated by kEnd) and the domain to check a
  ///        problem against (for a domain: the Domain being built).
  Parser(std::vector<Token> tokens, const Domain* domain)
      : tokens_(std::move(tokens)), domain_(domain) {}

  /// @brief Parses (define (domain ...) ...) into `d` (domain_parser.cpp).
  Status parseDomain(Domain* d);
  /// @brief Parses (define (problem ...) ...) into `p` (problem_parser.cpp).
  Status parseProblem(Problem* p);

 private:
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  const Domain* domain_;                       ///< domain being built or checked against
  std::map<std::string, std::vector<std::string>> objects_;  ///< constants + objects -> types
  std::vector<std::string>* warnings_ = nullptr;  ///< Domain::warnings or Problem::warnings

  /// @brief The token `k` ahead of the cursor (the final kEnd past the end).
  const Token& peek(std::size_t k = 0) const {
    const std::size_t i = pos_ + k;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  /// @brief Returns the current token and advances (never past kEnd).
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  /// @brief True if the current token is '('.
  bool atOpen() const { return peek().kind == Token::Kind::kOpen; }
  /// @brief True if the current token is ')'.
  bool atClose() const { return peek().kind == Token::Kind::kClose; }
  /// @brief True if the current token is the symbol `s`.
  bool atSymbol(const char* s) const {
    return peek().kind == Token::Kind::kSymbol && peek().text == s;
  }

  /// @brief "loc: expected <expected>, found <t>".
  static Status error(const Token& t, const std::string& expected) {
    return Status::inputError(t.loc.toString() + ": expected " + expected + ", found " +
                              t.describe());
  }
  /// @brief "loc: <message>".
  static Status errorAt(const SourceLocation& loc, const std::string& message) {
    return Status::inputError(loc.toString() + ": " + message);
  }
  /// @brief "loc: unsupported <what>".
  static Status unsupported(const Token& t, const std::string& what) {
    return Status::inputError(t.loc.toString() + ": unsupported " + what);
  }

  /// @brief Records the warning "loc: <message>" (input read leniently).
  void warn(const SourceLocation& loc, const std::string& message) {
    if (warnings_) warnings_->push_back(loc.toString() + ": " + message);
  }
  /// @brief The declared 0-ary function named by the symbol `t`, if `t` is
  ///        one written without parentheses, else nullptr.
  const FunctionDecl* bareZeroAryFunction(const Token& t) const;

  /// @brief Consumes '(' or reports that it was expected to begin `what`.
  Status expectOpen(const std::string& what) {
    if (!atOpen()) return error(peek(), "'(' to begin " + what);
    next();
    return Status::ok();
  }
  /// @brief Consumes ')' or reports that it was expected to close `what`.
  Status expectClose(const std::string& what) {
    if (!atClose()) return error(peek(), "')' to close " + what);
    next();
    return Status::ok();
  }
  /// @brief Consumes the symbol `kw` or reports that it was expected.
  Status expectKeyword(const char* kw) {
    if (!atSymbol(kw)) return error(peek(), std::string("'") + kw + "'");
    next();
    return Status::ok();
  }
  /// @brief Consumes a plain name (not ?variable, :keyword, '-' or a symbol
  ///        beginning with '-', which no PDDL name does) into `out` (and its
  ///        token into `tok` if given), or reports `what` as expected.
  Status expectName(const std::string& what, std::string* out, Token* tok = nullptr) {
    const Token& t = peek();
    if (t.kind != Token::Kind::kSymbol || t.text.empty() || t.text[0] == '?' ||
        t.text[0] == ':' || t.text[0] == '-') {
      return error(t, what);
    }
    if (tok) *tok = t;
    *out = t.text;
    next();
    return Status::ok();
  }

  // Typed lists (parser_common.cpp).

  /// @brief Parses names (or ?variables) with optional "- type" up to the
  ///        closing ')' (not consumed); rejects duplicates within the list.
  ///        A '-' written against the type ("-goods") is read as "- goods"
  ///        with a warning.
  Status parseTypedList(bool variables, const std::string& what, std::vector<TypedName>* out);
  /// @brief parseTypedList without the duplicate check (for :types, where a
  ///        repeated type adds parents).
  Status parseTypedListItems(bool variables, const std::string& what, std::vector<TypedName>* out);
  /// @brief Parses the type after '-': a name or (either t1 t2 ...).
  Status parseTypeSpec(std::vector<std::string>* types);
  /// @brief Reports the first of `types` that the domain does not declare.
  Status checkTypesDefined(const std::vector<std::string>& types, const SourceLocation& loc);

  // Sections of both domains and problems (parser_common.cpp).

  /// @brief Parses the flags of a :requirements section, rejecting unsupported ones.
  Status parseRequirements(std::vector<std::string>* reqs);
  /// @brief Checks the types of constants or objects and records them; `kind`
  ///        ("constant" or "object") names them in duplicate errors.
  Status registerObjects(const std::vector<TypedName>& list, const char* kind);
  /// @brief Drops from problem :objects each name that repeats a domain
  ///        constant of the same type (with a warning); one of another type
  ///        is kept, for registerObjects to report.
  void dropRepeatedConstants(std::vector<TypedName>* objects);

  // Domain sections (domain_parser.cpp).

  /// @brief Parses the :types section and rejects cyclic hierarchies; merges
  ///        the parents of a type declared more than once and declares
  ///        undeclared supertypes (both with a warning).
  Status parseTypes(Domain* d);
  /// @brief Parses the :predicates section.
  Status parsePredicates(Domain* d);
  /// @brief Parses the :functions section (numeric functions only).
  Status parseFunctions(Domain* d);
  /// @brief Parses an :action (or, if `durative`, a :durative-action) after its keyword.
  Status parseAction(Domain* d, bool durative);

  // Formulas shared by domains and problems (parser_common.cpp).

  /// @brief Parses a ?variable or object name and returns its declared types.
  Status parseTerm(const Scope& scope, Term* term, std::vector<std::string>* types);
  /// @brief Parses the arguments of `atom` up to and including ')', checking
  ///        arity and types against `params`; `kind` is "predicate" or "function".
  Status parseAtomArgs(const Scope& scope, const std::vector<TypedName>& params,
                       const std::string& kind, AtomicFormula* atom);
  /// @brief Parses a predicate atom; the cursor is just after its '('.
  Status parsePredicateAtom(const Scope& scope, AtomicFormula* atom);
  /// @brief Parses a function term (f ...); the cursor is at its '(' (or at
  ///        the bare name of a 0-ary function, read with a warning).
  Status parseFunctionHead(const Scope& scope, AtomicFormula* head);
  /// @brief Reads the bare name of a 0-ary function at the cursor as (f), with a warning.
  void parseBareFunction(AtomicFormula* head);
  /// @brief Parses a numeric expression (number, ?duration, total-time,
  ///        function term or + - * / over them; a bare 0-ary function name
  ///        is read as its term, with a warning).
  Status parseExpression(const Scope& scope, Expression* e);
  /// @brief Parses a parenthesised condition.
  Status parseCondition(const Scope& scope, Condition* c);
  /// @brief Parses a condition whose '(' (`open`) was already consumed.
  Status parseConditionBody(const Scope& scope, const Token& open, Condition* c);

  // Durative actions and effects (domain_parser.cpp).

  /// @brief Parses a durative action's :condition into timed conditions.
  Status parseDurativeCondition(const Scope& scope, std::vector<TimedCondition>* out);
  /// @brief Parses "at start", "at end" or (unless `for_effect`) "over all".
  Status parseTimeSpec(bool for_effect, TimeSpec* time);
  /// @brief Parses an effect (literal, (not ...), (and ...) or numeric update)
  ///        and appends its parts, each stamped with `time`.
  Status parseEffect(const Scope& scope, TimeSpec time, std::vector<Effect>* out);
  /// @brief Parses a durative action's :effect into timed effects.
  Status parseDurativeEffect(const Scope& scope, std::vector<Effect>* out);
  /// @brief Parses a :duration constraint such as (= ?duration 10) or an (and ...) of them.
  Status parseDurationConstraint(const Scope& scope, std::vector<DurationConstraint>* out);

  // Problem sections (problem_parser.cpp).

  /// @brief Parses the :init section (ground atoms and (= (f ...) value)).
  Status parseInit(Problem* p);
  /// @brief Parses the :metric section.
  Status parseMetric(Problem* p);
};

}  // namespace detail
}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_PARSER_COMMON_H
