/**
 * @file plan_request.h
 * @brief The core planning facade: a typed plan request in, a PlanResult out.
 *
 * One request's sequence lives here and nowhere else: load or parse the
 * domain; take the start belief (a mean inside a wall is moved to the nearest
 * free pose within 3 σ); choose the region that stands for the robot's place
 * in the task state; check the roadmap edits against the world; load, parse
 * or generate the problem (goal regions, achieved facts); take the attachment
 * for the request's cost mode, seed and density from the cache; ground; set
 * the initial context; solve. The ROS plan service, the command-line tools
 * and the benches all call it.
 *
 * The attachment cache keeps one attachment per (cost mode, seed, density).
 * An attachment that can serve another cost mode on the same roadmap
 * (SemanticAttachment::withCostMode, e.g. belief_prm) shares its roadmap with
 * the entries of the other modes of the same seed and density.
 */
#ifndef MPTP_TASK_PLAN_REQUEST_H
#define MPTP_TASK_PLAN_REQUEST_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/roadmap_edit.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/task/temporal_planner.h"
#include "mptp/world/world.h"

namespace mptp {
namespace task {

/// @brief How a request is planned: the semantic-attachment search (the
///        paper's Algorithm 1), or the PETLON loop on the same attachment
///        (task-plan with optimistic costs, motion-plan the plan, replan with
///        the learned costs; petlon_loop.h).
enum class PlanStrategy { kAttachmentSearch, kPetlonLoop };
const char* planStrategyName(PlanStrategy s);
/// @brief "attachment_search", "petlon_loop"; kInputError listing the known names otherwise.
Result<PlanStrategy> parsePlanStrategy(const std::string& name);

/// @brief A ground fact, e.g. (collected c3).
struct FactAtom {
  std::string predicate;
  std::vector<std::string> args;
  /// @brief "(collected c3)".
  std::string toString() const;
  bool operator==(const FactAtom& o) const { return predicate == o.predicate && args == o.args; }
};
/// @brief Parses "(pred a b)" (names only, no variables); kInputError saying
///        what is wrong otherwise.
Result<FactAtom> parseFactAtom(const std::string& text);

/// @brief The attachment a facade plans with: a registry name, its
///        configuration file and KEY=VALUE overrides (attachment_config.h).
struct AttachmentSpec {
  std::string name;                    ///< "" = none (plain temporal PDDL)
  std::string config_file;             ///< "" = none
  std::vector<std::string> overrides;  ///< applied after the file
};

/// @brief Makes an attachment for `spec` (its overrides already complete) and
///        `cost_mode` ("" = the configuration's). The default makes it in
///        process from the registry; the ROS layer supplies one that calls
///        the motion service.
using AttachmentMaker =
    std::function<Result<std::unique_ptr<SemanticAttachment>>(const AttachmentSpec& spec, const std::string& cost_mode)>;

/// @brief What stays fixed across a facade's requests.
struct PlanningSetup {
  /// The world (goal regions, start beliefs, door edits are checked against
  /// it). "" = the attachment configuration's world_file, if it has one.
  std::string world_file;
  std::string domain_file;  ///< the domain of requests that give none ("" = none)
  AttachmentSpec attachment;
  AttachmentMaker maker;    ///< empty = in process
  /// At most this many (cost mode, seed, density) attachments are cached;
  /// making one more evicts the least recently used (its roadmap and memo
  /// go unless another entry shares them). >= 1.
  std::size_t max_cached_attachments = 8;
};

/// @brief One plan request.
struct PlanRequest {
  /// The domain: a path or the text itself (text wins); both empty = the
  /// setup's domain_file.
  std::string domain_path, domain_text;
  /// The problem: a path, the text itself, or goal regions of the world's
  /// own domain (office: cubicles to collect from; corridor: rooms to visit).
  std::string problem_path, problem_text;
  std::vector<std::string> goal_regions;
  /// Facts already achieved (with goal_regions only), e.g. (collected c3).
  std::vector<FactAtom> achieved;
  /// Plan from this belief (map frame) instead of the world's start.
  std::optional<Waypoint> start_belief;
  /// Edits in force from the start, for the whole plan.
  std::vector<RoadmapEdit> roadmap_edits;
  std::string cost_mode;  ///< "" = the configuration's
  int seed = -1;          ///< >= 0: roadmap and observation seed; < 0 = the configuration's
  double density = -1.0;  ///< > 0: roadmap density [samples/m²]; else the configuration's
  PlanStrategy strategy = PlanStrategy::kAttachmentSearch;
  /// Search mode, limits, heuristic, ... (initial_context is set by the facade).
  PlannerOptions search;
  /// Unset: the attachment configuration's `feasibility` key, else prune.
  std::optional<FeasibilityPolicy> feasibility;
};

/// @brief The core planning facade.
class PlanningFacade {
 public:
  /// @brief Loads the world (if any) and checks the setup; the attachments
  ///        are made on first use.
  static Result<std::unique_ptr<PlanningFacade>> create(PlanningSetup setup);

  /// @brief Plans `request`; never throws. Bad input is a kInputError result
  ///        whose message says what, where and why; the facade serves the
  ///        next request as before. The facade's own decisions (start region,
  ///        moved start) are in PlanResult::notes. Thread-safe: concurrent
  ///        calls (a service on several spinner threads) run one at a time,
  ///        since the cached attachments keep state (memo, roadmap) that a
  ///        search reads and writes.
  PlanResult plan(const PlanRequest& request);

  /// @brief The cached attachment for (cost mode, seed, density), made on
  ///        first use; nullptr value with an ok status when the setup has none.
  ///        Thread-safe as plan(); the attachment itself is not: use it while
  ///        no plan() runs. The pointer is valid until the next plan() or
  ///        attachment() call, which may evict it (max_cached_attachments).
  Result<SemanticAttachment*> attachment(const std::string& cost_mode = "", int seed = -1, double density = -1.0);

  /// @brief The world, or nullptr when the setup has none.
  const world::World* world() const { return world_ ? &*world_ : nullptr; }
  const std::string& worldFile() const { return world_file_; }
  const PlanningSetup& setup() const { return setup_; }
  /// @brief How many attachments the cache holds (<= max_cached_attachments).
  std::size_t cachedAttachmentCount() const { return cache_.size(); }

 private:
  explicit PlanningFacade(PlanningSetup setup) : setup_(std::move(setup)) {}
  Status startContext(const PlanRequest& req, GeometricContext* ctx, std::vector<std::string>* notes) const;
  /// attachment() with mutex_ held.
  /// With a `deadline`, an attachment made here (e.g. its roadmap built)
  /// stops at it with kTimeLimit and is not cached.
  Result<SemanticAttachment*> cachedAttachment(
      const std::string& cost_mode, int seed, double density,
      std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);
  PlanResult planLocked(const PlanRequest& request);

  PlanningSetup setup_;
  YAML::Node config_;  ///< the attachment configuration with the setup's overrides
  std::optional<world::World> world_;
  std::string world_file_;
  using Key = std::tuple<std::string, int, double>;
  std::map<Key, std::unique_ptr<SemanticAttachment>> cache_;
  std::map<Key, std::uint64_t> last_use_;  ///< cache_'s entries by their last use (a counter)
  std::uint64_t uses_ = 0;
  /// Records a use of `key` and evicts the least recently used other entries
  /// beyond max_cached_attachments.
  void touch(const Key& key);
  std::mutex mutex_;  ///< guards cache_ and every use of its attachments
};

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_PLAN_REQUEST_H
