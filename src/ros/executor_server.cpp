#include "mptp/ros/executor_server.h"

#include <geometry_msgs/Twist.h>
#include <mptp/PlanTask.h>
#include <std_msgs/Time.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "mptp/execution/mission_record.h"
#include "mptp/execution/obstacle_memory.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

ExecutorServer::ExecutorServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  readParam(pnh_, "plan_service", opt_.plan_service);
  readParam(pnh_, "rate", opt_.rate);
  readParam(pnh_, "eta", opt_.eta);
  readParam(pnh_, "eta_factor", opt_.eta_factor);
  readParam(pnh_, "use_scan", opt_.supervisor.use_scan);
  readParam(pnh_, "scan_range", opt_.scan_range);
  readParam(pnh_, "replan_time_limit", opt_.replan_time_limit);
  readParam(pnh_, "anytime", opt_.anytime);
  readParam(pnh_, "path_follower_config", opt_.path_follower_config);
  readParam(pnh_, "world_file", opt_.world_file);
  readParam(pnh_, "wall_tolerance", opt_.supervisor.wall_tolerance);
  readParam(pnh_, "map_check", opt_.supervisor.map_check);
  readParam(pnh_, "map_match_min", opt_.supervisor.map_match_min);
  readParam(pnh_, "map_check_min_points", opt_.supervisor.map_check_min_points);
  readParam(pnh_, "map_check_time", opt_.supervisor.map_check_time);
  readParam(pnh_, "map_check_sigmas", opt_.supervisor.map_check_sigmas);
  readParam(pnh_, "lost_position_sigma", opt_.supervisor.lost_position_sigma);
  readParam(pnh_, "lost_heading_sigma", opt_.supervisor.lost_heading_sigma);
  readParam(pnh_, "scan_match_recovery", opt_.supervisor.scan_match_recovery);
  readParam(pnh_, "scan_match_after", opt_.supervisor.scan_match_after);
  readParam(pnh_, "scan_match_retry", opt_.supervisor.scan_match_retry);
  readParam(pnh_, "avoid_obstacles", opt_.supervisor.avoid_obstacles);
  readParam(pnh_, "obstacle_cluster", opt_.supervisor.obstacle_cluster);
  readParam(pnh_, "obstacle_margin", opt_.supervisor.obstacle_margin);
  readParam(pnh_, "obstacle_memory", opt_.supervisor.obstacle_memory);
  readParam(pnh_, "look_around_turn", opt_.supervisor.look_around_turn);
  readParam(pnh_, "look_around_speed", opt_.supervisor.look_around_speed);
  readParam(pnh_, "sim_hold_ahead", opt_.sim_hold_ahead);
  readParam(pnh_, "replan_retries", opt_.replan_retries);
  readParam(pnh_, "replan_backoff", opt_.replan_backoff);
  readParam(pnh_, "state_dir", opt_.state_dir);
  readParam(pnh_, "max_replans", exec_opt_.max_replans);
  readParam(pnh_, "wait_scale", exec_opt_.wait_scale);
  readParam(pnh_, "eta_grace", exec_opt_.eta_grace);
  readParam(pnh_, "step_timeout_base", exec_opt_.step_timeout_base);
}

