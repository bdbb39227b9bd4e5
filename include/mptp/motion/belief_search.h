/**
 * @file belief_search.h
 * @brief Belief-space search on the roadmap from a start node with belief
 *        (μ, Σ) to the pose instantiations of a goal region (paper §IV-C,
 *        Algorithms 1 and 2), plus path evaluation (re-costing).
 *
 * Two searches over the same propagation (BeliefPropagator) and cost (cost.h):
 *  - greedy(): the paper's Algorithm 2, run toward every goal instantiation as
 *    Algorithm 1 does: at each node all neighbours are propagated and the one
 *    with the least c = (mode's step cost) + MG·cG is taken; a neighbour already
 *    on the path is never taken (the next best is, paper §IV-C). Where every
 *    neighbour has been visited (a dead end, where the paper's run fails) the
 *    run backs up to the previous node and takes its next best unvisited
 *    neighbour (depth first), so a run fails only if no path to its goal is
 *    left. The cheapest feasible of the runs is returned.
 *  - bestFirst(): a label-setting best-first search over (node, belief),
 *    ordered by f = g + h with the admissible h of cost_to_go.h: a reverse
 *    Dijkstra over the roadmap (and the context's extra edges) with edge cost
 *    Mu·length + MΣ·(prior-independent trace floor of the head node), plus
 *    MΣ·(landmark-free nodes ahead)·(the label's own trace floor) — for
 *    kSigmaEuclidean the same without the length term plus the least terminal
 *    cost. Beliefs of path prefixes are cached
 *    per query, so greedy's runs toward the goal instantiations and the labels
 *    share their EKF steps (results are bit-identical to propagating each).
 *    Where neither cost nor feasibility depends on Σ (PETLON, η unchecked) the
 *    search is the shortest roadmap path (exact Dijkstra, no greedy run) and
 *    only that path is propagated. A label is pruned if another label at the same node has
 *    no larger cost-so-far and a covariance no larger in the PSD order
 *    (Σ_other − Σ_this negative semidefinite; with dominance_epsilon ε > 0,
 *    Σ_other − Σ_this − ε·I and g_other − g_this − MΣ·ε — the shipped 0.02
 *    keeps office queries at tens of ms; ε = 0 is exact but intractable there).
 *    Where neither cost nor feasibility depends on Σ (PETLON, η unchecked)
 *    dominance is on g alone, i.e. plain A*. Otherwise greedy runs after the
 *    label search and the better answer is returned, so on the same roadmap and
 *    observations best_first is never costlier than greedy; a greedy run whose
 *    current prefix provably cannot be strictly cheaper than the label
 *    search's answer (prefix cost + h >= it) is abandoned, which leaves the
 *    minimum unchanged unless that run would have backed up past the prefix
 *    (a dead end below it) and then found a cheaper path elsewhere. Labels never revisit a node of
 *    their own path. Bounded by max_labels.
 * Blocked areas (SearchProblem::keep_out) remove the moves that enter them
 * from every search, the cost-to-go tables included (so h stays admissible
 * and PETLON's shortest path avoids them).
 * Feasibility (paper, Algorithm 1 and §IV-C): with enforce_eta a goal whose
 * trace exceeds η is infeasible; the cheapest feasible answer wins, and only if
 * none exists the cheapest infeasible one is returned, flagged.
 */
#ifndef MPTP_MOTION_BELIEF_SEARCH_H
#define MPTP_MOTION_BELIEF_SEARCH_H

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/common/status.h"
#include "mptp/motion/belief_propagation.h"
#include "mptp/motion/cost.h"
#include "mptp/motion/cost_to_go.h"
#include "mptp/motion/roadmap.h"

