#include "mptp/ros/motion_server.h"

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>

#include "mptp/ros/markers.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/ros/params.h"
#include "mptp/task/attachment_config.h"

namespace mptp {
namespace ros_adapter {

MotionServer::MotionServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  readParam(pnh_, "world_file", opt_.world_file);
  readParam(pnh_, "attachment", opt_.attachment);
  readParam(pnh_, "attachment_config", opt_.attachment_config);
  readParam(pnh_, "cost_mode", opt_.cost_mode);
  readParam(pnh_, "frame_id", opt_.frame_id);
  readParam(pnh_, "plan_topic", opt_.plan_topic);
  readParam(pnh_, "seed", opt_.seed);
  readParam(pnh_, "density", opt_.density);
  readParam(pnh_, "attachment_set", opt_.attachment_set);
  readParam(pnh_, "publish_views", opt_.publish_views);
}

Status MotionServer::start() {
  world_path_ = resolvePackagePath(opt_.world_file);
  auto w = world::World::load(world_path_);
  if (!w) return w.status();
  world_ = std::move(w).value();
  auto a = attachmentFor("");
  if (!a) return a.status();
  if (opt_.publish_views) {
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    world_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
    roadmap_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("roadmap", 1, true);
    ellipses_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("belief_ellipses", 1, true);
    nav_msgs::OccupancyGrid grid = toOccupancyGrid(world_.map(), opt_.frame_id);
    grid.header.stamp = ros::Time::now();
    map_pub_.publish(grid);
    world_pub_.publish(worldMarkers(world_, opt_.frame_id));
    roadmap_pub_.publish(roadmapMarkers(**a, opt_.frame_id));
    plan_sub_ = nh_.subscribe(opt_.plan_topic, 1, &MotionServer::onPlan, this);
  }
  cost_srv_ = pnh_.advertiseService("motion_cost", &MotionServer::motionCost, this);
  describe_srv_ = pnh_.advertiseService("describe", &MotionServer::describe, this);
  ROS_INFO("belief_prm: attachment '%s' on world '%s', serving %s", opt_.attachment.c_str(), world_.name().c_str(),
           cost_srv_.getService().c_str());
  return Status::ok();
}

Result<task::SemanticAttachment*> MotionServer::attachmentFor(const std::string& cost_mode) {
  const std::string mode = cost_mode.empty() ? opt_.cost_mode : cost_mode;
  auto it = attachments_.find(mode);
  if (it != attachments_.end()) return it->second.get();
  auto overrides = attachmentOverrides(opt_.attachment, mode, opt_.seed, opt_.density, world_path_);
  overrides.insert(overrides.end(), opt_.attachment_set.begin(), opt_.attachment_set.end());
  auto made = task::makeAttachment(opt_.attachment, resolvePackagePath(opt_.attachment_config), overrides);
  if (!made) return made.status();
  task::SemanticAttachment* raw = made->get();
  attachments_[mode] = std::move(made).value();
  return raw;
}

bool MotionServer::motionCost(mptp::MotionCost::Request& req, mptp::MotionCost::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    auto att = attachmentFor(req.cost_mode);
    if (!att) {
      for (size_t i = 0; i < req.queries.size(); ++i) {
        mptp::MotionAnswer a;
        a.ok = false;
        a.error = att.status().message();
        res.answers.push_back(a);
      }
      return true;
    }
    if (req.lower_bounds_only) {
      std::vector<task::AttachmentQuery> qs;
      for (const auto& q : req.queries) qs.push_back(fromMessage(q));
      for (const auto& lb : (*att)->lowerBoundBatch(qs)) {
        mptp::MotionAnswer a;
        a.ok = true;
        for (const auto& [k, v] : lb.byName()) {
          a.value_names.push_back(k);
          a.values.push_back(v);
        }
        res.answers.push_back(a);
      }
      return true;
    }
    // The caller's deadline: a query still running at it answers kTimeLimit
    // (code 4) and is not memoised; cleared again for the next request.
    if (req.time_limit > 0 && std::isfinite(req.time_limit)) {
      (*att)->setDeadline(std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(std::min(req.time_limit, 1e6))));
    }
    struct ClearDeadline {
      task::SemanticAttachment* a;
      ~ClearDeadline() { a->setDeadline(std::nullopt); }
    } clear{*att};
    // Queries may come from different contexts: answer them in order.
    for (const auto& q : req.queries) {
      const Result<task::GeometricContext> ctx = fromMessage(q.context);
      res.answers.push_back(toMessage(ctx ? (*att)->evaluate(fromMessage(q), *ctx)
                                          : Result<task::AttachmentAnswer>(ctx.status())));
    }
  } catch (const std::exception& e) {
    res.answers.clear();
    for (size_t i = 0; i < req.queries.size(); ++i) {
      mptp::MotionAnswer a;
      a.ok = false;
      a.error = std::string("internal error: ") + e.what();
      res.answers.push_back(a);
    }
  }
  return true;
}

bool MotionServer::describe(mptp::DescribeMotion::Request& req, mptp::DescribeMotion::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto att = attachmentFor(req.cost_mode);
  if (!att) {
    res.error = att.status().message();
    return true;
  }
  res.name = (*att)->name();
  for (const auto& f : (*att)->indirectFunctions()) res.indirect_functions.push_back(f);
  for (const auto& f : (*att)->triggerFunctions()) res.trigger_functions.push_back(f);
  res.initial_context = toMessage((*att)->initialContext());
  res.moves_compose = (*att)->movesCompose();
  res.dominance_epsilon = (*att)->beliefDominanceEpsilon();
  res.fingerprint = (*att)->fingerprint();
  return true;
}

void MotionServer::onPlan(const mptp::TaskMotionPlan::ConstPtr& plan) {
  ellipses_pub_.publish(beliefEllipses(*plan, "belief_ellipses"));
}

}  // namespace ros_adapter
}  // namespace mptp
