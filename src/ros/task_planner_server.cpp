#include "mptp/ros/task_planner_server.h"

#include <mptp/TaskMotionPlan.h>
#include <nav_msgs/Path.h>

#include <cmath>
#include <sstream>

#include "mptp/ros/msg_conversions.h"
#include "mptp/ros/params.h"
#include "mptp/ros/service_attachment.h"
#include "mptp/task/plan_request.h"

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
  readParam(pnh, "motion_workers", o.motion_workers);
  readParam(pnh, "motion_reconnect_seconds", o.motion_reconnect_seconds);
  readParam(pnh, "fallback", o.fallback);
  readParam(pnh, "threads", o.threads);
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
  if (opt_.motion_workers < 1)
    return Status::inputError("~motion_workers must be >= 1, found " + std::to_string(opt_.motion_workers));
  if (opt_.threads < 0)
    return Status::inputError("~threads must be >= 0 (0: the number of cores), found " + std::to_string(opt_.threads));
  if (opt_.feasibility != "prune" && opt_.feasibility != "check_final")
    return Status::inputError("~feasibility must be prune or check_final, found '" + opt_.feasibility + "'");
  if (opt_.fallback != "none" && opt_.fallback != "in_process")
    return Status::inputError("~fallback must be none or in_process, found '" + opt_.fallback + "'");
  if (!(opt_.motion_reconnect_seconds >= 0) || !std::isfinite(opt_.motion_reconnect_seconds))
    return Status::inputError("~motion_reconnect_seconds must be a finite number >= 0, found " +
                              std::to_string(opt_.motion_reconnect_seconds));
  auto facade = makeFacade(opt_.attachment_transport == "in_process");
  if (!facade) return facade.status();
  facade_ = std::move(facade).value();
  if (facade_->world() == nullptr) return Status::inputError("~world_file: a world is required");
  auto a = facade_->attachment(costMode(""));
  if (!a) return a.status();
  plan_pub_ = pnh_.advertise<mptp::TaskMotionPlan>("last_plan", 1, /*latch=*/true);
  path_pub_ = pnh_.advertise<nav_msgs::Path>("plan_path", 1, /*latch=*/true);
  service_ = pnh_.advertiseService("plan", &TaskPlannerServer::plan, this);
  const std::string transport =
      opt_.attachment_transport == "service"
          ? "service, " + std::to_string(opt_.motion_workers) + " worker" + (opt_.motion_workers == 1 ? "" : "s") +
                (opt_.fallback == "in_process" ? ", fallback in_process" : "")
          : "in_process, " + (opt_.threads == 0 ? std::string("threads = cores") : std::to_string(opt_.threads) + " threads");
  ROS_INFO("task_planner: world '%s', domain %s, attachment '%s' (%s), serving %s",
           facade_->world()->name().c_str(), opt_.domain_file.c_str(), opt_.attachment.c_str(), transport.c_str(),
           service_.getService().c_str());
  return Status::ok();
}

Result<std::unique_ptr<task::PlanningFacade>> TaskPlannerServer::makeFacade(bool in_process) const {
  task::PlanningSetup setup;
  setup.world_file = resolvePackagePath(opt_.world_file);
  setup.domain_file = resolvePackagePath(opt_.domain_file);
  setup.attachment.name = opt_.attachment;
  setup.attachment.config_file = resolvePackagePath(opt_.attachment_config);
  setup.attachment.overrides = attachmentOverrides(opt_.attachment, "", opt_.seed, opt_.density, setup.world_file);
  setup.attachment.overrides.insert(setup.attachment.overrides.end(), opt_.attachment_set.begin(),
                                    opt_.attachment_set.end());
  if (!in_process) {
    setup.maker = [this](const task::AttachmentSpec& spec, const std::string& mode) {
      (void)spec;  // the workers hold the module and its configuration
      return makeServiceAttachment(nh_, workerServices(opt_.motion_service, opt_.motion_workers), mode, 30.0,
                                   opt_.motion_reconnect_seconds);
    };
  }
  return task::PlanningFacade::create(std::move(setup));
}