Status ExecutorServer::start() {
  if (!(opt_.rate > 0)) return Status::inputError("~rate must be > 0 Hz");
  if (opt_.replan_retries < 0) return Status::inputError("~replan_retries must be >= 0");
  if (!(opt_.replan_backoff >= 0) || !std::isfinite(opt_.replan_backoff))
    return Status::inputError("~replan_backoff must be a finite number >= 0 s");
  if (opt_.state_dir.empty()) opt_.state_dir = rosHome() + "/mptp_missions";
  auto fo = execution::loadPathFollowerOptions(resolvePackagePath(opt_.path_follower_config));
  if (!fo) return fo.status();
  exec_opt_.follower = *fo;
  Status valid = execution::validateSupervisorOptions(opt_.supervisor);
  if (!valid) return Status::inputError("~" + valid.message());
  if (!opt_.world_file.empty()) {
    auto w = world::World::load(resolvePackagePath(opt_.world_file));
    if (!w) return Status(w.status().code(), "~world_file: " + w.status().message());
    world_ = std::make_unique<world::World>(std::move(w).value());
  }
  exec_opt_.eta = opt_.eta > 0 ? opt_.eta * opt_.eta_factor : 0.0;
  readParam(pnh_, "trace_factor", exec_opt_.trace_factor);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  initial_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 2);
  if (opt_.sim_hold_ahead > 0.0) hold_pub_ = nh_.advertise<std_msgs::Time>("sim_hold", 10);
  belief_sub_ = nh_.subscribe("belief", 10, &ExecutorServer::onBelief, this);
  collision_sub_ = nh_.subscribe("collisions", 100, &ExecutorServer::onCollision, this);
  if (opt_.supervisor.use_scan) scan_sub_ = nh_.subscribe("scan", 5, &ExecutorServer::onScan, this);
  server_ = std::make_unique<actionlib::SimpleActionServer<mptp::ExecutePlanAction>>(
      nh_, "execute_plan", [this](const mptp::ExecutePlanGoalConstPtr& g) { execute(g); }, false);
  server_->start();
  ROS_INFO("executor: serving execute_plan; replans through %s", opt_.plan_service.c_str());
  return Status::ok();
}

void ExecutorServer::onBelief(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  belief_ = *m;
  have_belief_ = true;
  ++belief_count_;
}

void ExecutorServer::onCollision(const mptp::Collision::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A touch that stopped the robot, or any penetration, is a collision.
  if (m->blocked || m->distance < -0.001) ++collisions_since_tick_;
}

void ExecutorServer::onScan(const sensor_msgs::LaserScan::ConstPtr& m) {
  std::vector<Eigen::Vector2d> pts, all, free_rays;
  for (size_t i = 0; i < m->ranges.size(); ++i) {
    const double r = m->ranges[i];
    const double a = m->angle_min + static_cast<double>(i) * m->angle_increment;
    // REP-117: +Inf is a ray that saw nothing within range_max (free space
    // the scan matcher checks candidate poses against).
    if ((std::isinf(r) && r > 0.0) || (std::isfinite(r) && r > m->range_max)) {
      if (m->range_max > 0.0) free_rays.emplace_back(m->range_max * std::cos(a), m->range_max * std::sin(a));
      continue;
    }
    if (!std::isfinite(r) || r < m->range_min) continue;
    all.emplace_back(r * std::cos(a), r * std::sin(a));
    if (r <= opt_.scan_range) pts.push_back(all.back());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  obstacles_.swap(pts);
  scan_all_.swap(all);
  scan_free_.swap(free_rays);
}

void ExecutorServer::stopRobot() { cmd_pub_.publish(geometry_msgs::Twist()); }

void ExecutorServer::holdSim(bool release) {
  if (!(opt_.sim_hold_ahead > 0.0)) return;
  // No /clock yet (just restarted): a hold at 0 + ahead would stop the
  // simulator in its past.
  if (!release && ros::Time::now().isZero()) return;
  std_msgs::Time hold;  // data 0: release
  if (!release) hold.data = ros::Time::now() + ros::Duration(opt_.sim_hold_ahead);
  hold_pub_.publish(hold);
}

void ExecutorServer::resetBelief(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov) {
  geometry_msgs::PoseWithCovarianceStamped reset;
  unsigned long before = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reset = belief_;
    before = belief_count_;
  }
  task::Waypoint w;
  w.x = mean.x();
  w.y = mean.y();
  w.theta = mean.z();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.covariance[static_cast<size_t>(3 * r + c)] = cov(r, c);
  reset.pose = toPoseWithCovariance(w);
  reset.header.stamp = ros::Time::now();
  initial_pose_pub_.publish(reset);
  for (int i = 0; i < 100 && ros::ok(); ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // A new belief at the reset's mean (the filter publishes the reset at
      // once, stamped with its last odometry; the robot may still be
      // braking, hence the tolerance).
      if (belief_count_ > before && std::abs(belief_.pose.pose.position.x - mean.x()) < 0.02 &&
          std::abs(belief_.pose.pose.position.y - mean.y()) < 0.02)
        break;
    }
    holdSim();  // the filter needs an odometry message to publish the reset
    ros::WallDuration(0.02).sleep();
  }
}

