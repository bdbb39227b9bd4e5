/**
 * @file belief_prm.h
 * @brief The belief-PRM motion module of MPTP (paper §IV-B, §IV-C, Algorithms
 *        1 and 2): owns the world, the roadmap, the belief parameters and the
 *        options, and answers the motion queries of the navigation actions
 *        (goto_region / goto_room / goto_lift and goto_door) from a
 *        MotionContext. ROS-free; the task-planner's semantic attachment and the
 *        ROS nodes wrap it.
 *
 *  - goto_region(region): belief-space search from ctx.node with ctx.belief to
 *    every pose instantiation of the region, on the static roadmap plus the
 *    edges of ctx.open_doors; the cheapest feasible answer (Algorithm 1 lines
 *    9-15). η (office: 3 m²) is checked on the goal trace when eta_at_goal
 *    applies. Doors whose edge the path traverses are closed again in the
 *    successor context (paper: "the newly added edge is removed").
 *  - goto_door(door): plan to the front node of an automatic door on the
 *    robot's side; feasible iff the trace there is <= η (corridor: 0.75 m²);
 *    then the successor context opens the door, i.e. adds the edge between its
 *    two front nodes.
 *  - Blocked discs in the context (MotionContext::blocked, "blocked:X,Y,R"
 *    roadmap edits) remove every roadmap and door edge that passes within
 *    R + robot radius + clearance_margin of their centre (a start node inside
 *    may only be left, moving away) and every goal node that close (the
 *    start node too: a door whose front node is blocked is not opened); if no
 *    goal is left the answer is infeasible, with the reason. goto_door is
 *    infeasible too when the edge through the door passes a disc.
 *    Successor contexts keep the discs. Lower bounds ignore them (admissible).
 * Answers are deterministic: the simulated observations are seeded by a stable
 * hash of the query's inputs (query kind, start node, belief bits, target,
 * cost mode, open doors, blocked discs, observation_seed), and answers are memoised on
 * everything that determines them.
 * Thread-safe: query() and the lower bounds may be called from several threads
 * at once (the planner's --threads); an answer does not depend on which
 * thread computes it or on what was asked before, only on its inputs.
 */
#ifndef MPTP_MOTION_BELIEF_PRM_H
#define MPTP_MOTION_BELIEF_PRM_H

#include <cstdint>
#include <map>
#include <chrono>
#include <list>
#include <memory>
#include <unordered_map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/belief/params.h"
#include "mptp/common/status.h"
#include "mptp/motion/belief_prm_options.h"
#include "mptp/motion/belief_propagation.h"
#include "mptp/motion/belief_search.h"
#include "mptp/motion/cost.h"
#include "mptp/motion/motion_context.h"
#include "mptp/motion/roadmap.h"
#include "mptp/world/world.h"

namespace mptp {
namespace motion {

/// @brief The kinds of motion query (paper: A_s = {goto_region, goto_lift, goto_room, goto_door}).
enum class ActionKind {
  kGotoRegion,  ///< goto_region, goto_room, goto_lift: reach a region
  kGotoDoor,    ///< goto_door: reach the front node of an automatic door, open it
};
const char* actionKindName(ActionKind kind);
/// @brief Accepts goto_region, goto_room, goto_lift (-> kGotoRegion) and goto_door.
Result<ActionKind> parseActionKind(const std::string& name);

/// @brief One motion query; unset optionals take the module's options.
struct MotionQuery {
  ActionKind kind = ActionKind::kGotoRegion;
  std::string target;                     ///< region name, or door name for kGotoDoor
  std::optional<CostMode> mode;
  std::optional<SearchAlgorithm> search;
  std::optional<bool> enforce_eta;        ///< kGotoRegion only (kGotoDoor always checks η)
};

/// @brief The answer to a motion query.
struct MotionAnswer {
  MotionQuery query;                      ///< with every optional resolved
  MotionContext start;                    ///< the context queried from
  bool found = false;                     ///< a path to the target exists
  double cost = 0;                        ///< under query.mode (cost.h)
  std::vector<PathNode> path;             ///< node ids, poses, (μ, Σ) at every node
  double path_length = 0;                 ///< [m]
  double sum_trace = 0;                   ///< cΣ [m² + rad²]
  double goal_trace = 0;                  ///< tr(Σ) at the goal node [m² + rad²]
  double eta = 0;                         ///< the budget checked (+inf: none)
  bool feasible = false;
  std::string reason;                     ///< "ok" or why not
  int goal_node = -1;
  long ekf_predicts = 0, ekf_updates = 0;
  long labels_expanded = 0, labels_generated = 0;
  bool label_limit_reached = false;
  std::vector<std::string> doors_traversed;
  std::uint64_t noise_seed = 0;           ///< seed of the simulated observations
  bool memo_hit = false;                  ///< served from the memo
  MotionContext successor;                ///< the context after the action (== start if !found)
};

/// @brief The belief-PRM module.
class BeliefPrm {
 public:
  /**
   * @brief Loads the world, the belief parameters and the options (with
   *        `overrides`, see loadBeliefPrmOptions) and builds the roadmap.
   *        Errors name the file and key.
   */
  static Result<std::unique_ptr<BeliefPrm>> create(const std::string& world_yaml, const std::string& belief_yaml,
                                                   const std::string& belief_prm_yaml,
                                                   const std::map<std::string, std::string>& overrides = {});
  /// @brief Builds the roadmap on an already loaded world.
  static Result<std::unique_ptr<BeliefPrm>> create(world::World world, belief::BeliefParams params,
                                                   BeliefPrmOptions options);

