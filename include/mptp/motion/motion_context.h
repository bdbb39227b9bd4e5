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

namespace mptp {
namespace motion {

/**
 * @brief A disc on the map that roadmap paths must keep clear of, e.g. another
 *        robot parked on the way (recorded by the executor when a step timed
 *        out behind it). In a task::GeometricContext's roadmap_edits it is the
 *        string "blocked:X,Y,R": centre (X, Y) and radius R in metres, map
 *        frame, e.g. "blocked:1.5,4.9,0.35" (parseBlockedEdit, formatBlockedEdit).
 *        BeliefPrm then uses no edge whose segment passes within R + robot
 *        radius + the roadmap's clearance_margin of the centre, and no goal
 *        node there (not even the start); a start node inside may only be
 *        left (moving away).
 */
struct BlockedDisc {
  double x = 0.0;       ///< centre [m], map frame
  double y = 0.0;       ///< centre [m], map frame
  double radius = 0.0;  ///< [m], > 0: the obstacle's own extent

  bool operator==(const BlockedDisc& o) const { return x == o.x && y == o.y && radius == o.radius; }
  bool operator<(const BlockedDisc& o) const {
    if (x != o.x) return x < o.x;
    if (y != o.y) return y < o.y;
    return radius < o.radius;
  }
};

/// @brief The prefix of a blocked-disc roadmap edit ("blocked:").
extern const char* const kBlockedEditPrefix;
/// @brief True if `edit` starts with "blocked:" (a disc, not a door name).
bool isBlockedEdit(const std::string& edit);
/**
 * @brief Parses "blocked:X,Y,R" (three finite decimal numbers, no spaces
 *        needed, R > 0). kInputError naming the edit, the field and why.
 */
Result<BlockedDisc> parseBlockedEdit(const std::string& edit);
/// @brief "blocked:X,Y,R" with the shortest decimal forms that parse back to
///        the same doubles (so a context survives a round trip bit-identically).
std::string formatBlockedEdit(const BlockedDisc& disc);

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
 *        door names and blocked discs; kInputError for a malformed "blocked:"
 *        edit (door names are checked by BeliefPrm against its world).
 */
Status splitRoadmapEdits(const std::set<std::string>& edits, std::set<std::string>* doors,
                         std::set<BlockedDisc>* blocked);
/// @brief The inverse: door names plus formatBlockedEdit of every disc.
std::set<std::string> joinRoadmapEdits(const std::set<std::string>& doors, const std::set<BlockedDisc>& blocked);

/// @brief Hash functor for unordered containers.
struct MotionContextHash {
  std::size_t operator()(const MotionContext& c) const { return static_cast<std::size_t>(c.hash()); }
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_MOTION_CONTEXT_H
