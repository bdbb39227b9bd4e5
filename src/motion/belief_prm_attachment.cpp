#include "mptp/common/resource_path.h"
#include "mptp/motion/belief_prm_attachment.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "mptp/common/stable_hash.h"

namespace mptp {
namespace motion {

Status BeliefPrmAttachment::configure(const YAML::Node& config, const std::string& source) {
  source_ = source;
  // The belief_prm options and the attachment's own keys, read straight from
  // the configuration node by one table.
  BeliefPrmOptions options;
  std::string world_file, belief_file = "config/belief.yaml";
  ConfigTable table = beliefPrmOptionTable(&options);
  table.text("world_file", &world_file)
      .text("belief_file", &belief_file)
      .accept("feasibility");  // the planner's key, in the same file
  ConfigReader reader(source);
  table.read(reader, config);
  if (!reader.ok()) return reader.status();
  if (world_file.empty())
    return Status::inputError(source + ": key 'world_file': missing (required): the world the roadmap is built on");
  auto world = world::World::load(resolveResource(world_file));
  if (!world) return world.status();
  auto params = belief::loadBeliefParams(resolveResource(belief_file));
  if (!params) return params.status();
  const std::string calibration_file = params->calibration;
  options.roadmap.deadline = deadline_;
  auto prm = BeliefPrm::create(std::move(world).value(), std::move(params).value(), std::move(options));
  if (!prm) return Status(prm.status().code(), source + ": " + prm.status().message());
  prm_ = std::move(prm).value();
  prm_->setDeadline(deadline_);
  // The fingerprint: the configuration (without the file paths, which differ
  // between hosts), the belief model's text, and the roadmap built.
  StableHasher h;
  if (config.IsMap())
    for (const auto& kv : config) {
      const std::string key = kv.first.as<std::string>();
      if (key == "world_file" || key == "belief_file") continue;
      YAML::Emitter e;
      e << kv.second;
      h.str(key).str(e.c_str());
    }
  {
    std::ifstream in(resolveResource(belief_file));
    std::ostringstream text;
    text << in.rdbuf();
    h.str(text.str());
    // An included calibration is part of the model (the same relative name
    // may be a different file elsewhere).
    if (!calibration_file.empty()) {
      std::ifstream cal(calibration_file);
      std::ostringstream cal_text;
      cal_text << cal.rdbuf();
      h.str(cal_text.str());
    }
  }
  const Roadmap& rm = prm_->roadmap();
  h.u64(rm.nodes().size());
  for (const auto& n : rm.nodes()) {
    h.matrix(n.pose).str(n.region).i64(static_cast<int>(n.kind)).str(n.door).i64(n.door_side);
    for (const auto& e : rm.edges(n.id)) h.i64(e.to).f64(e.length);
  }
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << h.value();
  fingerprint_ = hex.str();
  return Status::ok();
}

task::GeometricContext BeliefPrmAttachment::toGeometric(const MotionContext& c) const {
  task::GeometricContext g;
  g.roadmap_node = c.node;
  const auto& n = prm_->roadmap().node(c.node);
  g.location = n.region;
  for (int i = 0; i < 3; ++i) g.mean[static_cast<size_t>(i)] = c.belief.mean(i);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) g.covariance[static_cast<size_t>(r * 3 + k)] = c.belief.cov(r, k);
  g.roadmap_edits = joinRoadmapEdits(c.open_doors, c.blocked);
  return g;
}

Result<MotionContext> BeliefPrmAttachment::toMotion(const task::GeometricContext& g) const {
  MotionContext c;
  for (int i = 0; i < 3; ++i) c.belief.mean(i) = g.mean[static_cast<size_t>(i)];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.belief.cov(r, k) = g.covariance[static_cast<size_t>(r * 3 + k)];
  Status edits = splitRoadmapEdits(g.roadmap_edits, &c.open_doors, &c.blocked);
  if (!edits) return Status::inputError("context: " + edits.message());
  const Roadmap& rm = prm_->roadmap();
  if (g.roadmap_node >= 0) {
    if (g.roadmap_node >= static_cast<int>(rm.nodes().size()))
      return Status::inputError("context: roadmap node " + std::to_string(g.roadmap_node) + " does not exist (the roadmap has " +
                                std::to_string(rm.nodes().size()) + " nodes)");
    c.node = g.roadmap_node;
    return c;
  }
  // From a pose: the nearest node reachable in a straight line. An estimate
  // can sit closer to a wall than the robot's radius (the robot stopped at a
  // wall it did not expect): then the straight line is checked with a smaller
  // radius (half, then none), since the robot is physically there.
  const world::Vec2 p(g.mean[0], g.mean[1]);
  int best = -1;
  const double radius = prm_->world().robot().radius;
  for (const double r : {radius, 0.5 * radius, 0.0}) {
    double bd = std::numeric_limits<double>::infinity();
    for (const auto& n : rm.nodes()) {
      const double d = (n.pose.head<2>() - p).norm();
      if (d < bd && prm_->world().isSegmentFree(p, n.pose.head<2>(), r)) {
        bd = d;
        best = n.id;
      }
    }
    if (best >= 0) break;
  }
  if (best < 0) return Status(StatusCode::kInfeasible, "no roadmap node is reachable from the start belief's mean");
  c.node = best;
  return c;
}

task::GeometricContext BeliefPrmAttachment::initialContext() const {
  if (!prm_) return {};
  return toGeometric(prm_->initialContext());
}

Result<std::pair<std::string, bool>> BeliefPrmAttachment::target(const task::AttachmentQuery& q) const {
  const task::TriggerAtom* last = nullptr;
  for (const auto& t : q.triggers)
    if (t.value != 0.0 && !t.args.empty()) last = &t;
  if (last == nullptr)
    return Status::inputError("belief_prm: action " + q.action + " set no trigger atom (triggered/expanded)");
  const std::string& name = last->args.back();
  const world::Door* d = prm_->world().findDoor(name);
  const bool door = d != nullptr && d->opening == world::Door::Opening::kAutomatic;
  if (!door && prm_->world().findRegion(name) == nullptr)
    return Status::notFound("belief_prm: unknown region or door '" + name + "' in " + q.action);
  return std::make_pair(name, door);
}

Result<task::AttachmentAnswer> BeliefPrmAttachment::evaluate(const task::AttachmentQuery& query,
                                                             const task::GeometricContext& in) {
  if (!prm_) return Status::internal("belief_prm: not configured");
  auto tgt = target(query);
  if (!tgt) return tgt.status();
  auto ctx = toMotion(in);
  if (!ctx) return ctx.status();
  auto ans = tgt->second ? prm_->gotoDoor(*ctx, tgt->first, mode_) : prm_->gotoRegion(*ctx, tgt->first, mode_);
  if (!ans) return ans.status();
  task::AttachmentAnswer out;
  out.values.external = ans->cost;
  out.values.bound = ans->goal_trace;
  out.values.length = ans->path_length;
  out.values.sum_trace = ans->sum_trace;
  out.values.goal_trace = ans->goal_trace;
  out.feasible = ans->found && ans->feasible;
  out.reason = ans->found ? (ans->feasible ? "" : ans->reason) : "no path on this roadmap: " + ans->reason;
  for (const auto& p : ans->path) {
    task::Waypoint w;
    w.x = p.pose.x();
    w.y = p.pose.y();
    w.theta = p.pose.z();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) w.covariance[static_cast<size_t>(r * 3 + k)] = p.belief.cov(r, k);
    out.motion_plan.push_back(w);
  }
  out.successor = toGeometric(ans->successor);
  if (!tgt->second) out.successor.location = tgt->first;
  return out;
}

