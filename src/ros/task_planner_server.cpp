#include "mptp/ros/task_planner_server.h"

#include <mptp/TaskMotionPlan.h>
#include <nav_msgs/Path.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>

#include "mptp/motion/motion_context.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/ros/params.h"
#include "mptp/ros/plan_conversions.h"
#include "mptp/ros/service_attachment.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/problem_generator.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace ros_adapter {

TaskPlannerOptions readTaskPlannerOptions(const ros::NodeHandle& pnh) {
  TaskPlannerOptions o;
  readParam(pnh, "world_file", o.world_file);
  readParam(pnh, "domain_file", o.domain_file);
  readParam(pnh, "attachment", o.attachment);
  readParam(pnh, "attachment_config", o.attachment_config);
  readParam(pnh, "attachment_transport", o.attachment_transport);
  readParam(pnh, "motion_service", o.motion_service);
  readParam(pnh, "cost_mode", o.cost_mode);
  readParam(pnh, "frame_id", o.frame_id);
  readParam(pnh, "time_limit", o.time_limit);
  readParam(pnh, "memory_limit_mb", o.memory_limit_mb);
  readParam(pnh, "epsilon", o.epsilon);
  readParam(pnh, "feasibility", o.feasibility);
  readParam(pnh, "seed", o.seed);
  readParam(pnh, "density", o.density);
  readParam(pnh, "attachment_set", o.attachment_set);
  readParam(pnh, "defer_attachment_calls", o.defer_attachment_calls);
  return o;
}

TaskPlannerServer::TaskPlannerServer(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), opt_(readTaskPlannerOptions(pnh)) {}

Status TaskPlannerServer::start() {
  if (opt_.attachment_transport != "in_process" && opt_.attachment_transport != "service")
    return Status::inputError("~attachment_transport must be in_process or service, found '" +
                              opt_.attachment_transport + "'");
  if (opt_.feasibility != "prune" && opt_.feasibility != "check_final")
    return Status::inputError("~feasibility must be prune or check_final, found '" + opt_.feasibility + "'");
  world_path_ = resolvePackagePath(opt_.world_file);
  auto w = world::World::load(world_path_);
  if (!w) return w.status();
  world_ = std::move(w).value();
  auto a = attachmentFor("");
  if (!a) return a.status();
  plan_pub_ = pnh_.advertise<mptp::TaskMotionPlan>("last_plan", 1, /*latch=*/true);
  path_pub_ = pnh_.advertise<nav_msgs::Path>("plan_path", 1, /*latch=*/true);
  service_ = pnh_.advertiseService("plan", &TaskPlannerServer::plan, this);
  ROS_INFO("task_planner: world '%s', domain %s, attachment '%s' (%s), serving %s", world_.name().c_str(),
           opt_.domain_file.c_str(), opt_.attachment.c_str(), opt_.attachment_transport.c_str(),
           service_.getService().c_str());
  return Status::ok();
}

Result<task::SemanticAttachment*> TaskPlannerServer::attachmentFor(const std::string& cost_mode) {
  const std::string mode = cost_mode.empty() ? opt_.cost_mode : cost_mode;
  auto it = attachments_.find(mode);
  if (it != attachments_.end()) return it->second.get();
  auto overrides = attachmentOverrides(opt_.attachment, mode, opt_.seed, opt_.density, world_path_);
  overrides.insert(overrides.end(), opt_.attachment_set.begin(), opt_.attachment_set.end());
  std::unique_ptr<task::SemanticAttachment> att;
  if (opt_.attachment_transport == "service") {
    auto made = makeServiceAttachment(nh_, opt_.motion_service, opt_.attachment,
                                      resolvePackagePath(opt_.attachment_config), overrides, mode);
    if (!made) return made.status();
    att = std::move(made).value();
  } else {
    auto made = task::makeAttachment(opt_.attachment, resolvePackagePath(opt_.attachment_config), overrides);
    if (!made) return made.status();
    att = std::move(made).value();
  }
  task::SemanticAttachment* raw = att.get();
  attachments_[mode] = std::move(att);
  return raw;
}

namespace {
void fail(mptp::PlanTask::Response& res, int code, const std::string& message) {
  res.status = code;
  res.message = message;
  res.plan.status = code;
  res.plan.message = message;
  ROS_WARN("task_planner: request refused (status %d): %s", code, message.c_str());
}
}  // namespace

