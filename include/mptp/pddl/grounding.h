/**
 * @file grounding.h
 * @brief Grounding with relaxed reachability pruning: the compact ground task
 *        a forward temporal search works on.
 *
 * Static predicates (never changed by an effect) are evaluated at grounding
 * time and vanish from the task; so do numeric conditions over static
 * functions (e.g. (> (get ?r) 0)), which prune ground actions exactly. The
 * remaining actions are kept if they are reachable in the delete-relaxation
 * over facts: an action starts once its positive at-start facts are
 * reachable, and ends once its over-all and at-end facts are (its own
 * at-start effects count). Numeric fluents are kept, not relaxed away: numeric
 * conditions over changing functions are assumed satisfiable.
 *
 * Functions declared by a semantic attachment (GroundingOptions) get the role
 * kIndirect or kTrigger, default to 0 in every ground instance, and are never
 * folded into constants.
 *
 * A function that no init entry defines, no effect changes and no attachment
 * declares can never have a value: it is an input error if the goal, the
 * metric or a ground action that survives static pruning reads it (an
 * attachment is probably missing), and a warning (GroundTask::warnings) if
 * static facts rule out every ground action that reads it.
 */
#ifndef MPTP_PDDL_GROUNDING_H
#define MPTP_PDDL_GROUNDING_H

#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/ast.h"

namespace mptp {
namespace pddl {

/// @brief A numeric expression over variable ids, as a small tree stored in
///        a flat vector (node 0 is the root; children have larger indices).
struct NumericExpr {
  enum class Op : std::uint8_t { kConst, kVar, kDuration, kTotalTime, kAdd, kSub, kMul, kDiv, kNeg };
  struct Node {
    Op op = Op::kConst;
    double value = 0.0;  ///< kConst
    int var = -1;        ///< kVar: numeric variable id
    int lhs = -1, rhs = -1;  ///< child node indices (kNeg uses lhs)
  };
  std::vector<Node> nodes;

