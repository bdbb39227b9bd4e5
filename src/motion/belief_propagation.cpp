#include "mptp/motion/belief_propagation.h"

#include <cmath>

#include "mptp/common/angles.h"
#include "mptp/common/stable_hash.h"

namespace mptp {
namespace motion {

BeliefPropagator::BeliefPropagator(const world::World& world, const belief::BeliefParams& params)
    : world_(world),
      params_(params),
      ekf_(belief::MotionModel(params.motion), belief::ObservationModel(params.observation)) {
  limits_.reserve(world.landmarks().size());
  for (const auto& lm : world.landmarks()) limits_.push_back(limitsFor(lm));
}

belief::SensingLimits BeliefPropagator::limitsFor(const world::Landmark& lm) const {
  return belief::limitsForTag(params_, lm.tag_size);
}

bool BeliefPropagator::canObserve(const Eigen::Vector3d& pose, const world::Landmark& lm,
                                  const world::DoorState& doors) const {
  return belief::isDetectable(limitsFor(lm), pose, Eigen::Vector2d(lm.x, lm.y), lm.yaw) &&
         world_.hasLineOfSight(pose.head<2>(), lm, doors);
}

std::vector<int> BeliefPropagator::observableLandmarks(const Eigen::Vector3d& pose,
                                                       const world::DoorState& doors) const {
  std::vector<int> out;
  const auto& lms = world_.landmarks();
  for (size_t i = 0; i < lms.size(); ++i) {
    const auto& lm = lms[i];
    if (!belief::isDetectable(limits_[i], pose, Eigen::Vector2d(lm.x, lm.y), lm.yaw)) continue;
    if (!world_.hasLineOfSight(pose.head<2>(), lm, doors)) continue;
    out.push_back(static_cast<int>(i));
  }
  return out;
}

Eigen::Vector3d BeliefPropagator::edgeControl(const belief::Belief& from, const Eigen::Vector3d& target) {
  return belief::MotionModel::controlBetween(from.mean, target);
}

belief::Belief BeliefPropagator::predictEdge(const belief::Belief& from, const Eigen::Vector3d& target,
                                             PropagationCounters* counters) const {
  if (counters) ++counters->predicts;
  return ekf_.predict(from, edgeControl(from, target));
}

Eigen::Vector2d BeliefPropagator::simulateObservation(const Eigen::Vector3d& node_pose, int landmark_index,
                                                      std::uint64_t noise_seed, int node) const {
  const auto& lm = world_.landmarks()[static_cast<size_t>(landmark_index)];
  const Eigen::Vector2d l(lm.x, lm.y);
  Eigen::Vector2d z = ekf_.observationModel().expected(node_pose, l);
  const Eigen::Matrix2d q =
      ekf_.observationModel().noiseCovariance(belief::ObservationModel::observe(node_pose, l)(0));
  const std::uint64_t key = StableHasher()
                                .u64(noise_seed)
                                .i64(node)
                                .i64(landmark_index)
                                .value();
  const Eigen::Vector2d n = keyedStandardNormal2(key);
  z(0) += std::sqrt(q(0, 0)) * n(0);
  z(1) = mptp::wrapAngle(z(1) + std::sqrt(q(1, 1)) * n(1));
  return z;
}

Result<belief::Belief> BeliefPropagator::updateAtNode(const belief::Belief& predicted,
                                                      const Eigen::Vector3d& node_pose, int node,
                                                      const std::vector<int>& landmarks,
                                                      std::uint64_t noise_seed,
                                                      PropagationCounters* counters) const {
  belief::Belief b = predicted;
  for (int li : landmarks) {
    const auto& lm = world_.landmarks()[static_cast<size_t>(li)];
    const Eigen::Vector2d z = simulateObservation(node_pose, li, noise_seed, node);
    auto post = ekf_.update(b, z, Eigen::Vector2d(lm.x, lm.y));
    if (!post) {
      if (post.status().code() == StatusCode::kInfeasible) continue;  // degenerate geometry
      return post.status();
    }
    if (counters) ++counters->updates;
    b = std::move(post).value();
  }
  return b;
}

Result<belief::Belief> BeliefPropagator::propagateEdge(const belief::Belief& from,
                                                       const Eigen::Vector3d& node_pose, int node,
                                                       const std::vector<int>& landmarks,
                                                       std::uint64_t noise_seed,
                                                       PropagationCounters* counters) const {
  return updateAtNode(predictEdge(from, node_pose, counters), node_pose, node, landmarks, noise_seed, counters);
}

// ---------------------------------------------------------------------------

NodeVisibility::NodeVisibility(const BeliefPropagator& propagator, const Roadmap& roadmap)
    : propagator_(propagator), roadmap_(roadmap) {
  const size_t n = roadmap_.nodes().size();
  closed_.resize(n);
  sensitive_node_.assign(n, 0);
  world::DoorState all_open;
  for (const auto& d : propagator_.world().doors())
    if (d.opening == world::Door::Opening::kAutomatic) all_open.open.insert(d.name);
  for (size_t id = 0; id < n; ++id) {
    const auto& pose = roadmap_.node(static_cast<int>(id)).pose;
    closed_[id] = propagator_.observableLandmarks(pose, world::DoorState{});
    sensitive_node_[id] = !all_open.open.empty() && propagator_.observableLandmarks(pose, all_open) != closed_[id];
  }
}

const std::vector<int>& NodeVisibility::observable(int id, const std::set<std::string>& open_doors) const {
  const size_t i = static_cast<size_t>(id);
  if (!sensitive_node_[i] || open_doors.empty()) return closed_[i];
  std::string key;
  for (const auto& d : open_doors) key += d + '\n';
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = sensitive_.find({id, key});
  if (it != sensitive_.end()) return it->second;
  world::DoorState doors;
  doors.open = open_doors;
  auto res = propagator_.observableLandmarks(roadmap_.node(id).pose, doors);
  return sensitive_.emplace(std::make_pair(id, key), std::move(res)).first->second;
}

}  // namespace motion
}  // namespace mptp
