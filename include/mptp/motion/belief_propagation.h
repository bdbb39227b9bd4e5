/**
 * @file belief_propagation.h
 * @brief Belief propagation along one roadmap edge, as the paper does it
 *        (§IV-B "Motion Planning", Algorithm 2 lines 3-6):
 *
 *   1. the edge is ONE control u = (δrot1, δtrans, δrot2), the straight-line
 *      control from the current belief mean to the next node's pose
 *      (MotionModel::controlBetween), and ONE EKF prediction (eq:predict).
 *      The paper's W grows with δ², so splitting an edge into several
 *      predictions would silently shrink its noise;
 *   2. on reaching the node, one EKF update (eq:update) per landmark that the
 *      camera can detect from the node's pose: within range (each landmark's
 *      own range_max = fx·tag_size/min_tag_pixels, i.e. the camera-derived
 *      limit scaled by that tag's size), inside the field of view, facing the
 *      robot within the maximum viewing angle (belief::SensingLimits), and in
 *      line of sight (world::World::hasLineOfSight, closed doors block it);
 *   3. the future observation is simulated, not assumed maximum-likelihood:
 *      z = h(x, l) + v with x the node's pose (the nominal position the robot
 *      drives to) and v ~ N(0, Q(r)) drawn from keyedStandardNormal2 of a key
 *      mixing the query's noise seed, the node id and the landmark index, so a
 *      node's simulated observation does not depend on the order in which a
 *      search visits it (paths and re-costings are reproducible).
 */
#ifndef MPTP_MOTION_BELIEF_PROPAGATION_H
#define MPTP_MOTION_BELIEF_PROPAGATION_H

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/belief/params.h"
#include "mptp/common/status.h"
#include "mptp/motion/roadmap.h"
#include "mptp/world/world.h"

namespace mptp {
namespace motion {

/// @brief EKF work done, for reporting.
struct PropagationCounters {
  long predicts = 0;
  long updates = 0;
};

/// @brief Predicts and updates beliefs on a world with the paper's models.
class BeliefPropagator {
 public:
  /// Keeps a reference to `world`: it must outlive the propagator.
  BeliefPropagator(const world::World& world, const belief::BeliefParams& params);

  /// @brief The camera's sensing limits for one landmark: belief::limitsForTag
  ///        for its tag size.
  belief::SensingLimits limitsFor(const world::Landmark& lm) const;

  /// @brief Whether a robot at `pose` detects landmark `lm` (range, FoV,
  ///        viewing angle with its own limits, and line of sight under `doors`).
  bool canObserve(const Eigen::Vector3d& pose, const world::Landmark& lm,
                  const world::DoorState& doors) const;

  /// @brief Indices (into world.landmarks()) of the landmarks detectable from `pose`.
  std::vector<int> observableLandmarks(const Eigen::Vector3d& pose, const world::DoorState& doors) const;

  /// @brief The edge's single control from the belief mean to `target`.
  static Eigen::Vector3d edgeControl(const belief::Belief& from, const Eigen::Vector3d& target);

  /// @brief One EKF prediction through edgeControl(from, target) (eq:predict).
  belief::Belief predictEdge(const belief::Belief& from, const Eigen::Vector3d& target,
                             PropagationCounters* counters = nullptr) const;

  /// @brief The simulated measurement of landmark `landmark_index` from the
  ///        node pose: h(node_pose, l) + v, v ~ N(0, Q(r)) keyed by
  ///        (noise_seed, node, landmark_index).
  Eigen::Vector2d simulateObservation(const Eigen::Vector3d& node_pose, int landmark_index,
                                      std::uint64_t noise_seed, int node) const;

  /**
   * @brief One EKF update per listed landmark (eq:update), in the given order,
   *        with simulated observations. A landmark whose update is degenerate
   *        (robot on the tag) is skipped; other EKF failures are returned.
   */
  Result<belief::Belief> updateAtNode(const belief::Belief& predicted, const Eigen::Vector3d& node_pose,
                                      int node, const std::vector<int>& landmarks,
                                      std::uint64_t noise_seed, PropagationCounters* counters = nullptr) const;

  /// @brief predictEdge then updateAtNode: the belief on arrival at `node`.
  Result<belief::Belief> propagateEdge(const belief::Belief& from, const Eigen::Vector3d& node_pose, int node,
                                       const std::vector<int>& landmarks, std::uint64_t noise_seed,
                                       PropagationCounters* counters = nullptr) const;

  const belief::Ekf& ekf() const { return ekf_; }
  const world::World& world() const { return world_; }

 private:
  const world::World& world_;
  belief::BeliefParams params_;
  belief::Ekf ekf_;
  std::vector<belief::SensingLimits> limits_;  ///< per landmark
};

/**
 * @brief The detectable landmarks of every roadmap node: computed for every
 *        node at construction for the static door state (automatic doors
 *        closed) and, for the few nodes whose view an automatic door can
 *        change, per set of open automatic doors when first asked.
 *        observable() is thread-safe: the static lists are read-only after
 *        construction, the door-dependent ones are cached under a lock.
 */
class NodeVisibility {
 public:
  NodeVisibility(const BeliefPropagator& propagator, const Roadmap& roadmap);
  /// @brief Landmarks detectable from node `id` when the automatic doors in
  ///        `open_doors` are open (human-opened doors count as open). The
  ///        reference stays valid for the object's lifetime.
  const std::vector<int>& observable(int id, const std::set<std::string>& open_doors) const;

 private:
  const BeliefPropagator& propagator_;
  const Roadmap& roadmap_;
  std::vector<std::vector<int>> closed_;     ///< per node, automatic doors closed
  std::vector<char> sensitive_node_;         ///< per node: an automatic door can change its view
  mutable std::mutex mutex_;                 ///< guards sensitive_
  mutable std::map<std::pair<int, std::string>, std::vector<int>> sensitive_;
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_BELIEF_PROPAGATION_H
