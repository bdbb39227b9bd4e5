#include "mptp/motion/belief_prm.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <utility>

#include "mptp/common/stable_hash.h"

namespace mptp {
namespace motion {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double planarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm();
}

/// Appends the exact bytes of values to a memo key.
class KeyWriter {
 public:
  KeyWriter& i64(std::int64_t v) { return raw(&v, sizeof v); }
  KeyWriter& f64(double v) { return raw(&v, sizeof v); }
  KeyWriter& str(const std::string& s) {
    i64(static_cast<std::int64_t>(s.size()));
    key_ += s;
    return *this;
  }
  KeyWriter& belief(const belief::Belief& b) {
    raw(b.mean.data(), 3 * sizeof(double));
    return raw(b.cov.data(), 9 * sizeof(double));
  }
  const std::string& key() const { return key_; }

 private:
  KeyWriter& raw(const void* p, size_t n) {
    key_.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string key_;
};

}  // namespace

const char* actionKindName(ActionKind kind) { return kind == ActionKind::kGotoDoor ? "goto_door" : "goto_region"; }

Result<ActionKind> parseActionKind(const std::string& name) {
  if (name == "goto_region" || name == "goto_room" || name == "goto_lift") return ActionKind::kGotoRegion;
  if (name == "goto_door") return ActionKind::kGotoDoor;
  return Status::inputError("unknown motion action '" + name +
                            "' (expected one of: goto_region, goto_room, goto_lift, goto_door)");
}

Result<std::unique_ptr<BeliefPrm>> BeliefPrm::create(const std::string& world_yaml, const std::string& belief_yaml,
                                                     const std::string& belief_prm_yaml,
                                                     const std::map<std::string, std::string>& overrides) {
  auto world = world::World::load(world_yaml);
  if (!world) return world.status();
  auto params = belief::loadBeliefParams(belief_yaml);
  if (!params) return params.status();
  auto options = loadBeliefPrmOptions(belief_prm_yaml, overrides);
  if (!options) return options.status();
  return create(std::move(world).value(), std::move(params).value(), std::move(options).value());
}

Result<std::unique_ptr<BeliefPrm>> BeliefPrm::create(world::World world, belief::BeliefParams params,
                                                     BeliefPrmOptions options) {
  auto roadmap = Roadmap::build(world, options.roadmap);
  if (!roadmap) return roadmap.status();
  return std::unique_ptr<BeliefPrm>(
      new BeliefPrm(std::move(world), std::move(params), std::move(options), std::move(roadmap).value()));
}

BeliefPrm::BeliefPrm(world::World world, belief::BeliefParams params, BeliefPrmOptions options, Roadmap roadmap)
    : world_(std::move(world)),
      params_(std::move(params)),
      options_(std::move(options)),
      roadmap_(std::move(roadmap)) {
  propagator_ = std::make_unique<BeliefPropagator>(world_, params_);
  visibility_ = std::make_unique<NodeVisibility>(*propagator_, roadmap_);
  search_ = std::make_unique<BeliefSearch>(roadmap_, *propagator_, *visibility_);
  std::set<std::string> all_automatic;
  for (const auto& d : world_.doors())
    if (d.opening == world::Door::Opening::kAutomatic) all_automatic.insert(d.name);
  if (auto e = extraEdges(all_automatic)) all_door_edges_ = *e;
  eta_ = options_.eta ? *options_.eta : world_.parameter("eta", kInf);
  bool has_automatic = false;
  for (const auto& d : world_.doors()) has_automatic |= d.opening == world::Door::Opening::kAutomatic;
  switch (options_.eta_at_goal) {
    case EtaAtGoal::kAuto: eta_at_goal_ = !has_automatic; break;
    case EtaAtGoal::kAlways: eta_at_goal_ = true; break;
    case EtaAtGoal::kNever: eta_at_goal_ = false; break;
  }
}

MotionContext BeliefPrm::initialContext() const {
  MotionContext c;
  c.node = roadmap_.startNode();
  c.belief.mean = world_.robot().start;
  c.belief.cov = world_.robot().start_covariance;
  return c;
}

Result<std::vector<ExtraEdge>> BeliefPrm::extraEdges(const std::set<std::string>& open_doors) const {
  std::vector<ExtraEdge> out;
  for (const auto& name : open_doors) {
    const world::Door* d = world_.findDoor(name);
    if (!d || d->opening != world::Door::Opening::kAutomatic)
      return Status::inputError("context: '" + name + "' is not an automatic door of world '" + world_.name() + "'");
    ExtraEdge e;
    e.door = name;
    e.a = roadmap_.doorFrontNode(name, -1);
    e.b = roadmap_.doorFrontNode(name, +1);
    if (e.a < 0 || e.b < 0) return Status::internal("roadmap has no front nodes for door '" + name + "'");
    e.length = planarDistance(roadmap_.node(e.a).pose, roadmap_.node(e.b).pose);
    out.push_back(e);
  }
  return out;
}

Result<int> BeliefPrm::doorFrontOnSide(const std::string& door, int node) const {
  const world::Door* d = world_.findDoor(door);
  if (!d) return Status::notFound("unknown door '" + door + "' in world '" + world_.name() + "'");
  const RoadmapNode& n = roadmap_.node(node);
  int side = 0;
  if (n.kind == RoadmapNode::Kind::kDoorFront && n.door == door) side = n.door_side;
  else if (!n.region.empty() && n.region == d->from) side = -1;
  else if (!n.region.empty() && n.region == d->to) side = +1;
  if (side == 0)
    return Status(StatusCode::kInfeasible, "robot at node " + std::to_string(node) + " (region '" + n.region +
                                               "') is on neither side of door '" + door + "' (" + d->from + " | " +
                                               d->to + ")");
  return roadmap_.doorFrontNode(door, side);
}

Status BeliefPrm::checkContext(const MotionContext& ctx) const {
  if (ctx.node < 0 || static_cast<size_t>(ctx.node) >= roadmap_.nodes().size())
    return Status::inputError("context: node " + std::to_string(ctx.node) + " is not in the roadmap (" +
                              std::to_string(roadmap_.nodes().size()) + " nodes)");
  if (!ctx.belief.mean.allFinite() || !belief::isSymmetricPositiveDefinite(ctx.belief.cov))
    return Status::inputError("context: belief covariance is not symmetric positive definite");
  for (const auto& b : ctx.blocked)
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !(b.radius > 0) || !std::isfinite(b.radius))
      return Status::inputError("context: blocked disc " + formatBlockedEdit(b) +
                                " needs a finite centre and a finite radius > 0 m");
  auto e = extraEdges(ctx.open_doors);
  return e ? Status::ok() : e.status();
}

