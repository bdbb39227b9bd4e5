/**
 * @file ast.h
 * @brief Abstract syntax of the supported PDDL 2.1 subset (see parser.h):
 *        typed STRIPS with negative preconditions and equality, durative
 *        actions with duration inequalities, numeric fluents and metrics.
 *
 * Equality operators compare content and ignore source locations and
 * warnings, so that parse -> print -> parse can be checked for equal results.
 */
#ifndef MPTP_PDDL_AST_H
#define MPTP_PDDL_AST_H

#include <string>
#include <vector>

#include "mptp/pddl/lexer.h"

namespace mptp {
namespace pddl {

/// @brief A name with its type: one type, or several for (either t1 t2 ...).
struct TypedName {
  std::string name;
  std::vector<std::string> types{"object"};
  SourceLocation loc;
  SourceLocation type_loc;  ///< where the type was written (loc if implicit)
};
bool operator==(const TypedName& a, const TypedName& b);

/// @brief A term: a ?variable or a constant/object name.
struct Term {
  std::string name;
  bool variable = false;
  SourceLocation loc;
};
bool operator==(const Term& a, const Term& b);

/// @brief (name arg1 ... argN): a predicate atom or a function head.
struct AtomicFormula {
  std::string name;
  std::vector<Term> args;
  SourceLocation loc;
};
bool operator==(const AtomicFormula& a, const AtomicFormula& b);

/// @brief A numeric expression.
struct Expression {
  enum class Kind { kNumber, kFunction, kDuration, kTotalTime, kAdd, kSub, kMul, kDiv, kNegate };
  Kind kind = Kind::kNumber;
  double number = 0.0;           ///< kNumber
  AtomicFormula function;        ///< kFunction
  std::vector<Expression> operands;  ///< binary ops: 2, kNegate: 1
  SourceLocation loc;
};
bool operator==(const Expression& a, const Expression& b);

enum class Comparison { kLess, kLessEqual, kEqual, kGreaterEqual, kGreater };
const char* comparisonSymbol(Comparison c);

/// @brief A goal description: conjunction, negation of a literal, atom,
///        term equality (= t1 t2) or numeric comparison.
struct Condition {
  enum class Kind { kAnd, kNot, kAtom, kEquality, kCompare };
  Kind kind = Kind::kAnd;
  std::vector<Condition> children;  ///< kAnd: conjuncts, kNot: exactly one
  AtomicFormula atom;               ///< kAtom; kEquality: name "=" and two args
  Comparison comparison = Comparison::kEqual;  ///< kCompare
  Expression lhs, rhs;                         ///< kCompare
  SourceLocation loc;
};
bool operator==(const Condition& a, const Condition& b);

/// @brief When a condition or effect of a durative action applies;
///        kNone for classical actions, goals and preconditions.
enum class TimeSpec { kNone, kAtStart, kOverAll, kAtEnd };
const char* timeSpecName(TimeSpec t);  ///< "at start", "over all", "at end", ""

struct TimedCondition {
  TimeSpec time = TimeSpec::kNone;
  Condition condition;
};
bool operator==(const TimedCondition& a, const TimedCondition& b);

enum class AssignOp { kAssign, kIncrease, kDecrease, kScaleUp, kScaleDown };
const char* assignOpName(AssignOp op);  ///< "assign", "increase", ...

/// @brief One literal or numeric effect, with its time point.
struct Effect {
  enum class Kind { kAdd, kDelete, kNumeric };
  Kind kind = Kind::kAdd;
  TimeSpec time = TimeSpec::kNone;
  AtomicFormula atom;  ///< the fact, or the function head for kNumeric
  AssignOp op = AssignOp::kAssign;
  Expression value;    ///< kNumeric
  SourceLocation loc;
};
bool operator==(const Effect& a, const Effect& b);

/// @brief (<= ?duration e), (>= ?duration e) or (= ?duration e).
struct DurationConstraint {
  Comparison comparison = Comparison::kEqual;
  Expression value;
  SourceLocation loc;
};
bool operator==(const DurationConstraint& a, const DurationConstraint& b);

/// @brief A classical (:action) or durative (:durative-action) schema.
/// Classical actions have one TimedCondition with TimeSpec::kNone (if any
/// precondition) and effects with TimeSpec::kNone.
struct Action {
  std::string name;
  bool durative = false;
  std::vector<TypedName> parameters;
  std::vector<DurationConstraint> duration;
  std::vector<TimedCondition> conditions;
  std::vector<Effect> effects;
  SourceLocation loc;
};
bool operator==(const Action& a, const Action& b);

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation loc;
};
bool operator==(const PredicateDecl& a, const PredicateDecl& b);

struct FunctionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation loc;
};
bool operator==(const FunctionDecl& a, const FunctionDecl& b);

