#include "mptp/common/resource_path.h"
#include "mptp/task/plan_request.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <exception>
#include <set>
#include <sstream>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/petlon_loop.h"
#include "mptp/task/problem_generator.h"

namespace mptp {
namespace task {

namespace {
const char* const kPetlonNeedsAttachment =
    "strategy petlon_loop needs an attachment (the motion planner whose costs it learns)";
}  // namespace

const char* planStrategyName(PlanStrategy s) {
  switch (s) {
    case PlanStrategy::kAttachmentSearch:
      return "attachment_search";
    case PlanStrategy::kPetlonLoop:
      return "petlon_loop";
  }
  return "?";
}

Result<PlanStrategy> parsePlanStrategy(const std::string& name) {
  if (name == "attachment_search") return PlanStrategy::kAttachmentSearch;
  if (name == "petlon_loop") return PlanStrategy::kPetlonLoop;
  return Status::inputError("unknown strategy '" + name + "' (expected attachment_search or petlon_loop)");
}

std::string FactAtom::toString() const {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

Result<FactAtom> parseFactAtom(const std::string& text) {
  const std::string where = "fact '" + text + "'";
  std::string t = text;
  const auto first = t.find_first_not_of(" \t\n");
  const auto last = t.find_last_not_of(" \t\n");
  if (first == std::string::npos || t[first] != '(' || t[last] != ')')
    return Status::inputError(where + ": expected a parenthesised ground atom, e.g. (collected c3)");
  t = t.substr(first + 1, last - first - 1);
  if (t.find_first_of("()") != std::string::npos)
    return Status::inputError(where + ": nested parentheses; expected one ground atom, e.g. (collected c3)");
  std::istringstream is(t);
  FactAtom f;
  if (!(is >> f.predicate)) return Status::inputError(where + ": no predicate name");
  for (std::string a; is >> a;) {
    if (a[0] == '?') return Status::inputError(where + ": '" + a + "' is a variable; a fact names objects only");
    f.args.push_back(a);
  }
  return f;
}

namespace {

PlanResult inputError(const std::string& message) {
  PlanResult r;
  r.status = PlanStatus::kInputError;
  r.message = message;
  return r;
}

Result<FeasibilityPolicy> configuredFeasibility(const YAML::Node& config) {
  if (!config || !config.IsMap() || !config["feasibility"]) return FeasibilityPolicy::kPrune;
  const std::string f = config["feasibility"].as<std::string>("");
  if (f == "prune") return FeasibilityPolicy::kPrune;
  if (f == "check_final") return FeasibilityPolicy::kCheckFinal;
  return Status::inputError("feasibility: expected prune or check_final, found '" + f + "'");
}

std::string fixed2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

}  // namespace

Result<std::unique_ptr<PlanningFacade>> PlanningFacade::create(PlanningSetup setup) {
  std::unique_ptr<PlanningFacade> f(new PlanningFacade(std::move(setup)));
  const AttachmentSpec& a = f->setup_.attachment;
  if (a.name.empty() && (!a.config_file.empty() || !a.overrides.empty()))
    return Status::inputError("an attachment configuration or overrides need an attachment name");
  if (!a.name.empty()) {
    auto config = loadAttachmentConfig(a.config_file, a.overrides);
    if (!config) return config.status();
    f->config_ = *config;
    auto feas = configuredFeasibility(f->config_);
    if (!feas) return feas.status();
  }
  f->world_file_ = f->setup_.world_file;
  if (f->world_file_.empty() && f->config_.IsMap() && f->config_["world_file"])
    f->world_file_ = f->config_["world_file"].as<std::string>("");
  if (!f->world_file_.empty()) {
    // The attachment resolves its own relative paths; the facade reads the
    // same file for the request checks.
    f->world_file_ = resolveResource(f->world_file_);
    auto w = world::World::load(f->world_file_);
    if (!w) return w.status();
    f->world_.emplace(std::move(w).value());
  }
  return f;
}

Result<SemanticAttachment*> PlanningFacade::attachment(const std::string& cost_mode, int seed, double density) {
  std::lock_guard<std::mutex> lock(mutex_);
  return cachedAttachment(cost_mode, seed, density);
}

Result<SemanticAttachment*> PlanningFacade::cachedAttachment(const std::string& cost_mode, int seed, double density,
                                                             std::optional<std::chrono::steady_clock::time_point> deadline) {
  if (setup_.attachment.name.empty()) return static_cast<SemanticAttachment*>(nullptr);
  const int s = seed >= 0 ? seed : -1;
  const double d = density > 0 ? density : -1.0;
  const Key key{cost_mode, s, d};
  auto it = cache_.find(key);
  if (it != cache_.end()) {
    touch(key);
    return it->second.get();
  }
  // Another cost mode on the same roadmap: share it, if the attachment can.
  if (!cost_mode.empty()) {
    for (auto& [k, att] : cache_) {
      if (std::get<1>(k) != s || std::get<2>(k) != d) continue;
      auto shared = att->withCostMode(cost_mode);
      if (!shared) return shared.status();
      if (*shared) {
        SemanticAttachment* raw = shared->get();
        cache_[key] = std::move(shared).value();
        touch(key);
        return raw;
      }
      break;
    }
  }
  AttachmentSpec spec = setup_.attachment;
  if (!cost_mode.empty()) spec.overrides.push_back("cost_mode=" + cost_mode);
  if (s >= 0) {
    spec.overrides.push_back("seed=" + std::to_string(s));
    spec.overrides.push_back("observation_seed=" + std::to_string(s));
  }
  if (d > 0) {
    std::ostringstream o;
    o.precision(17);
    o << d;
    spec.overrides.push_back("density=" + o.str());
  }
  Result<std::unique_ptr<SemanticAttachment>> made = Status::internal("no attachment made");
  if (setup_.maker) {
    made = setup_.maker(spec, cost_mode);
  } else {
    // The configuration read by create(), with this entry's overrides on top.
    YAML::Node config = YAML::Clone(config_);
    for (size_t i = setup_.attachment.overrides.size(); i < spec.overrides.size(); ++i) {
      Status st = applyOverride(config, spec.overrides[i]);
      if (!st) return st;
    }
    made = makeAttachment(spec.name, config, spec.config_file.empty() ? "<--set overrides>" : spec.config_file,
                          deadline);
  }
  if (!made) return made.status();
  SemanticAttachment* raw = made->get();
  cache_[key] = std::move(made).value();
  touch(key);
  return raw;
}

void PlanningFacade::touch(const Key& key) {
  last_use_[key] = ++uses_;
  const std::size_t bound = std::max<std::size_t>(1, setup_.max_cached_attachments);
  while (cache_.size() > bound) {
    auto oldest = last_use_.end();
    for (auto u = last_use_.begin(); u != last_use_.end(); ++u) {
      if (u->first == key) continue;
      if (oldest == last_use_.end() || u->second < oldest->second) oldest = u;
    }
    if (oldest == last_use_.end()) break;
    cache_.erase(oldest->first);
    last_use_.erase(oldest);
  }
}

Status PlanningFacade::startContext(const PlanRequest& req, GeometricContext* ctx,
                                    std::vector<std::string>* notes) const {
  Waypoint w = *req.start_belief;
  if (!world_) return Status::inputError("start_belief: the planner has no world to place it in");
  const world::World& world = *world_;
  for (double c : w.covariance)
    if (!std::isfinite(c)) return Status::inputError("start_belief: the covariance has a non-finite entry");
  {
    // A covariance is symmetric and positive semi-definite; anything else is
    // an input error, not a belief the planner could find no plan from.
    Eigen::Matrix3d cov;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) cov(r, c) = w.covariance[static_cast<size_t>(r * 3 + c)];
    const double scale = std::max(1e-300, cov.cwiseAbs().maxCoeff());
    if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
      return Status::inputError("start_belief: the covariance is not symmetric (x-y-yaw block of the "
                                "PoseWithCovariance, row-major)");
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (smallest < -1e-12 * scale)
      return Status::inputError("start_belief: the covariance is not positive semi-definite (smallest eigenvalue " +
                                std::to_string(smallest) + "): variances must be >= 0 and correlations within [-1, 1]");
  }
  if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.theta))
    return Status::inputError("start_belief: the mean is not finite");
  {
    const double W = world.mapSpec().width, H = world.mapSpec().height;
    if (w.x < -2.0 || w.y < -2.0 || w.x > W + 2.0 || w.y > H + 2.0)
      return Status::inputError("start_belief (" + std::to_string(w.x) + ", " + std::to_string(w.y) +
                                ") lies outside the map of world '" + world.name() + "' ([0, " + std::to_string(W) +
                                "] x [0, " + std::to_string(H) + "] m, map frame)");
  }
  if (!world.isPointFree(world::Vec2(w.x, w.y), 0.0)) {
    // The robot stands in free space: a mean inside a wall or a desk (an
    // estimate that drifted) is moved to the nearest point where the robot
    // fits, if the belief admits it (within 3 sigma, at most 2 m).
    const double sigma = std::sqrt(std::max(w.covariance[0], w.covariance[4]));
    const double reach = std::min(2.0, 3.0 * sigma);
    const double step = world.map().resolution();
    double best = 1e300;
    world::Vec2 moved(w.x, w.y);
    const int n = static_cast<int>(std::ceil(reach / step));
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const world::Vec2 q(w.x + i * step, w.y + j * step);
        const double d = (q - world::Vec2(w.x, w.y)).norm();
        if (d > reach || d >= best || !world.isPointFree(q, world.robot().radius)) continue;
        best = d;
        moved = q;
      }
    if (best > reach)
      return Status::inputError("start_belief (" + std::to_string(w.x) + ", " + std::to_string(w.y) +
                                ") is not in free space, and no free pose lies within 3 sigma (" +
                                std::to_string(reach) + " m) of it");
    notes->push_back("start belief (" + fixed2(w.x) + ", " + fixed2(w.y) +
                     ") is not in free space; planning from the nearest free pose (" + fixed2(moved.x()) + ", " +
                     fixed2(moved.y()) + "), " + fixed2(best) + " m away (within 3 sigma)");
    w.x = moved.x();
    w.y = moved.y();
  }
  ctx->mean = {w.x, w.y, w.theta};
  ctx->covariance = w.covariance;
  ctx->roadmap_node = -1;
  std::string start_region = world.regionAt(world::Vec2(w.x, w.y));
  // A corridor region is no place of the task domain (no PDDL object): plan
  // from the nearest region that is.
  if (const world::Region* r = world.findRegion(start_region))
    if (r->kind == world::RegionKind::kCorridor) start_region.clear();
  if (start_region.empty()) {
    // Between regions (e.g. in a corridor the domain does not name): the
    // nearest region stands for the robot's place in the task state; the
    // motion module plans from the belief itself. A region still to be
    // achieved (a goal cubicle or room not yet collected/visited, or a lift)
    // never stands for it: the plan would then "achieve" it right here,
    // outside it, or could not go there at all (moves require from != to).
    // The plan's first motion starts from the belief whichever region is named.
    std::set<std::string> excluded;
    for (const auto& r : world.regions())
      if (r.kind == world::RegionKind::kLift || r.kind == world::RegionKind::kCorridor) excluded.insert(r.name);
    for (const auto& g : req.goal_regions) {
      bool done = false;
      for (const auto& f : req.achieved)
        if (!f.args.empty() && f.args.back() == g) done = true;
      if (!done) excluded.insert(g);
    }
    if (excluded.size() >= world.regions().size()) excluded.clear();
    double best = 1e300;
    const world::Vec2 p(w.x, w.y);
    for (const auto& r : world.regions()) {
      if (excluded.count(r.name)) continue;
      for (size_t k = 0; k < r.polygon.size(); ++k) {
        const world::Segment e{r.polygon[k], r.polygon[(k + 1) % r.polygon.size()]};
        const double d = world::pointSegmentDistance(p, e);
        if (d < best) {
          best = d;
          start_region = r.name;
        }
      }
    }
    notes->push_back("start belief is in no region; planning from the nearest, '" + start_region + "' (" +
                     fixed2(best) + " m away)");
  }
  ctx->location = start_region;
  return Status::ok();
}

