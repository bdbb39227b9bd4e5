/**
 * @file cost.h
 * @brief Cost modes and weights of the belief-PRM (paper §IV-C "Cost
 *        Function", c = Mu·cu + MG·cG + MΣ·cΣ after Indelman et al. 2015, and
 *        §V-B "Plan Metrics": Euclidean, σ-Euclidean, PETLON and MPTP costs).
 *
 * For a roadmap path n0 (start), n1, ..., nk (goal) with beliefs b1..bk:
 *   cu = Σ_{i=1..k} |p_i − p_{i−1}|   nominal δtrans of each edge = path length [m]
 *   cΣ = Σ_{i=1..k} tr(Σ_i)           traces of the full 3×3 pose covariance at
 *                                     every node *after* the start [m² + rad²];
 *                                     the start belief is given, identical for
 *                                     all candidate paths, and not counted, so a
 *                                     zero-length answer (start already in the
 *                                     goal region) costs 0.
 *   cG(n) = |p_n − p_goal|            straight-line distance to the goal [m]
 *   c_euc = |p_goal − p_start|        straight-line start→goal distance [m]
 * Path costs per mode (cG is 0 at the goal and so never part of a path cost; it
 * guides greedy's choice and, as min(MG, Mu)·cG, is best-first's admissible
 * heuristic):
 *   kMptp            Mu·cu + MΣ·cΣ
 *   kPetlon          Mu·cu                           (shortest path)
 *   kSigmaEuclidean  M_euc·c_euc + MΣ·cΣ             (cΣ along the belief-search path)
 *   kEuclidean       c_euc to the nearest goal instantiation (no motion planning)
 */
#ifndef MPTP_MOTION_COST_H
#define MPTP_MOTION_COST_H

#include <string>

#include "mptp/common/status.h"

namespace mptp {
namespace motion {

/// @brief The four cost formulations of the paper's "Plan Metrics".
enum class CostMode { kMptp, kPetlon, kSigmaEuclidean, kEuclidean };

/// @brief The belief-space search used for a query.
enum class SearchAlgorithm {
  kGreedy,     ///< the paper's Algorithm 2, run toward every goal instantiation (Algorithm 1)
  kBestFirst,  ///< label-setting best-first search over (node, belief) with dominance pruning
};

/// @brief "mptp", "petlon", "sigma_euclidean", "euclidean".
const char* costModeName(CostMode mode);
/// @brief Inverse of costModeName; kInputError naming the accepted values.
Result<CostMode> parseCostMode(const std::string& name);
/// @brief "greedy", "best_first".
const char* searchAlgorithmName(SearchAlgorithm search);
Result<SearchAlgorithm> parseSearchAlgorithm(const std::string& name);

/// @brief Weights of c = Mu·cu + MG·cG + MΣ·cΣ (paper §IV-C) and M_euc (§V-B).
struct CostWeights {
  double mu = 1.0;      ///< Mu, per metre of control usage [1/m]
  double mg = 1.0;      ///< MG, per metre of distance to the goal [1/m]
  double msigma = 3.0;  ///< MΣ, per unit of covariance trace [1/(m² + rad²)]
  double meuc = 1.0;    ///< M_euc, per metre of straight-line distance (σ-Euclidean) [1/m]
};

/// @brief Whether the mode propagates beliefs (all but kEuclidean).
inline bool usesBeliefs(CostMode mode) { return mode != CostMode::kEuclidean; }

/**
 * @brief The additive part of a path's cost under `mode` (everything except the
 *        σ-Euclidean terminal term M_euc·c_euc): kMptp Mu·cu + MΣ·cΣ, kPetlon
 *        Mu·cu, kSigmaEuclidean MΣ·cΣ, kEuclidean 0.
 */
double additiveCost(CostMode mode, const CostWeights& w, double length, double sum_trace);

/// @brief The cost charged once the goal is reached: M_euc·c_euc for
///        kSigmaEuclidean, c_euc for kEuclidean, 0 otherwise.
double terminalCost(CostMode mode, const CostWeights& w, double euclid_start_goal);

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_COST_H