std::vector<KeepOut> BeliefPrm::keepOut(const std::set<BlockedDisc>& blocked) const {
  std::vector<KeepOut> out;
  const double inflate = world_.robot().radius + roadmap_.options().clearance_margin;
  for (const auto& b : blocked) {
    KeepOut k;
    k.centre = Eigen::Vector2d(b.x, b.y);
    k.radius = b.radius + inflate;
    out.push_back(k);
  }
  return out;
}

MotionQuery BeliefPrm::resolve(const MotionQuery& q) const {
  MotionQuery r = q;
  if (!r.mode) r.mode = options_.cost_mode;
  if (!r.search) r.search = options_.search;
  // η is the belief-space planner's budget: checked by default in the modes
  // whose cost has an uncertainty term (PETLON's planner is geometric, paper
  // Table 1), at door fronts always and at region goals if eta_at_goal applies.
  if (!r.enforce_eta)
    r.enforce_eta = (r.kind == ActionKind::kGotoDoor || eta_at_goal_) &&
                    (*r.mode == CostMode::kMptp || *r.mode == CostMode::kSigmaEuclidean);
  return r;
}

Result<std::vector<int>> BeliefPrm::goalNodes(const MotionContext& ctx, const MotionQuery& q) const {
  if (q.kind == ActionKind::kGotoDoor) {
    const world::Door* d = world_.findDoor(q.target);
    if (!d) return Status::notFound("goto_door: unknown door '" + q.target + "' in world '" + world_.name() + "'");
    if (d->opening != world::Door::Opening::kAutomatic)
      return Status::inputError("goto_door: door '" + q.target + "' is not automatic");
    auto front = doorFrontOnSide(q.target, ctx.node);
    if (!front) return front.status();
    return std::vector<int>{*front};
  }
  if (!world_.findRegion(q.target))
    return Status::notFound("goto_region: unknown region '" + q.target + "' in world '" + world_.name() + "'");
  const auto& nodes = roadmap_.regionNodes(q.target);
  if (nodes.empty()) return Status(StatusCode::kInfeasible, "goto_region: region '" + q.target + "' has no roadmap nodes");
  return nodes;
}

