/**
 * @file transit_pruning.h
 * @brief Finds the ground "moves into a transit fact": actions whose only
 *        effect is to reach a fact where nothing can happen but leaving again
 *        (in the office domain, goto_region into a cubicle with no document).
 *
 * A fact f is a transit fact if it is not in the goal, no action needs it to
 * persist (over all / at end) or to be false, and every action that needs it
 * at start deletes it at start (a consumer "leaves" f). A ground action A is a
 * move into f if, apart from numeric effects on ignorable variables (trigger
 * variables, metric accumulators), it deletes exactly its at-start "origin"
 * facts O_A at start and adds exactly f at end. It is prunable if for every
 * consumer B of f either A;B returns to the origin (B adds exactly O_A and
 * deletes only f), or a bypass C exists: same schema as B, at-start facts
 * (B's − f) ∪ O_A, negative conditions those of B not in O_A, B's numeric
 * conditions, B's persistent conditions, the same adds as B, deletes
 * O_A ∪ (B's − f), and B's numeric effects on non-ignorable variables.
 *
 * Any plan then maps to one without the prunable actions whose facts and
 * non-ignorable numeric values are the same at every remaining step: a chain
 * of moves through transit facts collapses, move by move, into the bypass
 * from its origin (induction over the chain), a cycle back to the origin
 * drops out, and a trailing move into a transit fact cannot be needed by the
 * goal. The plan's cost does not rise if and only if a direct move never costs
 * more than a detour through a transit region and is feasible whenever the
 * detour is — a property of the cost module (SemanticAttachment::movesCompose),
 * not of the domain; the planner prunes only when the module claims it.
 */
#ifndef MPTP_TASK_TRANSIT_PRUNING_H
#define MPTP_TASK_TRANSIT_PRUNING_H

#include <vector>

#include "mptp/pddl/grounding.h"

namespace mptp {
namespace task {

/**
 * @brief Ground action ids that are prunable moves into transit facts (see
 *        file comment), sorted. `ignorable[v]` marks numeric variables whose
 *        values never affect applicability (trigger variables, accumulators
 *        read only by the metric). Empty if the metric reads total-time.
 */
std::vector<int> transitMoves(const pddl::GroundTask& task, const std::vector<char>& ignorable);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_TRANSIT_PRUNING_H