/// @brief A parsed and checked domain.
struct Domain {
  std::string name;
  std::vector<std::string> requirements;  ///< as written, e.g. ":typing"
  /// Each type once, with its parent type(s): several parents where the
  /// type was declared more than once (multiple inheritance) or with
  /// (either ...); implicitly declared supertypes follow the declared types.
  std::vector<TypedName> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;
  SourceLocation loc;
  /// "file:line:col: message" for each place where the text strays from the
  /// PDDL 2.1 BNF but was read as VAL and the published domains read it
  /// (e.g. a 0-ary function written without parentheses).
  std::vector<std::string> warnings;

  const PredicateDecl* findPredicate(const std::string& name) const;
  const FunctionDecl* findFunction(const std::string& name) const;
  const Action* findAction(const std::string& name) const;
  /// @brief True if `sub` equals `super` or inherits from it (transitively,
  ///        through every parent of a type with several).
  bool isSubtype(const std::string& sub, const std::string& super) const;
  /// @brief True if some alternative of `super` accepts every alternative of `sub`.
  bool isCompatible(const std::vector<std::string>& sub, const std::vector<std::string>& super) const;
};
bool operator==(const Domain& a, const Domain& b);

struct NumericInit {
  AtomicFormula function;
  double value = 0.0;
  SourceLocation loc;
};
bool operator==(const NumericInit& a, const NumericInit& b);

struct Metric {
  bool present = false;
  bool minimize = true;
  Expression expression;
  SourceLocation loc;
};
bool operator==(const Metric& a, const Metric& b);

/// @brief A parsed problem, checked against its domain.
struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<AtomicFormula> init_facts;
  std::vector<NumericInit> init_values;
  bool has_goal = false;
  Condition goal;
  Metric metric;
  SourceLocation loc;
  /// "file:line:col: message" where the text strays from the BNF (see Domain::warnings).
  std::vector<std::string> warnings;
};
bool operator==(const Problem& a, const Problem& b);

#define MPTP_PDDL_NOT_EQUAL(T) \
  inline bool operator!=(const T& a, const T& b) { return !(a == b); }
MPTP_PDDL_NOT_EQUAL(TypedName)
MPTP_PDDL_NOT_EQUAL(Term)
MPTP_PDDL_NOT_EQUAL(AtomicFormula)
MPTP_PDDL_NOT_EQUAL(Expression)
MPTP_PDDL_NOT_EQUAL(Condition)
MPTP_PDDL_NOT_EQUAL(TimedCondition)
MPTP_PDDL_NOT_EQUAL(Effect)
MPTP_PDDL_NOT_EQUAL(DurationConstraint)
MPTP_PDDL_NOT_EQUAL(Action)
MPTP_PDDL_NOT_EQUAL(PredicateDecl)
MPTP_PDDL_NOT_EQUAL(FunctionDecl)
MPTP_PDDL_NOT_EQUAL(Domain)
MPTP_PDDL_NOT_EQUAL(NumericInit)
MPTP_PDDL_NOT_EQUAL(Metric)
MPTP_PDDL_NOT_EQUAL(Problem)
#undef MPTP_PDDL_NOT_EQUAL

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_AST_H