PlanResult PlanningFacade::plan(const PlanRequest& req) {
  std::lock_guard<std::mutex> lock(mutex_);
  return planLocked(req);
}

PlanResult PlanningFacade::planLocked(const PlanRequest& req) {
  try {
    // Before the domain is read: without an attachment its indirect functions
    // would be the first thing to fail, with a less helpful message.
    if (req.strategy == PlanStrategy::kPetlonLoop && setup_.attachment.name.empty())
      return inputError(kPetlonNeedsAttachment);
    if (!(req.search.time_limit >= 0) || !std::isfinite(req.search.time_limit))
      return inputError("time_limit must be finite and >= 0 s (0 = none), got " +
                        std::to_string(req.search.time_limit));
    if (!(req.search.memory_limit_mb >= 0) || !std::isfinite(req.search.memory_limit_mb))
      return inputError("memory_limit must be finite and >= 0 MB (0 = none), got " +
                        std::to_string(req.search.memory_limit_mb));
    const auto call_start = std::chrono::steady_clock::now();
    // The time limit bounds the whole call: reading, the attachment's
    // construction (its roadmap), grounding and the search.
    std::optional<std::chrono::steady_clock::time_point> deadline;
    // A limit beyond ~30 years would overflow the clock: it is no limit.
    if (req.search.time_limit > 0 && req.search.time_limit < 1e9)
      deadline = call_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(req.search.time_limit));
    // The domain.
    Result<pddl::Domain> domain = Status::inputError("no domain");
    const std::string domain_path = req.domain_path.empty() ? setup_.domain_file : req.domain_path;
    if (!req.domain_text.empty()) domain = pddl::parseDomain(req.domain_text, "<request domain_text>");
    else if (!domain_path.empty()) domain = pddl::loadDomain(domain_path);
    else return inputError("no domain: give domain_path or domain_text (the planner has no default domain)");
    if (!domain) return inputError(domain.status().message());
    // The start belief, if given.
    std::vector<std::string> notes;
    GeometricContext start_ctx;
    if (req.start_belief) {
      Status s = startContext(req, &start_ctx, &notes);
      if (!s) return inputError(s.message());
    }
    // Roadmap edits in force from the start (blocked areas, opened doors).
    std::set<RoadmapEdit> edits;
    for (const auto& e : req.roadmap_edits) {
      if (e.kind == RoadmapEdit::Kind::kBlockedDisc) {
        if (!std::isfinite(e.disc.x) || !std::isfinite(e.disc.y) || !std::isfinite(e.disc.radius) ||
            !(e.disc.radius > 0))
          return inputError("roadmap_edits: blocked disc (" + std::to_string(e.disc.x) + ", " +
                            std::to_string(e.disc.y) + ", " + std::to_string(e.disc.radius) +
                            "): the centre must be finite and the radius finite and > 0 m");
        if (world_) {
          // Absurd for this world: a centre off the map, or a disc wider
          // than the whole map (it would block every path).
          const double w = world_->mapSpec().width, h = world_->mapSpec().height;
          if (e.disc.x < 0 || e.disc.y < 0 || e.disc.x > w || e.disc.y > h || e.disc.radius > std::hypot(w, h))
            return inputError("roadmap_edits: blocked disc " + formatBlockedEdit(e.disc) + " does not fit world '" +
                              world_->name() + "': its centre must lie on the map [0, " + std::to_string(w) +
                              "] x [0, " + std::to_string(h) + "] m and its radius be at most the map's diagonal " +
                              std::to_string(std::hypot(w, h)) + " m");
        }
      } else {
        const world::Door* door = world_ ? world_->findDoor(e.door) : nullptr;
        if (door == nullptr || door->opening != world::Door::Opening::kAutomatic)
          return inputError("roadmap_edits: '" + e.door +
                            "' is neither a blocked area (blocked:X,Y,R) nor an automatic door of world '" +
                            (world_ ? world_->name() : std::string("<none>")) + "'");
      }
      edits.insert(e);
    }
    if (!edits.empty() && setup_.attachment.name.empty())
      return inputError("roadmap edits need an attachment (a motion module that plans around them)");
    // The problem.
    Result<pddl::Problem> problem = Status::inputError("no problem");
    if (!req.problem_text.empty() || !req.problem_path.empty()) {
      if (!req.achieved.empty())
        return inputError("achieved_facts are supported with goal_regions; for a given problem, put them in its :init");
      problem = !req.problem_text.empty() ? pddl::parseProblem(req.problem_text, "<request problem_text>", *domain)
                                          : pddl::loadProblem(req.problem_path, *domain);
    } else if (!req.goal_regions.empty()) {
      if (!world_) return inputError("goal_regions: the planner has no world to generate the problem from");
      ProblemRequest pr;
      pr.goal_regions = req.goal_regions;
      for (const auto& f : req.achieved) pr.achieved.push_back(f.toString());
      if (req.start_belief) {
        if (start_ctx.location.empty())
          return inputError("start_belief lies in no region of world '" + world_->name() + "'");
        pr.start_region = start_ctx.location;
      }
      auto text = makeProblem(*world_, world_file_, pr);
      if (!text) return inputError(text.status().message());
      problem = pddl::parseProblem(*text, "<generated problem>", *domain);
    } else {
      return inputError("no problem: give problem_path, problem_text or goal_regions");
    }
    if (!problem) return inputError(problem.status().message());
    auto att = cachedAttachment(req.cost_mode, req.seed, req.density, deadline);
    if (!att) {
      if (att.status().code() != StatusCode::kTimeLimit) return inputError(att.status().message());
      PlanResult r;
      r.status = PlanStatus::kTimeLimit;
      r.message = "time limit of " + std::to_string(req.search.time_limit) + " s reached: " + att.status().message();
      r.notes = notes;
      return r;
    }
    SemanticAttachment* a = *att;
    pddl::GroundingOptions gopt;
    if (a != nullptr) {
      gopt.indirect_functions = a->indirectFunctions();
      gopt.trigger_functions = a->triggerFunctions();
    }
    gopt.memory_limit_mb = req.search.memory_limit_mb;
    if (deadline) gopt.deadline = *deadline;
    auto gt = pddl::ground(*domain, *problem, gopt);
    if (!gt) {
      if (gt.status().code() == StatusCode::kMemoryLimit || gt.status().code() == StatusCode::kTimeLimit) {
        PlanResult r;
        r.status = gt.status().code() == StatusCode::kMemoryLimit ? PlanStatus::kMemoryLimit : PlanStatus::kTimeLimit;
        r.message = gt.status().message();
        r.notes = notes;
        return r;
      }
      return inputError(gt.status().message());
    }
    // Where the PDDL strays from the BNF but is read as VAL reads it.
    for (const std::vector<std::string>* ws : {&domain->warnings, &problem->warnings, &gt->warnings})
      for (const auto& w : *ws) notes.push_back("PDDL warning: " + w);
    PlannerOptions po = req.search;
    if (deadline) {
      // The search gets what is left of the call's limit.
      const double left = std::chrono::duration<double>(*deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) {
        PlanResult r;
        r.status = PlanStatus::kTimeLimit;
        r.message = "time limit of " + std::to_string(req.search.time_limit) +
                    " s reached before the search: reading, the roadmap and grounding took " +
                    std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - call_start).count()) +
                    " s";
        r.notes = notes;
        return r;
      }
      po.time_limit = left;
    }
    if (req.feasibility) {
      po.feasibility = *req.feasibility;
    } else {
      auto f = configuredFeasibility(config_);
      if (!f) return inputError(f.status().message());
      po.feasibility = *f;
    }
    po.initial_context = a != nullptr ? a->initialContext() : GeometricContext();
    if (req.start_belief) {
      po.initial_context.mean = start_ctx.mean;
      po.initial_context.covariance = start_ctx.covariance;
      po.initial_context.roadmap_node = -1;
      po.initial_context.location = start_ctx.location;
    }
    po.initial_context.roadmap_edits.insert(edits.begin(), edits.end());
    if (!edits.empty()) {
      std::string list;
      for (const auto& e : edits) list += (list.empty() ? "" : ", ") + e.toString();
      notes.push_back("roadmap edits in force from the start: " + list);
    }
    PlanResult result;
    if (req.strategy == PlanStrategy::kPetlonLoop) {
      if (a == nullptr) return inputError(kPetlonNeedsAttachment);
      result = planPetlonLoop(*gt, *a, po);
    } else {
      TemporalPlanner planner(*gt, a, po);
      result = planner.solve();
    }
    result.ground_counts = pddl::describeCounts(*gt);
    result.notes.insert(result.notes.begin(), notes.begin(), notes.end());
    return result;
  } catch (const std::exception& e) {
    return inputError(std::string("internal error while planning: ") + e.what());
  }
}

}  // namespace task
}  // namespace mptp