Result<MotionAnswer> BeliefPrm::gotoRegion(const MotionContext& ctx, const std::string& region,
                                           std::optional<CostMode> mode) {
  MotionQuery q;
  q.kind = ActionKind::kGotoRegion;
  q.target = region;
  q.mode = mode;
  return query(ctx, q);
}

Result<MotionAnswer> BeliefPrm::gotoDoor(const MotionContext& ctx, const std::string& door,
                                         std::optional<CostMode> mode) {
  MotionQuery q;
  q.kind = ActionKind::kGotoDoor;
  q.target = door;
  q.mode = mode;
  return query(ctx, q);
}

std::string BeliefPrm::memoKey(const MotionContext& ctx, const MotionQuery& q) const {
  KeyWriter key;
  key.i64(static_cast<int>(q.kind)).str(q.target).i64(static_cast<int>(*q.mode)).i64(static_cast<int>(*q.search));
  key.i64(*q.enforce_eta ? 1 : 0).i64(ctx.node).belief(ctx.belief).i64(static_cast<std::int64_t>(ctx.open_doors.size()));
  for (const auto& d : ctx.open_doors) key.str(d);
  key.i64(static_cast<std::int64_t>(ctx.blocked.size()));
  for (const auto& b : ctx.blocked) key.f64(b.x).f64(b.y).f64(b.radius);
  return key.key();
}

std::uint64_t BeliefPrm::noiseSeed(const MotionContext& ctx, const MotionQuery& q) const {
  const CostMode mode = *q.mode;
  StableHasher h;
  h.i64(static_cast<int>(q.kind)).i64(ctx.node).matrix(ctx.belief.mean).matrix(ctx.belief.cov).str(q.target);
  h.i64(static_cast<int>(mode)).u64(ctx.open_doors.size());
  for (const auto& d : ctx.open_doors) h.str(d);
  if (!ctx.blocked.empty()) {  // only when present: unblocked queries keep their seeds
    h.str(kBlockedEditPrefix).u64(ctx.blocked.size());
    for (const auto& b : ctx.blocked) h.f64(b.x).f64(b.y).f64(b.radius);
  }
  h.u64(options_.observation_seed);
  return h.value();
}

Result<std::vector<int>> BeliefPrm::reachableGoals(const MotionContext& ctx, const MotionQuery& q,
                                                   const std::vector<KeepOut>& keep_out) const {
  auto goals = goalNodes(ctx, q);
  if (goals && !keep_out.empty()) {
    // No goal inside a blocked area, not even the robot's own node: a door
    // whose front node is blocked cannot be opened, and a region is reached
    // only clear of the obstacle.
    std::vector<int> kept;
    std::string inside;
    for (int g : *goals) {
      const Eigen::Vector2d gp = roadmap_.node(g).pose.head<2>();
      bool blocked = false;
      for (size_t i = 0; i < keep_out.size() && !blocked; ++i)
        if ((gp - keep_out[i].centre).norm() < keep_out[i].radius) {
          blocked = true;
          if (inside.empty()) inside = formatBlockedEdit(*std::next(ctx.blocked.begin(), static_cast<long>(i)));
        }
      if (!blocked) kept.push_back(g);
    }
    if (kept.empty()) {
      goals = Status(StatusCode::kInfeasible, std::string(actionKindName(q.kind)) + " '" + q.target + "': every goal node (" +
                                                  std::to_string(goals->size()) + ") lies in a blocked area (" +
                                                  inside + ", kept clear by robot radius + clearance margin)");
    } else {
      goals = std::move(kept);
    }
    // A door whose way through is blocked is not worth opening: the edge
    // between its front nodes could not be used.
    if (goals && q.kind == ActionKind::kGotoDoor) {
      const Eigen::Vector2d a = roadmap_.node(roadmap_.doorFrontNode(q.target, -1)).pose.head<2>();
      const Eigen::Vector2d b = roadmap_.node(roadmap_.doorFrontNode(q.target, +1)).pose.head<2>();
      for (size_t i = 0; i < keep_out.size(); ++i) {
        if (!entersKeepOut({keep_out[i]}, a, b) && !entersKeepOut({keep_out[i]}, b, a)) continue;
        goals = Status(StatusCode::kInfeasible,
                       "goto_door '" + q.target + "': the way through the door is blocked (" +
                           formatBlockedEdit(*std::next(ctx.blocked.begin(), static_cast<long>(i))) +
                           ", kept clear by robot radius + clearance margin)");
        break;
      }
    }
  }
  return goals;
}

