/**
 * @file motion_context.h
 * @brief The geometric context of a task-search state (DESIGN.md §3,
 *        task::GeometricContext): where the robot is on the roadmap, its belief,
 *        and the roadmap edits in force (automatic doors opened by goto_door,
 *        paper §IV-C "Cost Function", last paragraph) and the areas found
 *        blocked during execution (a robot parked in a doorway).
 *
 *        A plain value type: equality is exact (bitwise on the belief's
 *        doubles) and hash() is stable across processes, so task-search nodes
 *        can be deduplicated and sibling branches never see each other's edits.
 */
#ifndef MPTP_MOTION_MOTION_CONTEXT_H
#define MPTP_MOTION_MOTION_CONTEXT_H

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/common/status.h"
#include "mptp/task/roadmap_edit.h"

namespace mptp {
namespace motion {

/// The blocked disc and its one parser and formatter live with the typed
/// roadmap edits (task/roadmap_edit.h). BeliefPrm uses no edge whose segment
/// passes within R + robot radius + the roadmap's clearance_margin of a
/// disc's centre, and no goal node there (not even the start); a start node
/// inside may only be left (moving away).
using task::BlockedDisc;
using task::formatBlockedEdit;
using task::isBlockedEdit;
using task::kBlockedEditPrefix;
using task::parseBlockedEdit;
using task::RoadmapEdit;

/// @brief Robot node, belief and open automatic doors of one search state.
struct MotionContext {
  int node = 0;                       ///< roadmap node the robot is at
  belief::Belief belief;              ///< (μ, Σ) there
  /// Automatic doors whose edge (between the door's two front nodes, see
  /// Roadmap::doorFrontNode) is currently in the roadmap. Added by a feasible
  /// goto_door, removed when a path traverses it.
  std::set<std::string> open_doors;
  /// Blocked discs in force (for the whole plan: successors keep them).
  std::set<BlockedDisc> blocked;

  /// @brief Exact equality: same node, bit-identical belief, same doors and blocks.
  bool operator==(const MotionContext& other) const;
  bool operator!=(const MotionContext& other) const { return !(*this == other); }
  /// @brief Stable 64-bit hash (FNV-1a/splitmix64 over the exact bytes).
  std::uint64_t hash() const;
};

/**
 * @brief Splits roadmap edits (task::GeometricContext::roadmap_edits) into
 *        door names and blocked discs; kInputError for a door without a name
 *        or a disc whose centre is not finite or whose radius is not finite
 *        and > 0 (door names are checked by BeliefPrm against its world).
 */
Status splitRoadmapEdits(const std::set<task::RoadmapEdit>& edits, std::set<std::string>* doors,
                         std::set<BlockedDisc>* blocked);
/// @brief The inverse: one kOpenDoor edit per door, one kBlockedDisc per disc.
std::set<task::RoadmapEdit> joinRoadmapEdits(const std::set<std::string>& doors,
                                             const std::set<BlockedDisc>& blocked);

/// @brief Hash functor for unordered containers.
struct MotionContextHash {
  std::size_t operator()(const MotionContext& c) const { return static_cast<std::size_t>(c.hash()); }
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_MOTION_CONTEXT_H