bool TaskPlannerServer::plan(mptp::PlanTask::Request& req, mptp::PlanTask::Response& res) {
  try {
    if (req.time_limit < 0) {
      fail(res, 3, "time_limit must be >= 0 s (0 = the node's default), got " + std::to_string(req.time_limit));
      return true;
    }
    // The domain.
    Result<pddl::Domain> domain = Status::inputError("no domain");
    if (!req.domain_text.empty()) domain = pddl::parseDomain(req.domain_text, "<request domain_text>");
    else domain = pddl::loadDomain(resolvePackagePath(req.domain_path.empty() ? opt_.domain_file : req.domain_path));
    if (!domain) {
      fail(res, 3, domain.status().message());
      return true;
    }
    // The start belief, if given.
    task::GeometricContext start_ctx;
    bool have_start = false;
    std::string start_region;
    if (req.use_start_belief) {
      task::Waypoint w = fromPoseWithCovariance(req.start_belief);
      if (!world_.isPointFree(world::Vec2(w.x, w.y), 0.0)) {
        // The robot stands in free space: a mean inside a wall or a desk (an
        // estimate that drifted) is moved to the nearest point where the
        // robot fits, if the belief admits it (within 3 sigma, at most 2 m).
        const double sigma = std::sqrt(std::max(w.covariance[0], w.covariance[4]));
        const double reach = std::min(2.0, 3.0 * sigma);
        const double step = world_.map().resolution();
        double best = 1e300;
        world::Vec2 moved(w.x, w.y);
        const int n = static_cast<int>(std::ceil(reach / step));
        for (int i = -n; i <= n; ++i)
          for (int j = -n; j <= n; ++j) {
            const world::Vec2 q(w.x + i * step, w.y + j * step);
            const double d = (q - world::Vec2(w.x, w.y)).norm();
            if (d > reach || d >= best || !world_.isPointFree(q, world_.robot().radius)) continue;
            best = d;
            moved = q;
          }
        if (best > reach) {
          fail(res, 3, "start_belief (" + std::to_string(w.x) + ", " + std::to_string(w.y) +
                           ") is not in free space, and no free pose lies within 3 sigma (" + std::to_string(reach) +
                           " m) of it");
          return true;
        }
        ROS_WARN("task_planner: start belief (%.2f, %.2f) is not in free space; planning from the nearest free "
                 "pose (%.2f, %.2f), %.2f m away (within 3 sigma)", w.x, w.y, moved.x(), moved.y(), best);
        w.x = moved.x();
        w.y = moved.y();
      }
      start_ctx.mean = {w.x, w.y, w.theta};
      start_ctx.covariance = w.covariance;
      start_ctx.roadmap_node = -1;
      start_region = world_.regionAt(world::Vec2(w.x, w.y));
      // A corridor region is no place of the task domain (no PDDL object):
      // plan from the nearest region that is.
      if (const world::Region* r = world_.findRegion(start_region))
        if (r->kind == "corridor") start_region.clear();
      if (start_region.empty()) {
        // Between regions (e.g. in a corridor the domain does not name): the
        // nearest region stands for the robot's place in the task state; the
        // motion module plans from the belief itself.
        // A region still to be achieved (a goal cubicle or room not yet
        // collected/visited, or a lift) never stands for it: the plan would
        // then "achieve" it right here, outside it, or could not go there at
        // all (moves require from != to). The plan's first motion starts from
        // the belief whichever region is named.
        std::set<std::string> excluded;
        for (const auto& r : world_.regions())
          if (r.kind == "lift" || r.kind == "corridor") excluded.insert(r.name);
        for (const auto& g : req.goal_regions) {
          bool done = false;
          for (const auto& f : req.achieved_facts) {
            const size_t sp = f.find_last_of(" (");
            const std::string last = f.substr(sp == std::string::npos ? 0 : sp + 1);
            if (last == g + ")") done = true;
          }
          if (!done) excluded.insert(g);
        }
        if (excluded.size() >= world_.regions().size()) excluded.clear();
        double best = 1e300;
        const world::Vec2 p(w.x, w.y);
        for (const auto& r : world_.regions()) {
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
        ROS_INFO("task_planner: start belief is in no region; planning from the nearest, '%s' (%.2f m away)",
                 start_region.c_str(), best);
      }
      start_ctx.location = start_region;
      have_start = true;
    }
    // Roadmap edits in force from the start (blocked areas).
    for (const auto& e : req.roadmap_edits) {
      if (motion::isBlockedEdit(e)) {
        auto d = motion::parseBlockedEdit(e);
        if (!d) {
          fail(res, 3, "roadmap_edits: " + d.status().message());
          return true;
        }
        continue;
      }
      const world::Door* door = world_.findDoor(e);
      if (door == nullptr || door->opening != world::Door::Opening::kAutomatic) {
        fail(res, 3, "roadmap_edits: '" + e + "' is neither a blocked area (blocked:X,Y,R) nor an automatic door of world '" +
                         world_.name() + "'");
        return true;
      }
    }
    // The problem.
    Result<pddl::Problem> problem = Status::inputError("no problem");
    if (!req.problem_text.empty() || !req.problem_path.empty()) {
      if (!req.achieved_facts.empty()) {
        fail(res, 3, "achieved_facts are supported with goal_regions; for a given problem, put them in its :init");
        return true;
      }
      problem = !req.problem_text.empty() ? pddl::parseProblem(req.problem_text, "<request problem_text>", *domain)
                                          : pddl::loadProblem(resolvePackagePath(req.problem_path), *domain);
    } else if (!req.goal_regions.empty()) {
      task::ProblemRequest pr;
      pr.goal_regions = req.goal_regions;
      pr.achieved = req.achieved_facts;
      if (have_start) {
        if (start_region.empty()) {
          fail(res, 3, "start_belief lies in no region of world '" + world_.name() + "'");
          return true;
        }
        pr.start_region = start_region;
      }
      auto text = task::makeProblem(world_, world_path_, pr);
      if (!text) {
        fail(res, 3, text.status().message());
        return true;
      }
      problem = pddl::parseProblem(*text, "<generated problem>", *domain);
    } else {
      fail(res, 3, "no problem: give problem_path, problem_text or goal_regions");
      return true;
    }
    if (!problem) {
      fail(res, 3, problem.status().message());
      return true;
    }
    auto att = attachmentFor(req.cost_mode);
    if (!att) {
      fail(res, 3, att.status().message());
      return true;
    }
    task::SemanticAttachment* attachment = *att;
    pddl::GroundingOptions gopt;
    gopt.indirect_functions = attachment->indirectFunctions();
    gopt.trigger_functions = attachment->triggerFunctions();
    auto gt = pddl::ground(*domain, *problem, gopt);
    if (!gt) {
      fail(res, 3, gt.status().message());
      return true;
    }
    task::PlannerOptions po;
    po.mode = req.anytime ? task::SearchMode::kAnytime : task::SearchMode::kOptimal;
    po.time_limit = req.time_limit > 0 ? req.time_limit : opt_.time_limit;
    po.memory_limit_mb = opt_.memory_limit_mb;
    po.epsilon = opt_.epsilon;
    po.defer_attachment_calls = opt_.defer_attachment_calls;
    po.feasibility = opt_.feasibility == "check_final" ? task::FeasibilityPolicy::kCheckFinal
                                                       : task::FeasibilityPolicy::kPrune;
    po.initial_context = attachment->initialContext();
    if (have_start) {
      po.initial_context.mean = start_ctx.mean;
      po.initial_context.covariance = start_ctx.covariance;
      po.initial_context.roadmap_node = -1;
      po.initial_context.location = start_ctx.location;
    }
    po.initial_context.roadmap_edits.insert(req.roadmap_edits.begin(), req.roadmap_edits.end());
    if (!req.roadmap_edits.empty()) {
      std::string list;
      for (const auto& e : req.roadmap_edits) list += (list.empty() ? "" : ", ") + e;
      ROS_INFO("task_planner: roadmap edits in force from the start: %s", list.c_str());
    }
    task::TemporalPlanner planner(*gt, attachment, po);
    const task::PlanResult result = planner.solve();
    res.plan = toMessage(result, opt_.frame_id);
    res.status = result.exitCode();
    res.message = result.message;
    ROS_INFO("task_planner: %s, cost %.3f, %zu steps, %.3f s", task::planStatusName(result.status), result.cost,
             result.steps.size(), result.stats.total_seconds);
    if (result.hasPlan()) {
      plan_pub_.publish(res.plan);
      path_pub_.publish(toPath(result, opt_.frame_id));
    }
  } catch (const std::exception& e) {
    fail(res, 3, std::string("internal error while planning: ") + e.what());
  }
  return true;
}

}  // namespace ros_adapter
}  // namespace mptp