SearchOutcome BeliefPrm::straightLine(const MotionContext& ctx, const std::vector<int>& goal_nodes) const {
  SearchOutcome o;
  // No motion planning: straight line to the nearest instantiation (ties: lowest id).
  const auto& sp = roadmap_.node(ctx.node).pose;
  int best = -1;
  double bd = kInf;
  for (int g : goal_nodes) {
    const double d = planarDistance(sp, roadmap_.node(g).pose);
    if (d < bd) {
      bd = d;
      best = g;
    }
  }
  o.path.push_back({ctx.node, sp, ctx.belief});
  if (best != ctx.node) {
    belief::Belief carried = ctx.belief;  // not propagated: the mean moves, Σ is carried unchanged
    carried.mean = roadmap_.node(best).pose;
    o.path.push_back({best, roadmap_.node(best).pose, carried});
  }
  o.found = true;
  o.cost = bd;
  o.length = bd;
  o.sum_trace = 0;
  o.goal_node = best;
  o.goal_trace = o.path.back().belief.cov.trace();
  o.feasible = true;
  o.reason = "ok (euclidean: no motion planning, eta not checked)";
  return o;
}

MotionAnswer BeliefPrm::assemble(const MotionContext& ctx, const MotionQuery& q, const SearchOutcome& o,
                                 std::uint64_t noise_seed) {
  MotionAnswer a;
  a.query = q;
  a.start = ctx;
  a.found = o.found;
  a.cost = o.found ? o.cost : kInf;
  a.path = o.path;
  a.path_length = o.length;
  a.sum_trace = o.sum_trace;
  a.goal_trace = o.goal_trace;
  a.eta = *q.enforce_eta ? eta_ : kInf;
  a.feasible = o.found && o.feasible;
  a.reason = o.reason;
  a.goal_node = o.goal_node;
  a.ekf_predicts = o.predicts;
  a.ekf_updates = o.updates;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ekf_predicts_ += o.predicts;
    ekf_updates_ += o.updates;
  }
  a.labels_expanded = o.labels_expanded;
  a.labels_generated = o.labels_generated;
  a.label_limit_reached = o.limit_reached;
  a.doors_traversed = o.doors_traversed;
  a.noise_seed = noise_seed;
  a.successor = ctx;
  if (o.found) {
    a.successor.node = o.goal_node;
    a.successor.belief = o.path.back().belief;
    for (const auto& d : o.doors_traversed) a.successor.open_doors.erase(d);
    if (q.kind == ActionKind::kGotoDoor) {
      if (a.feasible) {
        a.successor.open_doors.insert(q.target);
      } else {
        a.reason = "goto_door '" + q.target + "': " + a.reason;
      }
    }
  }
  return a;
}

Result<MotionAnswer> BeliefPrm::query(const MotionContext& ctx, const MotionQuery& raw) {
  Status ok = checkContext(ctx);
  if (!ok) return ok;
  const MotionQuery q = resolve(raw);
  const std::string key = memoKey(ctx, q);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (options_.memoise) {
      auto it = memo_.find(key);
      if (it != memo_.end()) {
        ++memo_hits_;
        memo_order_.splice(memo_order_.begin(), memo_order_, it->second.order);
        MotionAnswer a = it->second.answer;
        a.memo_hit = true;
        return a;
      }
    }
    ++memo_misses_;
  }
  const std::vector<KeepOut> keep_out = keepOut(ctx.blocked);
  auto goals = reachableGoals(ctx, q, keep_out);
  if (!goals) {
    if (goals.status().code() != StatusCode::kInfeasible) return goals.status();
    MotionAnswer a;  // e.g. goto_door from the wrong side: an infeasible answer
    a.query = q;
    a.start = ctx;
    a.eta = eta_;
    a.reason = goals.status().message();
    a.successor = ctx;
    return a;
  }
  auto extra = extraEdges(ctx.open_doors);
  if (!extra) return extra.status();

  SearchProblem p;
  p.start_node = ctx.node;
  p.start_belief = ctx.belief;
  p.goal_nodes = *goals;
  p.extra_edges = *extra;
  p.open_doors = ctx.open_doors;
  p.keep_out = keep_out;
  p.mode = *q.mode;
  p.weights = options_.weights;
  p.eta = eta_;
  p.enforce_eta = *q.enforce_eta;
  p.max_labels = options_.max_labels;
  p.dominance_epsilon = options_.dominance_epsilon;
  p.max_greedy_steps = options_.max_greedy_steps;
  p.noise_seed = noiseSeed(ctx, q);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    p.deadline = deadline_;
  }
  SearchOutcome o;
  if (*q.mode == CostMode::kEuclidean) o = straightLine(ctx, p.goal_nodes);
  else if (*q.search == SearchAlgorithm::kGreedy) o = search_->greedy(p);
  else o = search_->bestFirst(p);
  if (o.deadline_reached) {
    // No answer: a cut search says nothing about the query, and is not kept.
    std::lock_guard<std::mutex> lock(mutex_);
    ++deadline_cuts_;
    return Status(StatusCode::kTimeLimit, "motion query to '" + q.target + "' cut short by the deadline (" + o.reason + ")");
  }
  MotionAnswer a = assemble(ctx, q, o, p.noise_seed);
  if (options_.memoise) {
    // A query computed by two threads at once gives the same answer twice; the first is kept.
    std::lock_guard<std::mutex> lock(mutex_);
    if (memo_.find(key) == memo_.end()) {
      memo_order_.push_front(key);
      memo_.emplace(key, MemoEntry{a, memo_order_.begin()});
      while (options_.memo_max_entries > 0 && memo_.size() > static_cast<size_t>(options_.memo_max_entries)) {
        memo_.erase(memo_order_.back());
        memo_order_.pop_back();
        ++memo_evictions_;
      }
    }
  }
  return a;
}