  BeliefPrm(const BeliefPrm&) = delete;
  BeliefPrm& operator=(const BeliefPrm&) = delete;

  /// @brief The robot at roadmap node 0 with the world's start belief, all doors closed.
  MotionContext initialContext() const;

  /// @brief Answers a motion query from `ctx` (memoised). kNotFound for an
  ///        unknown region/door, kInputError for an invalid context or a door
  ///        that is not automatic. Infeasibility is an answer, not an error.
  Result<MotionAnswer> query(const MotionContext& ctx, const MotionQuery& q);
  Result<MotionAnswer> gotoRegion(const MotionContext& ctx, const std::string& region,
                                  std::optional<CostMode> mode = std::nullopt);
  Result<MotionAnswer> gotoDoor(const MotionContext& ctx, const std::string& door,
                                std::optional<CostMode> mode = std::nullopt);

  /**
   * @brief A lower bound on query(ctx, q).cost that never overestimates
   *        (cost_to_go.h): kEuclidean the exact straight-line distance to the
   *        nearest goal node; kPetlon Mu × the shortest roadmap path with the
   *        context's open doors (exact); kMptp and kSigmaEuclidean the
   *        trace-aware roadmap Dijkstra plus the context belief's trace floor
   *        over the landmark-free nodes ahead (and M_euc × the least
   *        straight-line distance for kSigmaEuclidean). +inf if no goal node is
   *        reachable; 0 for a goto_door from neither side of the door.
   */
  Result<double> lowerBound(const MotionContext& ctx, const MotionQuery& q) const;
  /// @brief As above from roadmap node `from_node` to a region, any belief,
  ///        any open doors (all automatic doors are taken as open).
  Result<double> lowerBound(int from_node, const std::string& to_region,
                            std::optional<CostMode> mode = std::nullopt) const;
  /// @brief As above from wherever the robot can be when it is in `from_region`
  ///        (the region's nodes, the front nodes of its doors on its side, the
  ///        start node if it lies in the region): min over those nodes.
  Result<double> lowerBound(const std::string& from_region, const std::string& to_region,
                            std::optional<CostMode> mode = std::nullopt) const;
  /// @brief goto_door(door) from anywhere in `from_region` (any belief, any doors).
  Result<double> lowerBoundToDoor(const std::string& from_region, const std::string& door,
                                  std::optional<CostMode> mode = std::nullopt) const;
  /// @brief goto_region(to_region) through an opened `door`: from anywhere in
  ///        the region on the door's other side, or its front node there (any
  ///        belief, any doors).
  Result<double> lowerBoundFromDoor(const std::string& door, const std::string& to_region,
                                    std::optional<CostMode> mode = std::nullopt) const;
  /// @brief The roadmap nodes the robot can occupy while "in" `region` (see lowerBound).
  std::vector<int> nodesOfRegion(const std::string& region) const;

  /**
   * @brief Evaluates a given node path (nodes[0] = start, with belief `start`)
   *        under `mode`, with the simulated observations of `noise_seed` and the
   *        edges of `open_doors` (paper §V-C: the Euclidean plan re-costed with
   *        its uncertainty cost). η is checked if `enforce_eta`.
   */
  Result<SearchOutcome> recost(const std::vector<int>& nodes, const belief::Belief& start, CostMode mode,
                               std::uint64_t noise_seed, const std::set<std::string>& open_doors = {},
                               bool enforce_eta = false) const;
  /// @brief Re-costs an answer's path under `mode` with the answer's own
  ///        observations, doors and η rule; recost(a, a.query.mode).cost == a.cost.
  Result<SearchOutcome> recost(const MotionAnswer& answer, CostMode mode) const;