bool ExecutorServer::requestPlan(const mptp::ExecutePlanGoal& goal, const execution::PlanExecutor* ex,
                                 const std::vector<std::string>& roadmap_edits,
                                 std::vector<execution::ExecutionStep>* steps, std::string* why) {
  mptp::PlanTask srv;
  srv.request.roadmap_edits = roadmap_edits;
  srv.request.goal_regions = goal.goal_regions;
  srv.request.cost_mode = goal.cost_mode;
  srv.request.time_limit = opt_.replan_time_limit;
  srv.request.anytime = opt_.anytime;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (have_belief_) {
      srv.request.use_start_belief = true;
      srv.request.start_belief = belief_.pose;
    }
  }
  if (ex != nullptr) {
    for (const auto& f : ex->achievedFacts())
      if (f.rfind("(collected", 0) == 0 || f.rfind("(visited", 0) == 0) srv.request.achieved_facts.push_back(f);
  }
  if (!callPlanService(srv, why)) return false;
  if (srv.response.status != mptp::PlanTask::Response::OK) {
    *why = "planner: " + srv.response.message;
    return false;
  }
  *steps = toExecutionSteps(srv.response.plan);
  *why = srv.response.message;
  return true;
}

bool ExecutorServer::callPlanService(mptp::PlanTask& srv, std::string* why) {
  double delay = opt_.replan_backoff;
  for (int attempt = 0;; ++attempt) {
    std::string failure;
    // The first wait covers a planner that is still starting; a retry's
    // wait is its back-off (wall time: sim time may stand still meanwhile).
    const double wait = attempt == 0 ? 30.0 : std::max(delay, 0.1);
    if (!ros::service::waitForService(opt_.plan_service, ros::Duration(wait))) {
      failure = "plan service " + opt_.plan_service + " is not available";
    } else if (!ros::service::call(opt_.plan_service, srv)) {
      failure = "call to " + opt_.plan_service + " failed (the planner died or dropped the connection)";
    } else if (srv.response.status == mptp::PlanTask::Response::TRANSPORT_FAILURE) {
      failure = "planner: " + srv.response.message;
    } else {
      return true;
    }
    if (attempt >= opt_.replan_retries || !ros::ok()) {
      *why = failure + " (" + std::to_string(attempt + 1) + " attempts)";
      return false;
    }
    ROS_WARN("executor: %s; trying again in %.1f s (attempt %d of %d)", failure.c_str(), delay, attempt + 2,
             opt_.replan_retries + 1);
    ros::WallDuration(delay).sleep();
    delay *= 2.0;
  }
}

Eigen::Vector3d ExecutorServer::estimate() {
  std::lock_guard<std::mutex> lock(mutex_);
  const task::Waypoint w = fromPoseWithCovariance(belief_.pose);
  return Eigen::Vector3d(w.x, w.y, w.theta);
}

execution::Perception ExecutorServer::perceive() {
  std::lock_guard<std::mutex> lock(mutex_);
  execution::Perception p;
  p.now = ros::Time::now().toSec();
  const task::Waypoint w = fromPoseWithCovariance(belief_.pose);
  p.estimate = Eigen::Vector3d(w.x, w.y, w.theta);
  p.covariance = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(w.covariance.data());
  p.collided = collisions_since_tick_ > 0;
  collisions_since_tick_ = 0;
  p.near_points = obstacles_;
  p.scan_points = scan_all_;
  p.free_rays = scan_free_;
  return p;
}

