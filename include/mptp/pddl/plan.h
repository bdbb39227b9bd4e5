/**
 * @file plan.h
 * @brief Temporal plans in the common text format:
 *        "0.000: (goto_region r s c1) [100.000]", ';' starts a comment;
 *        a classical action has no [duration].
 */
#ifndef MPTP_PDDL_PLAN_H
#define MPTP_PDDL_PLAN_H

#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/lexer.h"

namespace mptp {
namespace pddl {

struct PlanStep {
  double time = 0.0;
  std::string action;              ///< lower case
  std::vector<std::string> args;   ///< lower case
  bool has_duration = false;
  double duration = 0.0;
  SourceLocation loc;              ///< where the step starts in the plan file
  /// @brief "(goto_region r s c1)".
  std::string actionString() const;
  /// @brief "0.000: (goto_region r s c1) [100.000]" (numbers as printPlanNumber).
  std::string toString() const;
};

struct Plan {
  std::vector<PlanStep> steps;
};

/// @brief A time or duration of a plan with `decimals` decimals if that reads
///        back as `v` (to within min(1e-7, 1e-9 * max(1, |v|)), the rounding
///        noise of sums of times), else with the fewest more decimals that do, so that
///        the printed plan reads back as planned: 100 -> "100.000",
///        356.799988 -> "356.799988". Where the number read back needs
///        fewer decimals than `v` (20.777777777777779 -> "20.7777778", not
///        "20.77777778"), the shorter form is printed if it reads back to
///        within twice that tolerance, so that printing a plan read back
///        from a printed plan gives the same text.
std::string printPlanNumber(double v, int decimals = 3);

/// @brief Parses plan text; errors read "file:line:col: expected ..., found ...".
Result<Plan> parsePlan(const std::string& text, const std::string& file);
/// @brief Reads and parses a plan file.
Result<Plan> loadPlan(const std::string& path);
/// @brief The plan in the common format, one step per line.
std::string printPlan(const Plan& plan);

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_PLAN_H