long BeliefPrm::memoHits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return memo_hits_;
}
void BeliefPrm::setDeadline(std::optional<std::chrono::steady_clock::time_point> deadline) {
  std::lock_guard<std::mutex> lock(mutex_);
  deadline_ = deadline;
}
long BeliefPrm::deadlineCuts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return deadline_cuts_;
}
long BeliefPrm::memoEvictions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return memo_evictions_;
}
long BeliefPrm::memoMisses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return memo_misses_;
}
long BeliefPrm::queries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return memo_hits_ + memo_misses_;
}
long BeliefPrm::ekfPredicts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ekf_predicts_;
}
long BeliefPrm::ekfUpdates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ekf_updates_;
}
size_t BeliefPrm::memoSize() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return memo_.size();
}
void BeliefPrm::clearMemo() {
  std::lock_guard<std::mutex> lock(mutex_);
  memo_.clear();
  memo_order_.clear();
}

double BeliefPrm::lowerBoundBetween(const std::vector<int>& from, const std::vector<int>& to, CostMode mode,
                                   const std::vector<ExtraEdge>& extra, double label_floor) const {
  if (from.empty() || to.empty()) return 0.0;
  auto straight = [&](int a) {
    double d = kInf;
    for (int b : to) d = std::min(d, planarDistance(roadmap_.node(a).pose, roadmap_.node(b).pose));
    return d;
  };
  double best = kInf;
  if (mode == CostMode::kEuclidean) {
    for (int a : from) best = std::min(best, straight(a));
    return best;
  }
  const CostToGo& t = search_->costToGo(to, extra, mode, options_.weights);
  for (int a : from) {
    double v = t.h(a, label_floor);
    if (mode == CostMode::kSigmaEuclidean && std::isfinite(v)) v += options_.weights.meuc * straight(a);
    best = std::min(best, v);
  }
  return best;
}

