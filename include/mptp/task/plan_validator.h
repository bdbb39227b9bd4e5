/**
 * @file plan_validator.h
 * @brief An independent plan validator for PDDL 2.1 temporal plans.
 *
 * Independent of the grounder and of any search: it instantiates the plan's
 * steps straight from the checked AST and keeps its own state (a set of
 * ground atoms and a map of numeric values). It checks, happening by
 * happening (happenings closer together than epsilon are simultaneous):
 *  - at-start / at-end conditions (and classical preconditions) in the state
 *    before the happening;
 *  - duration constraints, in the state where the action starts;
 *  - no conflicting simultaneous effects (PDDL 2.1 mutex: one event changes
 *    what another reads or changes; concurrent increase/decrease of the same
 *    variable commute and are allowed);
 *  - over-all invariants in every state strictly inside each interval;
 *  - the goal in the final state;
 * and computes the metric, with total-time = the plan's makespan.
 *
 * With a semantic attachment, each starting action whose at-start effects
 * set trigger atoms (or whose effects read indirect functions) is replayed
 * through the attachment: its trigger atoms take the values the start
 * effects give them, the attachment is evaluated from the current
 * GeometricContext, and its indirect values are what that action's effects
 * read. Nothing is copied from a planner.
 */
#ifndef MPTP_TASK_PLAN_VALIDATOR_H
#define MPTP_TASK_PLAN_VALIDATOR_H

#include <map>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/ast.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace task {

struct ValidatorOptions {
  /// Happenings closer together than this are simultaneous [s].
  double epsilon = 0.001;
  /// Tolerance on duration constraints [s].
  double duration_tolerance = 1e-6;
  /// Optional; not owned. Its declared functions default to 0.
  SemanticAttachment* attachment = nullptr;
  /// Where the robot starts, for the attachment.
  GeometricContext initial_context;
};

/// @brief What the validator computed for one step.
struct StepRecord {
  double start = 0.0, end = 0.0;
  bool attachment_called = false;
  std::map<std::string, double> indirect_values;  ///< as returned by the attachment
};

struct ValidationReport {
  bool valid = false;
  /// Index (0-based) of the first failing step, or -1 (goal failure, or valid).
  int failed_step = -1;
  std::string reason;            ///< empty when valid
  bool has_metric = false;
  double metric = 0.0;
  double makespan = 0.0;
  std::vector<StepRecord> steps;
  /// @brief "valid plan; metric 123.4; makespan 340" or the failure.
  std::string toString() const;
};

/// @brief Validates `plan`. An invalid plan is a report with valid = false;
///        a non-ok Result is an input error (e.g. the attachment's
///        configuration lacks a pair the plan needs).
Result<ValidationReport> validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                                      const pddl::Plan& plan, const ValidatorOptions& options = {});

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_PLAN_VALIDATOR_H
