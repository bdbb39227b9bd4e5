/**
 * @file belief_prm_attachment.h
 * @brief The belief-PRM motion module as the task planner's semantic
 *        attachment `belief_prm` (paper Algorithm 1, lines 4-18): it computes
 *        `external` (the motion cost) and `bound` (the goal trace), reads the
 *        trigger functions `triggered` and `expanded`, and keeps the robot's
 *        roadmap node, belief and opened doors in the GeometricContext.
 *        Its roadmap_edits are door names and blocked discs "blocked:X,Y,R"
 *        (motion_context.h); a malformed disc is an input error.
 *
 * Query mapping: among the action's trigger atoms with a non-zero value, the
 * last argument of the last one is the target. If it names an automatic door
 * the query is goto_door (plan to the door's front node, open it if
 * tr(Σ) <= η); otherwise it is a region and the query reaches it
 * (goto_region, goto_lift, goto_room, goto_room_via_door).
 *
 * Configuration (YAML; every key of config/belief_prm.yaml plus):
 *   world_file:  the world YAML (required)
 *   belief_file: the belief model YAML (default config/belief.yaml)
 * Relative paths are taken from the package's source directory.
 *
 * A context with roadmap_node = -1 (a plan asked from the robot's current
 * belief) starts at the roadmap node nearest to its mean that the robot can
 * reach in a straight line, with the given belief.
 */
#ifndef MPTP_MOTION_BELIEF_PRM_ATTACHMENT_H
#define MPTP_MOTION_BELIEF_PRM_ATTACHMENT_H

#include <memory>
#include <optional>
#include <string>

#include "mptp/motion/belief_prm.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace motion {

class BeliefPrmAttachment : public task::SemanticAttachment {
 public:
  std::string name() const override { return "belief_prm"; }
  std::set<std::string> indirectFunctions() const override { return {"external", "bound"}; }
  std::set<std::string> triggerFunctions() const override { return {"triggered", "expanded"}; }
  Status configure(const YAML::Node& config, const std::string& source) override;
  Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& query,
                                          const task::GeometricContext& in) override;
  task::AttachmentValues lowerBound(const task::AttachmentQuery& query) const override;
  task::GeometricContext initialContext() const override;
  /// @brief Hex digest of the roadmap (node poses, kinds, regions, edges) and
  ///        of the configuration's keys other than world_file and belief_file,
  ///        with the belief model file's text.
  std::string fingerprint() const override { return fingerprint_; }
  /// @brief For the cost modes that weigh Σ (mptp, sigma_euclidean): the
  ///        trace floor's safety factor (cost_to_go.h); "" for petlon and euclidean.
  std::string lowerBoundAssumption() const override;
  /// @brief BeliefPrm is thread-safe (belief_prm.h).
  bool concurrentEvaluate() const override { return true; }
  /// Covers the roadmap's construction (in configure) and every query.
  void setDeadline(std::optional<std::chrono::steady_clock::time_point> deadline) override {
    deadline_ = deadline;
    if (prm_) prm_->setDeadline(deadline);
  }
  /// @brief moves_compose, for the cost modes whose answers are exact
  ///        shortest paths (petlon: Dijkstra on the roadmap; euclidean: the
  ///        straight line). Not for mptp and sigma_euclidean: their answers come
  ///        from a bounded label search with ε-dominance and per-query
  ///        observations, and a direct move can cost far more than a detour
  ///        (office, seed 2, s -> c3: 155.6 direct, 101.8 through another
  ///        region; task_optimality_labels_test).
  bool movesCompose() const override;
  double beliefDominanceEpsilon() const override { return prm_ ? prm_->options().dominance_epsilon : 0.0; }
  /// @brief Shares this attachment's BeliefPrm (roadmap, memo, statistics)
  ///        and answers under `mode`.
  Result<std::unique_ptr<task::SemanticAttachment>> withCostMode(const std::string& mode) override;
  /// @brief The cost mode its queries use (the module's option unless set by withCostMode).
  CostMode costMode() const { return mode_ ? *mode_ : prm_->options().cost_mode; }

  /// @brief The module (configure() must have succeeded).
  BeliefPrm& module() { return *prm_; }
  const BeliefPrm& module() const { return *prm_; }
  const Roadmap& roadmap() const { return prm_->roadmap(); }

  /// @brief Conversions between the planner's and the module's contexts.
  task::GeometricContext toGeometric(const MotionContext& c) const;
  Result<MotionContext> toMotion(const task::GeometricContext& c) const;

 private:
  /// The target of a query and whether it is a door.
  Result<std::pair<std::string, bool>> target(const task::AttachmentQuery& q) const;
  std::shared_ptr<BeliefPrm> prm_;
  std::optional<CostMode> mode_;  ///< unset: the module's cost_mode option
  std::string source_;
  std::string fingerprint_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_BELIEF_PRM_ATTACHMENT_H
