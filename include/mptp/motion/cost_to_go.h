/**
 * @file cost_to_go.h
 * @brief Admissible cost-to-go tables for the belief search and the task
 *        planner's lower bounds (the paper's cost c = Mu·cu + MΣ·cΣ, §IV-C).
 *
 * Two ingredients, both independent of the belief a query starts from:
 *
 *  1. A prior-independent floor on tr(Σ) on arrival at every roadmap node
 *     (TraceFloor::nodeTrace). Whatever the belief Σ before an edge, the
 *     predicted covariance is P⁻ = FΣFᵀ + VWVᵀ ⪰ R = VWVᵀ, and the EKF update
 *     is monotone in the prior, so the posterior is ⪰ update(R) with the node's
 *     landmarks. R is evaluated at the nominal edge (from the neighbour's pose)
 *     with only the translation part of W (a2·δt², a3·δt², a2·δt², independent
 *     of headings), the landmark set is the one visible with every automatic
 *     door open (more updates only shrink Σ), the update runs in covariance
 *     (Kalman) form so a singular R is fine, and the minimum over the node's
 *     incoming edges is scaled by a safety factor (default 0.25) that covers
 *     the difference between the nominal poses and the EKF means at which the
 *     real Jacobians are evaluated. The test motion_lower_bound_test checks the
 *     resulting bounds against actual query costs over many random contexts.
 *
 *  2. A belief-dependent floor for landmark-free stretches (labelFloor): write
 *     Σ = [[P, c], [cᵀ, v]] (position block P, heading variance v). A
 *     prediction maps (p, θ) to (p + aθ + w_p, θ + w_θ) for some vector a (F's
 *     shear form, wherever it is linearised), so v never decreases and the
 *     Schur complement S = P − c cᵀ / v (the position covariance given θ) never
 *     decreases in the Loewner order; tr(Σ) = tr(S) + |c|²/v + v ≥ tr(S) + v.
 *     Hence at every node reached before the next node with a landmark, tr(Σ)
 *     ≥ labelFloor(Σ_now) = tr(S) + v. This is exact algebra, no approximation.
 *
 * CostToGo: a reverse Dijkstra from the goal nodes over the static roadmap plus
 * given extra edges, less the moves into blocked areas (KeepOut), with edge cost wlen·length + wsig·nodeTrace(head), its
 * shortest-path successors, and for every node the least number of
 * landmark-free nodes any path to a goal must visit before its first landmark
 * node (0-1 BFS). The admissible heuristic for a belief at node n is
 *   h(n, Σ) = dist[n] + wsig·clean_hops[n]·max(0, labelFloor(Σ) − maxCleanTrace).
 * With wsig = 0 (PETLON) dist is the exact shortest roadmap path.
 */
#ifndef MPTP_MOTION_COST_TO_GO_H
#define MPTP_MOTION_COST_TO_GO_H

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "mptp/motion/belief_propagation.h"
#include "mptp/motion/roadmap.h"

namespace mptp {
namespace motion {

struct ExtraEdge;

/**
 * @brief A disc that roadmap edges keep out of (a blocked area, inflated by
 *        the robot's radius and the roadmap's clearance margin).
 */
struct KeepOut {
  Eigen::Vector2d centre{0, 0};  ///< [m], map frame
  double radius = 0;             ///< [m], inflated
};

/**
 * @brief True if the straight move a -> b enters a keep-out disc: it passes
 *        closer than the radius to a centre, unless it starts inside that disc
 *        and leads away from its centre (the robot leaving the area it stands
 *        in). A move into a node inside a disc from outside always enters it.
 */
bool entersKeepOut(const std::vector<KeepOut>& keep_out, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// @brief Per-node lower bounds on tr(Σ) valid for any prior, and landmark flags.
class TraceFloor {
 public:
  /// The factor that scales the nominal floors (see the file comment).
  static constexpr double kDefaultSafety = 0.25;
  /// @brief Computes the floors of every node of `roadmap` (all automatic doors open).
  TraceFloor(const Roadmap& roadmap, const BeliefPropagator& propagator, double safety = kDefaultSafety);

  /// @brief Lower bound on tr(Σ) on arrival at node `id` over any edge from any prior.
  double nodeTrace(int id) const { return node_trace_[static_cast<size_t>(id)]; }
  /// @brief True if no landmark is detectable from node `id` even with every automatic door open.
  bool clean(int id) const { return clean_[static_cast<size_t>(id)] != 0; }
  /// @brief max nodeTrace over the clean nodes.
  double maxCleanTrace() const { return max_clean_trace_; }
  size_t size() const { return node_trace_.size(); }

  /// @brief tr(S) + v for Σ = [[P, c], [cᵀ, v]], S = P − c cᵀ/v (P if v <= 0): a
  ///        lower bound on tr(Σ) at every node reached before the next landmark node.
  static double labelFloor(const Eigen::Matrix3d& cov);

 private:
  std::vector<double> node_trace_;
  std::vector<char> clean_;
  double max_clean_trace_ = 0;
};

/// @brief Reverse-Dijkstra cost-to-go toward a goal set (see file comment).
struct CostToGo {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist;     ///< least wlen·length + wsig·Σ nodeTrace to a goal (+inf: unreachable)
  std::vector<int> next;        ///< successor on a least path (-1 at goals / unreachable)
  std::vector<int> next_extra;  ///< index of the extra edge to `next`, -1 for a static edge
  std::vector<int> clean_hops;  ///< least landmark-free nodes before the first landmark node or goal
  double wsig = 0;              ///< the trace weight the table was built with
  double max_clean_trace = 0;

  /// @brief Builds the table (deterministic: ties broken by node id), on the
  ///        roadmap and extra edges without the moves that enter `keep_out`.
  static CostToGo build(const Roadmap& roadmap, const TraceFloor& floor, const std::vector<int>& goals,
                        const std::vector<ExtraEdge>& extra, double wlen, double wsig,
                        const std::vector<KeepOut>& keep_out = {});

  /// @brief The admissible heuristic at node n for a belief with covariance `cov`.
  double h(int n, const Eigen::Matrix3d& cov) const {
    return h(n, TraceFloor::labelFloor(cov));
  }
  /// @brief As above from a precomputed labelFloor value.
  double h(int n, double label_floor) const {
    const size_t i = static_cast<size_t>(n);
    const double extra = label_floor * (1.0 - 1e-9) - max_clean_trace;
    return extra > 0 && clean_hops[i] > 0 ? dist[i] + wsig * clean_hops[i] * extra : dist[i];
  }
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_COST_TO_GO_H
