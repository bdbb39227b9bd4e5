/**
 * @file motion_context.h
 * @brief The geometric context of a task-search state (DESIGN.md §3,
 *        task::GeometricContext): where the robot is on the roadmap, its belief,
 *        and the roadmap edits in force (automatic doors opened by goto_door,
 *        paper §IV-C "Cost Function", last paragraph).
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

#include "mptp/belief/ekf.h"

namespace mptp {
namespace motion {

/// @brief Robot node, belief and open automatic doors of one search state.
struct MotionContext {
  int node = 0;                       ///< roadmap node the robot is at
  belief::Belief belief;              ///< (μ, Σ) there
  /// Automatic doors whose edge (between the door's two front nodes, see
  /// Roadmap::doorFrontNode) is currently in the roadmap. Added by a feasible
  /// goto_door, removed when a path traverses it.
  std::set<std::string> open_doors;

  /// @brief Exact equality: same node, bit-identical belief, same doors.
  bool operator==(const MotionContext& other) const;
  bool operator!=(const MotionContext& other) const { return !(*this == other); }
  /// @brief Stable 64-bit hash (FNV-1a/splitmix64 over the exact bytes).
  std::uint64_t hash() const;
};

/// @brief Hash functor for unordered containers.
struct MotionContextHash {
  std::size_t operator()(const MotionContext& c) const { return static_cast<std::size_t>(c.hash()); }
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_MOTION_CONTEXT_H
