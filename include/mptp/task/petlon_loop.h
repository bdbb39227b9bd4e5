/**
 * @file petlon_loop.h
 * @brief PETLON as an algorithm (Lo, Zhang and Stone 2018, "PETLON: Planning
 *        Efficiently for Task-Level-Optimal Navigation"), on the same ground
 *        task, roadmap and attachment as the semantic-attachment search:
 *
 *        1. task-plan with optimistic action costs;
 *        2. motion-plan every action of the returned plan;
 *        3. replace the optimistic costs by the costs learned from the motion
 *           planner, and task-plan again;
 *        4. stop when every motion cost of the returned plan was already
 *           learned: no plan can then be cheaper, since every other plan's
 *           cost was estimated optimistically.
 *
 *        Optimistic costs are the attachment's lowerBound() (for belief_prm
 *        the roadmap's cost-to-go bound of the query's cost mode, which is
 *        never below the straight-line distance PETLON uses, and never above
 *        the motion cost: the loop needs no more rounds than with straight
 *        lines).
 *
 *        In belief space a move's cost depends on where the robot is and on
 *        its belief when it starts (the context), not on its two regions only,
 *        as PETLON's navigation costs do. A learned cost is therefore kept per
 *        (ground action, start context), and the plan of step 2 is motion-
 *        planned in sequence: each action from the context the previous one
 *        left. An action that starts from a context no motion query has
 *        produced is costed optimistically. With a context-free cost (e.g.
 *        the table attachment) this is exactly PETLON's per-action learning.
 *
 *        The result's status is the last task-planning round's: kOptimal when
 *        that search proved its plan optimal (the costs it used are then the
 *        motion planner's for every step of the plan and lower bounds for
 *        every other plan). SearchStats::loop_iterations counts the rounds and
 *        SearchStats::motion_queries the attachment's evaluations.
 */
#ifndef MPTP_TASK_PETLON_LOOP_H
#define MPTP_TASK_PETLON_LOOP_H

#include "mptp/pddl/grounding.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace task {

/**
 * @brief Runs the PETLON loop on `task` with `attachment` (the motion planner
 *        whose costs are learned). `options` are each round's search options;
 *        their time_limit (if > 0) bounds the whole loop, their
 *        initial_context is the first action's start context. Never throws.
 */
PlanResult planPetlonLoop(const pddl::GroundTask& task, SemanticAttachment& attachment, const PlannerOptions& options);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_PETLON_LOOP_H