void ExecutorServer::execute(const mptp::ExecutePlanGoalConstPtr& goal) {
  execution::Supervisor sup(world_.get(), opt_.supervisor, exec_opt_);
  const execution::PlanExecutor& ex = sup.executor();
  mptp::ExecutePlanResult result;
  const double t0 = ros::Time::now().toSec();
  // The mission record (a goal with a mission_id): read back if an earlier
  // executor ran this mission, rewritten whenever a step completes.
  std::string record_path;
  execution::MissionRecord record;
  bool resumed = false, record_warned = false;
  auto saveRecord = [&]() {
    if (record_path.empty()) return;
    record.achieved_facts = ex.achievedFacts();
    record.steps_executed = ex.stepsExecuted();
    record.replans = ex.replans();
    record.collisions = ex.collisions();
    Status s = execution::saveMissionRecord(record_path, record);
    if (!s && !record_warned) {
      record_warned = true;
      ROS_WARN("executor: %s (the mission goes on, but a restarted executor could not resume it)", s.message().c_str());
    }
  };
  auto finish = [&](int status, const std::string& message) {
    stopRobot();
    holdSim(/*release=*/true);
    if (!record_path.empty()) {
      record.finished = true;
      record.status = status;
      record.message = message;
      saveRecord();
    }
    result.status = status;
    result.message = message;
    result.steps_executed = ex.stepsExecuted();
    result.replans = ex.replans();
    result.collisions = ex.collisions();
    result.execution_time = (ros::Time::now() - ros::Time(t0)).toSec();
    result.achieved_facts = ex.achievedFacts();
    result.events = ex.events();
    ROS_INFO("executor: %s (%d steps, %d replans, %d collisions, %.1f s)", message.c_str(), ex.stepsExecuted(),
             ex.replans(), ex.collisions(), result.execution_time);
    if (status == mptp::ExecutePlanResult::COMPLETED) server_->setSucceeded(result, message);
    else if (status == mptp::ExecutePlanResult::PREEMPTED) server_->setPreempted(result, message);
    else server_->setAborted(result, message);
  };
  if (!goal->mission_id.empty()) {
    auto path = execution::missionRecordPath(opt_.state_dir, goal->mission_id);
    if (!path) return finish(mptp::ExecutePlanResult::BAD_GOAL, "mission_id: " + path.status().message());
    auto old = execution::loadMissionRecord(*path);
    if (old) {
      if (old->mission_id != goal->mission_id || !execution::sameMission(*old, goal->goal_regions, goal->cost_mode))
        return finish(mptp::ExecutePlanResult::BAD_GOAL,
                      "mission_id '" + goal->mission_id + "' names another mission in " + *path +
                          " (other goal regions or cost mode): give this mission its own id");
      if (old->finished) {
        // Answered from the record: the mission is not run twice.
        result.status = old->status;
        result.message = old->message + " (already finished: " + *path + ")";
        result.steps_executed = old->steps_executed;
        result.replans = old->replans;
        result.collisions = old->collisions;
        result.achieved_facts = old->achieved_facts;
        ROS_INFO("executor: mission '%s' %s", goal->mission_id.c_str(), result.message.c_str());
        if (result.status == mptp::ExecutePlanResult::COMPLETED) server_->setSucceeded(result, result.message);
        else server_->setAborted(result, result.message);
        return;
      }
      record = *old;
      ++record.restarts;
      resumed = true;
      sup.restore(old->achieved_facts, old->steps_executed, old->replans, old->collisions);
      std::string facts;
      for (const auto& f : old->achieved_facts) facts += " " + f;
      ROS_WARN("executor: resuming mission '%s' (restart %d) after %d steps; achieved:%s", goal->mission_id.c_str(),
               record.restarts, old->steps_executed, facts.empty() ? " nothing yet" : facts.c_str());
    } else if (old.status().code() != StatusCode::kNotFound) {
      return finish(mptp::ExecutePlanResult::BAD_GOAL, old.status().message() + " (delete it to start the mission afresh)");
    } else {
      record.mission_id = goal->mission_id;
      record.goal_regions = goal->goal_regions;
      record.cost_mode = goal->cost_mode;
    }
    record_path = *path;
    saveRecord();
  }
  holdSim();  // sim time stands still while the first plan is made
  for (int i = 0; i < 200 && ros::ok(); ++i) {  // wait for the first belief
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (have_belief_) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  std::vector<execution::ExecutionStep> steps;
  std::string why;
  if (resumed) {
    // From the current belief, with what is achieved: the goal's plan (if
    // any) started from the mission's start.
    if (goal->goal_regions.empty())
      return finish(mptp::ExecutePlanResult::BAD_GOAL, "a resumed mission needs goal_regions to plan the rest");
    if (!requestPlan(*goal, &ex, {}, &steps, &why))
      return finish(mptp::ExecutePlanResult::FAILED, "no plan for the rest of the resumed mission: " + why);
  } else if (!goal->plan.steps.empty()) {
    steps = toExecutionSteps(goal->plan);
  } else if (!goal->goal_regions.empty()) {
    if (!requestPlan(*goal, nullptr, {}, &steps, &why)) return finish(mptp::ExecutePlanResult::NO_PLAN, "no plan: " + why);
  } else {
    return finish(mptp::ExecutePlanResult::BAD_GOAL, "the goal has neither a plan nor goal_regions");
  }
  Status s = sup.start(steps, estimate(), ros::Time::now().toSec());
  if (!s) return finish(mptp::ExecutePlanResult::BAD_GOAL, s.message());
  ros::Rate rate(opt_.rate);
  size_t last_step = static_cast<size_t>(-1);
  using D = execution::Decision;
  while (ros::ok()) {
    holdSim();
    if (server_->isPreemptRequested()) return finish(mptp::ExecutePlanResult::PREEMPTED, "preempted");
    const execution::Perception p = perceive();
    const execution::SupervisorTick t = sup.tick(p);
    if (t.stop_first) stopRobot();
    for (const auto& line : t.log) ROS_INFO("executor: %s", line.c_str());
    const execution::Action& last = t.actions.back();
    for (const auto& a : t.actions) {
      if (a.decision != D::kRelocalise && a.decision != D::kWiden) continue;
      if (a.decision == D::kWiden) stopRobot();
      ROS_WARN("executor: %s", a.why.c_str());
      resetBelief(a.pose, a.covariance);
    }
    geometry_msgs::Twist cmd;
    cmd.linear.x = last.v;
    cmd.angular.z = last.w;
    cmd_pub_.publish(cmd);
    if (!t.executor.event.empty()) ROS_INFO("executor: %s", t.executor.event.c_str());
    if (ex.stepIndex() != last_step && ex.currentStep() != nullptr) {
      last_step = ex.stepIndex();
      ROS_INFO("executor: step %zu/%zu %s", ex.stepIndex() + 1, ex.stepCount(), ex.currentStep()->toString().c_str());
    }
    mptp::ExecutePlanFeedback fb;
    fb.step_index = static_cast<int>(ex.stepIndex());
    fb.action = ex.currentStep() ? ex.currentStep()->toString() : "";
    fb.progress = ex.progress();
    fb.belief_trace = p.covariance.trace();
    fb.event = t.executor.event;
    // Recorded before it is reported: a client that sees the step done may
    // count on a restarted executor knowing it too.
    if (!record_path.empty() &&
        (ex.stepsExecuted() != record.steps_executed || ex.achievedFacts().size() != record.achieved_facts.size() ||
         ex.replans() != record.replans || ex.collisions() != record.collisions))
      saveRecord();
    server_->publishFeedback(fb);
    if (last.decision == D::kDone) return finish(mptp::ExecutePlanResult::COMPLETED, last.why);
    if (last.decision == D::kAbort) return finish(mptp::ExecutePlanResult::FAILED, last.why);
    if (last.decision == D::kReplanWithBlocks) {
      stopRobot();
      ROS_WARN("executor: %s", last.why.c_str());
      std::vector<std::string> edits = last.edits;
      while (true) {
        std::vector<execution::ExecutionStep> next;
        const bool planned = requestPlan(*goal, &ex, edits, &next, &why);
        const execution::Action answer = sup.onReplan(planned, next, why, estimate(), ros::Time::now().toSec());
        if (answer.decision == D::kAbort) return finish(mptp::ExecutePlanResult::FAILED, answer.why);
        if (answer.decision != D::kReplanWithout) break;
        ROS_WARN("executor: %s", answer.why.c_str());
        edits = answer.edits;  // the blocks still in force (none: wait for the way to clear)
      }
    }
    rate.sleep();
  }
  finish(mptp::ExecutePlanResult::FAILED, "shut down");
}

}  // namespace ros_adapter
}  // namespace mptp