namespace mptp {
namespace motion {

/// @brief An edge added to the static roadmap by a search context (an opened door).
struct ExtraEdge {
  std::string door;  ///< the door it passes
  int a = -1, b = -1;
  double length = 0;  ///< [m]
};

/// @brief One node of a planned path with the belief on arrival there.
struct PathNode {
  int node = -1;
  Eigen::Vector3d pose{0, 0, 0};  ///< the roadmap node's pose [m, m, rad]
  belief::Belief belief;          ///< (μ, Σ) after the node's EKF update(s)
};

/// @brief Everything that determines a search's result.
struct SearchProblem {
  int start_node = 0;
  belief::Belief start_belief;
  std::vector<int> goal_nodes;          ///< pose instantiations of the goal
  std::vector<ExtraEdge> extra_edges;   ///< context edits (open door edges)
  std::set<std::string> open_doors;     ///< automatic doors open (line of sight)
  /// Blocked areas: no move (roadmap or extra edge) that enters one is used
  /// (entersKeepOut; a start inside may be left). Goal nodes inside are the
  /// caller's to drop.
  std::vector<KeepOut> keep_out;
  CostMode mode = CostMode::kMptp;
  CostWeights weights;
  double eta = std::numeric_limits<double>::infinity();  ///< [m² + rad²]
  bool enforce_eta = true;              ///< infeasible if tr(Σ_goal) > eta
  std::uint64_t noise_seed = 0;         ///< seed of the simulated observations
  long max_labels = 200000;             ///< best-first: labels created at most
  /// Best-first: relaxes dominance to g_o <= g + MΣ·ε and Σ_o <= Σ + ε·I
  /// [m² + rad²]; 0 = exact PSD dominance.
  double dominance_epsilon = 0.0;
  long max_greedy_steps = 0;            ///< greedy: steps per run (0: number of nodes)
  /// A search still running at this time stops (SearchOutcome::deadline_reached).
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// @brief The result of a search or of a path evaluation.
struct SearchOutcome {
  bool found = false;            ///< a path to a goal node exists in the result
  std::vector<PathNode> path;    ///< start .. goal
  double cost = std::numeric_limits<double>::infinity();
  double length = 0;             ///< cu, path length [m]
  double sum_trace = 0;          ///< cΣ, Σ tr(Σ) over the nodes after the start
  double goal_trace = std::numeric_limits<double>::quiet_NaN();
  bool feasible = false;
  std::string reason;            ///< why infeasible / not found, or "ok"
  int goal_node = -1;
  long predicts = 0, updates = 0;        ///< EKF steps
  long labels_expanded = 0, labels_generated = 0;
  bool limit_reached = false;            ///< best-first stopped at max_labels
  bool deadline_reached = false;         ///< stopped at SearchProblem::deadline: no answer
  std::vector<std::string> doors_traversed;  ///< extra edges used, in order
};

/// @brief True if a is a better answer than b: found, then feasible, then cheaper.
bool isBetter(const SearchOutcome& a, const SearchOutcome& b);

/// @brief True if B − A is positive semidefinite (A ≤ B in the Loewner order),
///        to a tolerance relative to the matrices' scale.
bool psdLessEqual(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

/// @brief The searches; holds references to the roadmap, propagator and
///        visibility cache. Thread-safe: concurrent queries each take their
///        own buffers, and the cost-to-go tables are cached under a lock.
class BeliefSearch {
 public:
  BeliefSearch(const Roadmap& roadmap, const BeliefPropagator& propagator, const NodeVisibility& visibility);
  ~BeliefSearch();

  /// @brief Algorithm 2 toward every goal node; the best run.
  SearchOutcome greedy(const SearchProblem& problem) const;
  /// @brief Best-first label search (see file comment), greedy as incumbent.
  SearchOutcome bestFirst(const SearchProblem& problem) const;
  /// @brief Propagates along a given node path (consecutive nodes must share a
  ///        roadmap or extra edge) and costs it under problem.mode; the last
  ///        node is the goal. kInputError for a broken path.
  Result<SearchOutcome> evaluate(const SearchProblem& problem, const std::vector<int>& nodes) const;

  /// @brief The prior-independent trace floors of the roadmap's nodes.
  const TraceFloor& traceFloor() const { return *floor_; }
  /**
   * @brief The cost-to-go table toward `goals` with the extra edges `extra`
   *        for `mode` (kMptp: Mu, MΣ; kPetlon: Mu, 0; kSigmaEuclidean: 0, MΣ;
   *        kEuclidean: 0, 0), without the moves into `keep_out`, cached per
   *        arguments (the reference stays valid for the object's lifetime).
   */
  const CostToGo& costToGo(const std::vector<int>& goals, const std::vector<ExtraEdge>& extra, CostMode mode,
                           const CostWeights& weights, const std::vector<KeepOut>& keep_out = {}) const;

 private:
  const Roadmap& roadmap_;
  const BeliefPropagator& propagator_;
  const NodeVisibility& visibility_;
  std::unique_ptr<TraceFloor> floor_;
  mutable std::mutex tables_mutex_;
  mutable std::map<std::string, std::unique_ptr<CostToGo>> tables_;

  struct Neighbour {
    int to;
    double length;
    int extra;  ///< index into extra_edges, or -1 for a static edge
  };
  struct PrefixCache;
  struct CacheStorage;
  struct StorageLease;
  /// Buffers of finished queries, reused by the next ones (a query holds one
  /// set while it runs; concurrent queries hold different sets).
  mutable std::mutex storage_mutex_;
  mutable std::vector<std::unique_ptr<CacheStorage>> spare_storage_;
  std::vector<Neighbour> neighbours(const SearchProblem& p, int node) const;
  void neighbours(const SearchProblem& p, int node, std::vector<Neighbour>* out) const;
  /// One greedy run; abandoned (not found) once its cost provably reaches `ub`.
  SearchOutcome greedyToward(const SearchProblem& p, int goal, PrefixCache* cache, const CostToGo& table,
                             double min_terminal, double ub) const;
  /// All greedy runs; a run that cannot be strictly cheaper than `ub` or than
  /// the best feasible run so far is abandoned (the best run is unchanged).
  SearchOutcome greedyWith(const SearchProblem& p, PrefixCache* cache, double ub) const;
  double minTerminal(const SearchProblem& p) const;
  bool shortestPath(const SearchProblem& p, SearchOutcome* out) const;
  void finish(const SearchProblem& p, SearchOutcome* out) const;
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_BELIEF_SEARCH_H