  /// @brief Value given the numeric state, the action's duration and the
  ///        plan's total time (NaN propagates: an undefined variable gives NaN).
  double evaluate(const std::vector<double>& vars, double duration = 0.0,
                  double total_time = std::numeric_limits<double>::quiet_NaN()) const;
  /// @brief True if the expression reads variable `var`.
  bool reads(int var) const;
  bool isConstant() const { return nodes.size() == 1 && nodes[0].op == Op::kConst; }
  /// @brief Variable ids read, in node order.
  std::vector<int> variables() const;
  static NumericExpr constant(double v);
};

/// @brief Comparison of a ground numeric condition (kNotEqual arises from (not (= a b))).
enum class GroundComparison : std::uint8_t { kLess, kLessEqual, kEqual, kNotEqual, kGreaterEqual, kGreater };
bool compare(double lhs, GroundComparison cmp, double rhs);
const char* groundComparisonSymbol(GroundComparison cmp);

struct NumericCondition {
  NumericExpr lhs;
  GroundComparison comparison = GroundComparison::kEqual;
  NumericExpr rhs;
};

/// @brief A conjunction of fact literals and numeric comparisons.
struct GroundCondition {
  std::vector<int> positive;  ///< fact ids that must hold
  std::vector<int> negative;  ///< fact ids that must not hold
  std::vector<NumericCondition> numeric;
  bool empty() const { return positive.empty() && negative.empty() && numeric.empty(); }
};

struct NumericEffect {
  AssignOp op = AssignOp::kAssign;
  int var = -1;
  NumericExpr value;
  /// True if `value` reads an indirect (attachment-computed) function.
  bool uses_indirect = false;
};

/// @brief Effects at one time point: deletes are applied before adds.
struct GroundEffects {
  std::vector<int> add;
  std::vector<int> del;
  std::vector<NumericEffect> numeric;
  bool empty() const { return add.empty() && del.empty() && numeric.empty(); }
};

/// @brief lower/upper/equal bound on ?duration, evaluated in the start state.
struct GroundDurationConstraint {
  GroundComparison comparison = GroundComparison::kEqual;  ///< kEqual, kLessEqual or kGreaterEqual
  NumericExpr value;
};

/// @brief One ground (durative or classical) action.
struct GroundAction {
  int schema = -1;                 ///< index into Domain::actions
  std::string name;                ///< schema name
  std::vector<std::string> args;   ///< object names
  bool durative = false;
  std::vector<GroundDurationConstraint> duration;
  GroundCondition at_start, over_all, at_end;  ///< classical actions use at_start only
  GroundEffects start_effects, end_effects;    ///< classical actions use start_effects only
  /// Trigger variables this action's at-start effects set (the atoms an
  /// attachment is called with), e.g. (triggered s c1).
  std::vector<int> trigger_vars;
  /// True if some numeric effect reads an indirect function: the attachment
  /// must be evaluated when this action starts.
  bool uses_attachment = false;
  /// @brief "(goto_region r s c1)".
  std::string toString() const;
};

/// @brief The role of a numeric variable.
enum class VariableRole : std::uint8_t { kDirect, kIndirect, kTrigger };

struct NumericVariable {
  std::string function;
  std::vector<std::string> args;
  VariableRole role = VariableRole::kDirect;
  /// @brief "(triggered s c1)".
  std::string toString() const;
};

struct GroundMetric {
  bool present = false;
  bool minimize = true;
  NumericExpr expression;  ///< may contain Op::kTotalTime
};

/// @brief Sizes before and after pruning (what the grounder reports).
struct GroundingStats {
  std::size_t candidate_actions = 0;   ///< type-correct bindings enumerated
  std::size_t static_pruned = 0;       ///< removed by static facts / static numeric conditions
  std::size_t unreachable_pruned = 0;  ///< removed by relaxed reachability
  std::size_t facts = 0, variables = 0, actions = 0;
};

/// @brief The compact ground task.
struct GroundTask {
  std::vector<std::string> facts;       ///< fact id -> "(robot_in r s)"
  std::vector<int> initial_facts;       ///< ids of facts true initially (sorted)
  std::vector<NumericVariable> variables;
  std::vector<double> initial_values;   ///< NaN = undefined
  std::vector<GroundAction> actions;
  GroundCondition goal;
  bool goal_relaxed_reachable = true;   ///< false: no plan can exist
  GroundMetric metric;
  GroundingStats stats;
  /// "file:line:col: message": e.g. a function that can never have a value,
  /// read only by actions that static facts rule out (not an error).
  std::vector<std::string> warnings;

  std::unordered_map<std::string, int> fact_index;    ///< name -> id
  std::unordered_map<std::string, int> var_index;     ///< name -> id
  std::unordered_map<std::string, int> action_index;  ///< "(name args)" -> id

  int findFact(const std::string& name) const;
  int findVariable(const std::string& name) const;
  int findAction(const std::string& name) const;
};

/// @brief What the grounder needs to know about a semantic attachment.
struct GroundingOptions {
  std::set<std::string> indirect_functions;  ///< e.g. {"external", "bound"}
  std::set<std::string> trigger_functions;   ///< e.g. {"triggered", "expanded"}
  bool prune_unreachable = true;
  /// Memory the ground candidates may take [MB]; 0 = no limit. Grounding
  /// stops with kMemoryLimit, saying which action and what it estimates,
  /// once the candidates kept so far, or the bindings an action's parameters
  /// still have to enumerate, would exceed it.
  double memory_limit_mb = 0.0;
  /// Grounding stops with kTimeLimit past this instant (max() = never).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// @brief Grounds a checked domain and problem.
Result<GroundTask> ground(const Domain& domain, const Problem& problem,
                          const GroundingOptions& options = {});

/// @brief "facts 41, numeric variables 126, actions 130 (candidates 261, ...)".
std::string describeCounts(const GroundTask& task);

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_GROUNDING_H