task::AttachmentValues BeliefPrmAttachment::lowerBound(const task::AttachmentQuery& query) const {
  task::AttachmentValues lb;
  if (!prm_) return lb;
  auto tgt = target(query);
  if (!tgt) return lb;
  std::string from;
  for (const auto& t : query.triggers)
    if (t.value != 0.0 && t.args.size() >= 2) from = t.args.front();
  if (from.empty()) return lb;
  const world::World& w = prm_->world();
  Result<double> v = 0.0;
  if (tgt->second) {
    // goto_door (expanded ?r ?d): from the room to the door's front node on its side.
    if (w.findRegion(from) == nullptr) return lb;
    v = prm_->lowerBoundToDoor(from, tgt->first, mode_);
  } else if (w.findRegion(from) != nullptr) {
    v = prm_->lowerBound(from, tgt->first, mode_);
  } else if (w.findDoor(from) != nullptr) {
    // (triggered ?d ?to): the move starts at a front node of the opened door.
    v = prm_->lowerBoundFromDoor(from, tgt->first, mode_);
  } else {
    return lb;
  }
  if (v && std::isfinite(*v)) lb.external = std::max(0.0, *v);
  return lb;
}

std::string BeliefPrmAttachment::lowerBoundAssumption() const {
  if (!prm_) return "";
  const CostMode m = costMode();
  if (m != CostMode::kMptp && m != CostMode::kSigmaEuclidean) return "";
  std::ostringstream os;
  os << "the motion module's lower bounds take the prior-independent trace floor at nominal poses rather than at the "
        "EKF means, scaled by "
     << TraceFloor::kDefaultSafety << " (cost_to_go.h)";
  return os.str();
}

bool BeliefPrmAttachment::movesCompose() const {
  if (!prm_ || !prm_->options().moves_compose) return false;
  const CostMode m = costMode();
  return m == CostMode::kPetlon || m == CostMode::kEuclidean;
}

Result<std::unique_ptr<task::SemanticAttachment>> BeliefPrmAttachment::withCostMode(const std::string& mode) {
  if (!prm_) return Status::internal("belief_prm: not configured");
  auto m = parseCostMode(mode);
  if (!m) return Status::inputError(source_ + ": cost mode: " + m.status().message());
  auto a = std::make_unique<BeliefPrmAttachment>();
  a->prm_ = prm_;
  a->mode_ = *m;
  a->source_ = source_;
  a->fingerprint_ = fingerprint_;
  return std::unique_ptr<task::SemanticAttachment>(std::move(a));
}

MPTP_REGISTER_ATTACHMENT(BeliefPrmAttachment, "belief_prm")

}  // namespace motion
}  // namespace mptp