  /// @brief The edges that `open_doors` add to the roadmap (kInputError for a
  ///        name that is not an automatic door).
  Result<std::vector<ExtraEdge>> extraEdges(const std::set<std::string>& open_doors) const;
  /// @brief The front node of `door` on the side of the robot at `node`
  ///        (by the node's region, or its own door side), or an error.
  Result<int> doorFrontOnSide(const std::string& door, int node) const;

  const world::World& world() const { return world_; }
  const Roadmap& roadmap() const { return roadmap_; }
  const belief::BeliefParams& params() const { return params_; }
  const BeliefPrmOptions& options() const { return options_; }
  const BeliefPropagator& propagator() const { return *propagator_; }
  /// @brief The budget η in force [m² + rad²] (+inf if none).
  double eta() const { return eta_; }
  /// @brief Whether η is checked at region goals by default.
  bool etaAtRegionGoals() const { return eta_at_goal_; }

  long memoHits() const;
  /// @brief EKF predictions and updates done by all (non-memoised) queries so far.
  long ekfPredicts() const;
  long ekfUpdates() const;
  /// @brief Queries answered (memo hits included).
  long queries() const;
  long memoMisses() const;
  size_t memoSize() const;
  /// @brief Queries still searching at `deadline` stop: query() answers
  ///        kTimeLimit and memoises nothing for them (none: no deadline).
  void setDeadline(std::optional<std::chrono::steady_clock::time_point> deadline);
  /// @brief Queries cut short by the deadline so far.
  long deadlineCuts() const;
  /// @brief Answers dropped from the memo to keep it within memo_max_entries.
  long memoEvictions() const;
  void clearMemo();

 private:
  BeliefPrm(world::World world, belief::BeliefParams params, BeliefPrmOptions options, Roadmap roadmap);

  world::World world_;
  belief::BeliefParams params_;
  BeliefPrmOptions options_;
  Roadmap roadmap_;
  std::unique_ptr<BeliefPropagator> propagator_;
  std::unique_ptr<NodeVisibility> visibility_;
  std::unique_ptr<BeliefSearch> search_;
  double eta_;
  bool eta_at_goal_;
  mutable std::mutex mutex_;  ///< guards the memo and the counters
  /// The memo, least recently used first out past options_.memo_max_entries:
  /// memo_order_ holds the keys, most recent first.
  struct MemoEntry {
    MotionAnswer answer;
    std::list<std::string>::iterator order;
  };
  std::unordered_map<std::string, MemoEntry> memo_;
  std::list<std::string> memo_order_;
  long memo_hits_ = 0, memo_misses_ = 0, memo_evictions_ = 0, deadline_cuts_ = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  long ekf_predicts_ = 0, ekf_updates_ = 0;
  std::vector<ExtraEdge> all_door_edges_;  ///< every automatic door open (context-free bounds)

  Result<std::vector<int>> goalNodes(const MotionContext& ctx, const MotionQuery& q) const;
  Status checkContext(const MotionContext& ctx) const;
  /// The blocked discs inflated by the robot's radius and the roadmap's clearance margin.
  std::vector<KeepOut> keepOut(const std::set<BlockedDisc>& blocked) const;
  double lowerBoundBetween(const std::vector<int>& from, const std::vector<int>& to, CostMode mode,
                           const std::vector<ExtraEdge>& extra, double label_floor) const;
  MotionQuery resolve(const MotionQuery& q) const;
  // The steps of query(): its memo key (the exact bytes of everything that
  // determines the answer), the seed of its simulated observations, its goal
  // nodes clear of the blocked discs, the search (or the straight line of the
  // euclidean mode), and the answer with its successor context.
  std::string memoKey(const MotionContext& ctx, const MotionQuery& q) const;
  std::uint64_t noiseSeed(const MotionContext& ctx, const MotionQuery& q) const;
  Result<std::vector<int>> reachableGoals(const MotionContext& ctx, const MotionQuery& q,
                                          const std::vector<KeepOut>& keep_out) const;
  SearchOutcome straightLine(const MotionContext& ctx, const std::vector<int>& goal_nodes) const;
  MotionAnswer assemble(const MotionContext& ctx, const MotionQuery& q, const SearchOutcome& o,
                        std::uint64_t noise_seed);
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_BELIEF_PRM_H