std::vector<int> BeliefPrm::nodesOfRegion(const std::string& region) const {
  std::vector<int> out = roadmap_.regionNodes(region);
  for (const auto& d : world_.doors()) {
    for (int side : {-1, +1}) {
      if ((side < 0 ? d.from : d.to) != region) continue;
      const int f = roadmap_.doorFrontNode(d.name, side);
      if (f >= 0) out.push_back(f);
    }
  }
  const int s = roadmap_.startNode();
  if (!roadmap_.nodes().empty() && (roadmap_.node(s).region == region || roadmap_.node(s).region.empty()))
    out.push_back(s);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Result<double> BeliefPrm::lowerBound(const MotionContext& ctx, const MotionQuery& raw) const {
  Status ok = checkContext(ctx);
  if (!ok) return ok;
  const MotionQuery q = resolve(raw);
  auto goals = goalNodes(ctx, q);
  if (!goals) return goals.status().code() == StatusCode::kInfeasible ? Result<double>(0.0) : goals.status();
  auto extra = extraEdges(ctx.open_doors);
  if (!extra) return extra.status();
  return lowerBoundBetween({ctx.node}, *goals, *q.mode, *extra, TraceFloor::labelFloor(ctx.belief.cov));
}

Result<double> BeliefPrm::lowerBound(int from_node, const std::string& to_region, std::optional<CostMode> mode) const {
  if (from_node < 0 || static_cast<size_t>(from_node) >= roadmap_.nodes().size())
    return Status::inputError("lowerBound: node " + std::to_string(from_node) + " is not in the roadmap");
  if (!world_.findRegion(to_region)) return Status::notFound("lowerBound: unknown region '" + to_region + "'");
  return lowerBoundBetween({from_node}, roadmap_.regionNodes(to_region), mode ? *mode : options_.cost_mode,
                           all_door_edges_, 0.0);
}

Result<double> BeliefPrm::lowerBound(const std::string& from_region, const std::string& to_region,
                                     std::optional<CostMode> mode) const {
  if (!world_.findRegion(from_region)) return Status::notFound("lowerBound: unknown region '" + from_region + "'");
  if (!world_.findRegion(to_region)) return Status::notFound("lowerBound: unknown region '" + to_region + "'");
  return lowerBoundBetween(nodesOfRegion(from_region), roadmap_.regionNodes(to_region),
                           mode ? *mode : options_.cost_mode, all_door_edges_, 0.0);
}

Result<double> BeliefPrm::lowerBoundToDoor(const std::string& from_region, const std::string& door,
                                           std::optional<CostMode> mode) const {
  if (!world_.findRegion(from_region)) return Status::notFound("lowerBound: unknown region '" + from_region + "'");
  const world::Door* d = world_.findDoor(door);
  if (!d) return Status::notFound("lowerBound: unknown door '" + door + "'");
  // Group the start nodes by the front node they would head for.
  std::map<int, std::vector<int>> by_front;
  for (int a : nodesOfRegion(from_region)) {
    auto f = doorFrontOnSide(door, a);
    if (!f) return 0.0;  // an answer from neither side costs 0
    by_front[*f].push_back(a);
  }
  double best = kInf;
  for (const auto& [front, from] : by_front)
    best = std::min(best, lowerBoundBetween(from, {front}, mode ? *mode : options_.cost_mode, all_door_edges_, 0.0));
  return by_front.empty() ? 0.0 : best;
}

Result<double> BeliefPrm::lowerBoundFromDoor(const std::string& door, const std::string& to_region,
                                             std::optional<CostMode> mode) const {
  const world::Door* d = world_.findDoor(door);
  if (!d) return Status::notFound("lowerBound: unknown door '" + door + "'");
  if (!world_.findRegion(to_region)) return Status::notFound("lowerBound: unknown region '" + to_region + "'");
  // The move starts in the region on the door's other side (anywhere there:
  // the robot may have left the front node since it opened the door).
  std::vector<int> from;
  for (const std::string* side : {&d->from, &d->to}) {
    if (*side == to_region) continue;
    const std::vector<int> nodes = nodesOfRegion(*side);
    from.insert(from.end(), nodes.begin(), nodes.end());
  }
  for (int side : {-1, +1})
    if (roadmap_.doorFrontNode(door, side) >= 0 && (side < 0 ? d->from : d->to) != to_region)
      from.push_back(roadmap_.doorFrontNode(door, side));
  return lowerBoundBetween(from, roadmap_.regionNodes(to_region), mode ? *mode : options_.cost_mode,
                           all_door_edges_, 0.0);
}

Result<SearchOutcome> BeliefPrm::recost(const std::vector<int>& nodes, const belief::Belief& start, CostMode mode,
                                        std::uint64_t noise_seed, const std::set<std::string>& open_doors,
                                        bool enforce_eta) const {
  auto extra = extraEdges(open_doors);
  if (!extra) return extra.status();
  SearchProblem p;
  p.start_node = nodes.empty() ? 0 : nodes.front();
  p.start_belief = start;
  p.extra_edges = *extra;
  p.open_doors = open_doors;
  p.mode = mode;
  p.weights = options_.weights;
  p.eta = eta_;
  p.enforce_eta = enforce_eta;
  p.noise_seed = noise_seed;
  return search_->evaluate(p, nodes);
}

Result<SearchOutcome> BeliefPrm::recost(const MotionAnswer& a, CostMode mode) const {
  if (!a.found) return Status::inputError("recost: the answer has no path");
  std::vector<int> nodes;
  for (const auto& n : a.path) nodes.push_back(n.node);
  return recost(nodes, a.start.belief, mode, a.noise_seed, a.start.open_doors, a.query.enforce_eta.value_or(false));
}

}  // namespace motion
}  // namespace mptp