std::string TaskPlannerServer::costMode(const std::string& requested) const {
  // The table attachment has no cost modes (and takes no cost_mode key).
  if (opt_.attachment == "table") return "";
  return requested.empty() ? opt_.cost_mode : requested;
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
  if (req.time_limit < 0) {
    fail(res, mptp::PlanTask::Response::INPUT_ERROR, "time_limit must be >= 0 s (0 = the node's default), got " + std::to_string(req.time_limit));
    return true;
  }
  task::PlanRequest pr;
  pr.domain_path = req.domain_path.empty() ? "" : resolvePackagePath(req.domain_path);
  pr.domain_text = req.domain_text;
  pr.problem_path = req.problem_path.empty() ? "" : resolvePackagePath(req.problem_path);
  pr.problem_text = req.problem_text;
  pr.goal_regions = req.goal_regions;
  for (const auto& f : req.achieved_facts) {
    auto atom = task::parseFactAtom(f);
    if (!atom) {
      fail(res, mptp::PlanTask::Response::INPUT_ERROR, "achieved_facts: " + atom.status().message());
      return true;
    }
    pr.achieved.push_back(*atom);
  }
  if (req.use_start_belief) {
    const auto& q = req.start_belief.pose.orientation;
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (!std::isfinite(norm) || norm < 1e-6) {
      std::ostringstream m;
      m << "start_belief.pose.orientation (x " << q.x << ", y " << q.y << ", z " << q.z << ", w " << q.w
        << ") is not a rotation: a quaternion needs a finite, non-zero norm (e.g. w: 1 for yaw 0)";
      fail(res, mptp::PlanTask::Response::INPUT_ERROR, m.str());
      return true;
    }
    pr.start_belief = fromPoseWithCovariance(req.start_belief);
  }
  for (const auto& e : req.roadmap_edits) {
    auto edit = task::parseRoadmapEdit(e);
    if (!edit) {
      fail(res, mptp::PlanTask::Response::INPUT_ERROR, "roadmap_edits: " + edit.status().message());
      return true;
    }
    pr.roadmap_edits.push_back(*edit);
  }
  pr.cost_mode = costMode(req.cost_mode);
  if (!req.strategy.empty()) {
    auto strategy = task::parsePlanStrategy(req.strategy);
    if (!strategy) {
      fail(res, mptp::PlanTask::Response::INPUT_ERROR, "strategy: " + strategy.status().message());
      return true;
    }
    pr.strategy = *strategy;
  }
  pr.search.mode = req.anytime ? task::SearchMode::kAnytime : task::SearchMode::kOptimal;
  pr.search.time_limit = req.time_limit > 0 ? req.time_limit : opt_.time_limit;
  pr.search.memory_limit_mb = opt_.memory_limit_mb;
  pr.search.epsilon = opt_.epsilon;
  pr.search.defer_attachment_calls = opt_.defer_attachment_calls;
  pr.search.threads = opt_.threads;
  pr.feasibility = opt_.feasibility == "check_final" ? task::FeasibilityPolicy::kCheckFinal
                                                     : task::FeasibilityPolicy::kPrune;
  const ros::WallTime t0 = ros::WallTime::now();
  task::PlanResult result = facade_->plan(pr);
  if (result.status == task::PlanStatus::kTransportFailure && opt_.fallback == "in_process") {
    // The same request with the module in this node, in the time left.
    ROS_WARN("task_planner: %s; planning again in-process (~fallback: in_process)", result.message.c_str());
    const std::string lost = result.message;
    Status made;
    if (fallback_facade_ == nullptr) {
      auto f = makeFacade(/*in_process=*/true);
      if (f) fallback_facade_ = std::move(f).value();
      else made = f.status();
    }
    // It must be the module the workers were: else the plan could differ.
    if (made) {
      auto remote = facade_->attachment(pr.cost_mode);
      auto local = fallback_facade_->attachment(pr.cost_mode);
      if (!local) made = local.status();
      else if (remote && (*remote)->fingerprint() != (*local)->fingerprint())
        made = Status(StatusCode::kTransportFailure, "the in-process module differs from the workers' (fingerprint " +
                                                         (*local)->fingerprint() + ", workers " + (*remote)->fingerprint() + ")");
    }
    const double spent = (ros::WallTime::now() - t0).toSec();
    if (!made) {
      result = task::PlanResult();
      result.status = task::PlanStatus::kTransportFailure;
      result.message = lost + "; the in-process fallback failed: " + made.message();
    } else if (pr.search.time_limit > 0 && spent >= pr.search.time_limit) {
      result = task::PlanResult();
      result.status = task::PlanStatus::kTimeLimit;
      result.message = lost + "; no time left for the in-process fallback (" + std::to_string(spent) + " s spent)";
    } else {
      if (pr.search.time_limit > 0) pr.search.time_limit -= spent;
      result = fallback_facade_->plan(pr);
      result.notes.push_back("planned in-process (~fallback: in_process) after a transport failure: " + lost);
    }
  }
  for (const auto& n : result.notes) ROS_INFO("task_planner: %s", n.c_str());
  if (result.status == task::PlanStatus::kInputError) {
    fail(res, mptp::PlanTask::Response::INPUT_ERROR, result.message);
    return true;
  }
  res.plan = toMessage(result, opt_.frame_id);
  res.notes = result.notes;
  res.status = result.exitCode();
  res.message = result.message;
  ROS_INFO("task_planner: %s, cost %.3f, %zu steps, %.3f s", task::planStatusName(result.status), result.cost,
           result.steps.size(), result.stats.total_seconds);
  if (result.hasPlan()) {
    plan_pub_.publish(res.plan);
    path_pub_.publish(toPath(result, opt_.frame_id));
  }
  return true;
}

}  // namespace ros_adapter
}  // namespace mptp
