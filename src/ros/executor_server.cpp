#include "mptp/ros/executor_server.h"

#include <geometry_msgs/Twist.h>
#include <mptp/PlanTask.h>
#include <std_msgs/Time.h>

#include <cmath>
#include <sstream>

#include "mptp/execution/obstacle_memory.h"
#include "mptp/ros/params.h"
#include "mptp/ros/plan_conversions.h"

namespace mptp {
namespace ros_adapter {

namespace {
std::vector<execution::ExecutionStep> toSteps(const mptp::TaskMotionPlan& plan) {
  std::vector<execution::ExecutionStep> steps;
  for (const auto& s : plan.steps) {
    execution::ExecutionStep e;
    e.action = s.action;
    e.args = s.arguments;
    e.duration = s.duration;
    for (const auto& p : s.path) {
      const task::Waypoint w = fromPoseWithCovariance(p);
      e.path.emplace_back(w.x, w.y, w.theta);
      e.planned_trace.push_back(w.covariance[0] + w.covariance[4] + w.covariance[8]);
    }
    steps.push_back(std::move(e));
  }
  return steps;
}
}  // namespace

ExecutorServer::ExecutorServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  readParam(pnh_, "plan_service", opt_.plan_service);
  readParam(pnh_, "rate", opt_.rate);
  readParam(pnh_, "eta", opt_.eta);
  readParam(pnh_, "eta_factor", opt_.eta_factor);
  readParam(pnh_, "use_scan", opt_.use_scan);
  readParam(pnh_, "scan_range", opt_.scan_range);
  readParam(pnh_, "replan_time_limit", opt_.replan_time_limit);
  readParam(pnh_, "anytime", opt_.anytime);
  readParam(pnh_, "path_follower_config", opt_.path_follower_config);
  readParam(pnh_, "world_file", opt_.world_file);
  readParam(pnh_, "wall_tolerance", opt_.wall_tolerance);
  readParam(pnh_, "map_check", opt_.map_check);
  readParam(pnh_, "map_match_min", opt_.map_match_min);
  readParam(pnh_, "map_check_min_points", opt_.map_check_min_points);
  readParam(pnh_, "map_check_time", opt_.map_check_time);
  readParam(pnh_, "map_check_sigmas", opt_.map_check_sigmas);
  readParam(pnh_, "lost_position_sigma", opt_.lost_position_sigma);
  readParam(pnh_, "lost_heading_sigma", opt_.lost_heading_sigma);
  readParam(pnh_, "scan_match_recovery", opt_.scan_match_recovery);
  readParam(pnh_, "scan_match_after", opt_.scan_match_after);
  readParam(pnh_, "scan_match_retry", opt_.scan_match_retry);
  readParam(pnh_, "avoid_obstacles", opt_.avoid_obstacles);
  readParam(pnh_, "obstacle_cluster", opt_.obstacle_cluster);
  readParam(pnh_, "obstacle_margin", opt_.obstacle_margin);
  readParam(pnh_, "obstacle_memory", opt_.obstacle_memory);
  readParam(pnh_, "look_around_turn", opt_.look_around_turn);
  readParam(pnh_, "look_around_speed", opt_.look_around_speed);
  readParam(pnh_, "sim_hold_ahead", opt_.sim_hold_ahead);
  readParam(pnh_, "max_replans", exec_opt_.max_replans);
  readParam(pnh_, "wait_scale", exec_opt_.wait_scale);
  readParam(pnh_, "eta_grace", exec_opt_.eta_grace);
  readParam(pnh_, "step_timeout_base", exec_opt_.step_timeout_base);
}

Status ExecutorServer::start() {
  if (!(opt_.rate > 0)) return Status::inputError("~rate must be > 0 Hz");
  if (opt_.look_around_turn > 0.0 && !(opt_.look_around_speed > 0.0))
    return Status::inputError("~look_around_speed must be > 0 rad/s when ~look_around_turn is > 0");
  auto fo = execution::loadPathFollowerOptions(resolvePackagePath(opt_.path_follower_config));
  if (!fo) return fo.status();
  exec_opt_.follower = *fo;
  if (!(opt_.wall_tolerance >= 0)) return Status::inputError("~wall_tolerance must be >= 0 m");
  if (!opt_.world_file.empty()) {
    auto w = world::World::load(resolvePackagePath(opt_.world_file));
    if (!w) return Status(w.status().code(), "~world_file: " + w.status().message());
    world_ = std::make_unique<world::World>(std::move(w).value());
  }
  exec_opt_.eta = opt_.eta > 0 ? opt_.eta * opt_.eta_factor : 0.0;
  readParam(pnh_, "trace_factor", exec_opt_.trace_factor);
  if (!(opt_.map_match_min >= 0 && opt_.map_match_min <= 1)) return Status::inputError("~map_match_min must be in [0, 1]");
  if (!(opt_.map_check_time > 0)) return Status::inputError("~map_check_time must be > 0 s");
  if (!(opt_.map_check_sigmas > 0)) return Status::inputError("~map_check_sigmas must be > 0");
  if (!(opt_.lost_position_sigma > 0) || !(opt_.lost_heading_sigma > 0))
    return Status::inputError("~lost_position_sigma and ~lost_heading_sigma must be > 0");
  if (!(opt_.obstacle_cluster > 0)) return Status::inputError("~obstacle_cluster must be > 0 m");
  if (!(opt_.obstacle_margin >= 0)) return Status::inputError("~obstacle_margin must be >= 0 m");
  if (!(opt_.obstacle_memory >= 0)) return Status::inputError("~obstacle_memory must be >= 0 s");
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  initial_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 2);
  if (opt_.sim_hold_ahead > 0.0) hold_pub_ = nh_.advertise<std_msgs::Time>("sim_hold", 10);
  belief_sub_ = nh_.subscribe("belief", 10, &ExecutorServer::onBelief, this);
  collision_sub_ = nh_.subscribe("collisions", 100, &ExecutorServer::onCollision, this);
  if (opt_.use_scan) scan_sub_ = nh_.subscribe("scan", 5, &ExecutorServer::onScan, this);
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
  if (!ros::service::waitForService(opt_.plan_service, ros::Duration(30.0))) {
    *why = "plan service " + opt_.plan_service + " is not available";
    return false;
  }
  if (!ros::service::call(opt_.plan_service, srv)) {
    *why = "call to " + opt_.plan_service + " failed";
    return false;
  }
  if (srv.response.status != 0) {
    *why = "planner: " + srv.response.message;
    return false;
  }
  *steps = toSteps(srv.response.plan);
  *why = srv.response.message;
  return true;
}

void ExecutorServer::execute(const mptp::ExecutePlanGoalConstPtr& goal) {
  mptp::ExecutePlanResult result;
  auto finish = [&](int status, const std::string& message, const execution::PlanExecutor& ex, double t0) {
    stopRobot();
    holdSim(/*release=*/true);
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
    if (status == 0) server_->setSucceeded(result, message);
    else if (status == 6) server_->setPreempted(result, message);
    else server_->setAborted(result, message);
  };
  execution::PlanExecutor ex(exec_opt_);
  holdSim();  // sim time stands still while the first plan is made
  // Wait for the first belief.
  for (int i = 0; i < 200 && ros::ok(); ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (have_belief_) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  const double t0 = ros::Time::now().toSec();
  auto estimate = [&](double* trace) {
    std::lock_guard<std::mutex> lock(mutex_);
    const task::Waypoint w = fromPoseWithCovariance(belief_.pose);
    *trace = w.covariance[0] + w.covariance[4] + w.covariance[8];
    return Eigen::Vector3d(w.x, w.y, w.theta);
  };
  auto covariance = [&]() {
    std::lock_guard<std::mutex> lock(mutex_);
    const task::Waypoint w = fromPoseWithCovariance(belief_.pose);
    return Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(w.covariance.data()));
  };
  std::vector<execution::ExecutionStep> steps;
  std::string why;
  if (!goal->plan.steps.empty()) {
    steps = toSteps(goal->plan);
  } else if (!goal->goal_regions.empty()) {
    if (!requestPlan(*goal, nullptr, {}, &steps, &why)) return finish(2, "no plan: " + why, ex, t0);
  } else {
    return finish(3, "the goal has neither a plan nor goal_regions", ex, t0);
  }
  double trace = 0;
  Status s = ex.setPlan(steps, estimate(&trace), ros::Time::now().toSec());
  if (!s) return finish(3, s.message(), ex, t0);
  ros::Rate rate(opt_.rate);
  size_t last_step = static_cast<size_t>(-1);
  double mismatch_since = -1.0;  // sim time since the scan disagrees with the map
  double scan_match_next = 0.0;  // no scan-match recovery before this sim time
  execution::ObstacleMemory blocked(opt_.obstacle_memory);  // parked obstacles to plan around
  double look_until = -1.0;       // turning on the spot for another view until this sim time
  bool look_match_pending = false;
  double look_sign = 1.0;
  while (ros::ok()) {
    holdSim();
    if (server_->isPreemptRequested()) return finish(6, "preempted", ex, t0);
    int collided = 0;
    std::vector<Eigen::Vector2d> obstacles, scan_all, scan_free;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      collided = collisions_since_tick_;
      collisions_since_tick_ = 0;
      obstacles = obstacles_;
      scan_all = scan_all_;
      scan_free = scan_free_;
    }
    const Eigen::Vector3d est = estimate(&trace);
    // Scan points on the map's walls (placed with the estimate) only stop the
    // robot before contact; the rest (other robots, closed doors) are avoided.
    std::vector<Eigen::Vector2d> walls;
    if (world_) {
      std::vector<Eigen::Vector2d> others;
      const double c = std::cos(est.z()), sn = std::sin(est.z());
      for (const auto& p : obstacles) {
        const world::Vec2 m(est.x() + c * p.x() - sn * p.y(), est.y() + sn * p.x() + c * p.y());
        (world_->map().clearance(m) <= opt_.wall_tolerance ? walls : others).push_back(p);
      }
      obstacles.swap(others);
    }
    const double now = ros::Time::now().toSec();
    bool lost = false, relocalised = false;
    std::string lost_why;
    // Recovery: held up for a while in front of what the estimate says is
    // open space? Match the scan against the map within the belief's window.
    const double held = ex.follower().heldSince();
    // In front of a door, being held up is expected (a closed leaf, which
    // the map does not have; a human door opens after a wait).
    bool near_door = false;
    if (world_)
      for (const auto& d : world_->doors())
        if (d.opening != world::Door::Opening::kOpen && (d.center - est.head<2>()).norm() < 2.0)
          near_door = true;
    const bool held_long = held >= 0.0 && now - held >= opt_.scan_match_after && now >= scan_match_next;
    const bool look_done = look_match_pending && now >= look_until;
    if (world_ && opt_.scan_match_recovery && !near_door && (held_long || look_done)) {
      stopRobot();
      look_match_pending = false;
      auto match = execution::matchScan(world_->map(), scan_all, est, covariance(), execution::ScanMatchOptions{}, scan_free);
      scan_match_next = now + opt_.scan_match_retry;
      if (match && match->accepted) {
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(2);
        os << "re-localised by scan matching: (" << est.x() << ", " << est.y() << ", " << est.z() << ") -> ("
           << match->pose.x() << ", " << match->pose.y() << ", " << match->pose.z() << "), " << match->hits << "/"
           << match->points << " scan points on walls (" << match->hits_at_mean << " before)";
        ROS_WARN("executor: %s", os.str().c_str());
        resetBelief(match->pose, match->covariance);
        relocalised = true;
        lost_why = os.str();
      } else if (match) {
        const bool look = opt_.look_around_turn > 0.0 && !look_done;
        ROS_INFO("executor: held up for %.1f s; scan match rejected (%d/%d points on walls, %d at the estimate)%s",
                 held >= 0.0 ? now - held : 0.0, match->hits, match->points, match->hits_at_mean,
                 look ? "; turning on the spot for another view" : "");
        if (look) {
          // Another view of the walls (e.g. along a corridor, which fixes the
          // position along it) often settles an ambiguous match: turn on the
          // spot, alternating sides, and match again at once.
          look_sign = -look_sign;
          look_until = now + opt_.look_around_turn / opt_.look_around_speed;
          look_match_pending = true;
        }
      }
    }
    // Localisation integrity: do the scan's points fall on the map's walls?
    const bool moving = ex.currentStep() != nullptr && execution::isMotionAction(ex.currentStep()->action);
    if (!relocalised && world_ && opt_.map_check && moving && static_cast<int>(scan_all.size()) >= opt_.map_check_min_points) {
      const double c = std::cos(est.z()), sn = std::sin(est.z());
      const Eigen::Matrix3d cov = covariance();
      const double var_pos = std::max(cov(0, 0), cov(1, 1)), var_th = cov(2, 2);
      // A point is consistent with the map if it lies on a wall within the
      // belief's own map_check_sigmas-sigma error of a point at that range:
      // only an error beyond what the belief admits counts.
      int on_walls = 0;
      for (const auto& p : scan_all) {
        const world::Vec2 m(est.x() + c * p.x() - sn * p.y(), est.y() + sn * p.x() + c * p.y());
        const double sigma = std::sqrt(std::max(0.0, var_pos) + p.squaredNorm() * std::max(0.0, var_th));
        if (world_->map().clearance(m) <= std::max(opt_.wall_tolerance, opt_.map_check_sigmas * sigma)) ++on_walls;
      }
      const double match = static_cast<double>(on_walls) / static_cast<double>(scan_all.size());
      if (match < opt_.map_match_min) {
        if (mismatch_since < 0) mismatch_since = now;
        if (now - mismatch_since >= opt_.map_check_time) {
          std::ostringstream os;
          os.precision(2);
          os << "localisation disagrees with the map (" << 100.0 * match << " % of " << scan_all.size()
             << " scan points on walls)";
          lost = true;
          lost_why = os.str();
        }
      } else {
        mismatch_since = -1.0;
      }
    } else {
      mismatch_since = -1.0;
    }
    const auto tick = lost || relocalised ? ex.abortStep(lost_why)
                           : ex.tick(est, trace, now, collided > 0, opt_.use_scan ? &obstacles : nullptr,
                                     opt_.use_scan && world_ ? &walls : nullptr);
    if (lost && tick.status == execution::ExecutorTick::Status::kNeedReplan) {
      // Widen the belief around the same mean, so that the replan starts from
      // an honest uncertainty (and re-localises at landmarks).
      stopRobot();
      double trace_now = 0.0;
      const Eigen::Vector3d mean = estimate(&trace_now);
      Eigen::Matrix3d cov = covariance();
      const double vp = opt_.lost_position_sigma * opt_.lost_position_sigma;
      const double vh = opt_.lost_heading_sigma * opt_.lost_heading_sigma;
      cov(0, 0) = std::max(cov(0, 0), vp);
      cov(1, 1) = std::max(cov(1, 1), vp);
      cov(2, 2) = std::max(cov(2, 2), vh);
      ROS_WARN("executor: %s; widening the belief (initialpose) before replanning", lost_why.c_str());
      resetBelief(mean, cov);
      mismatch_since = -1.0;
    }
    geometry_msgs::Twist cmd;
    cmd.linear.x = tick.v;
    cmd.angular.z = tick.w;
    if (now < look_until && tick.status == execution::ExecutorTick::Status::kRunning) {
      cmd.linear.x = 0.0;  // a turn on the spot is free of contact for the round base
      cmd.angular.z = look_sign * opt_.look_around_speed;
    }
    cmd_pub_.publish(cmd);
    if (!tick.event.empty()) ROS_INFO("executor: %s", tick.event.c_str());
    if (ex.stepIndex() != last_step && ex.currentStep() != nullptr) {
      last_step = ex.stepIndex();
      ROS_INFO("executor: step %zu/%zu %s", ex.stepIndex() + 1, ex.stepCount(), ex.currentStep()->toString().c_str());
    }
    mptp::ExecutePlanFeedback fb;
    fb.step_index = static_cast<int>(ex.stepIndex());
    fb.action = ex.currentStep() ? ex.currentStep()->toString() : "";
    fb.progress = ex.progress();
    fb.belief_trace = trace;
    fb.event = tick.event;
    server_->publishFeedback(fb);
    using S = execution::ExecutorTick::Status;
    if (tick.status == S::kDone) return finish(0, "mission complete", ex, t0);
    if (tick.status == S::kFailed) return finish(1, "failed: " + ex.lastFailure(), ex, t0);
    if (tick.status == S::kNeedReplan) {
      stopRobot();
      if (world_ && opt_.scan_match_recovery && ex.lastFailure().rfind("path blocked", 0) == 0) {
        // Blocked by a wall the estimate did not expect: re-localise on the
        // map first, if the scan says clearly where the robot is.
        std::vector<Eigen::Vector2d> pts, free_rays;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          pts = scan_all_;
          free_rays = scan_free_;
        }
        const Eigen::Vector3d here = estimate(&trace);
        auto match = execution::matchScan(world_->map(), pts, here, covariance(), execution::ScanMatchOptions{}, free_rays);
        if (match && match->accepted) {
          ROS_WARN("executor: re-localised by scan matching before replanning: (%.2f, %.2f, %.2f) -> (%.2f, %.2f, "
                   "%.2f), %d/%d scan points on walls (%d before)",
                   here.x(), here.y(), here.z(), match->pose.x(), match->pose.y(), match->pose.z(), match->hits,
                   match->points, match->hits_at_mean);
          resetBelief(match->pose, match->covariance);
        }
      }
      // Held up by an obstacle (not a wall) until the step failed: plan
      // around it (a robot parked in a doorway) rather than along it again.
      const std::string& failure = ex.lastFailure();
      const bool timed_out = failure.rfind("time-out", 0) == 0 && held >= 0.0;
      const bool blocked_by_obstacle =
          failure.rfind("path blocked", 0) == 0 && failure.find("obstacle ahead") != std::string::npos;
      std::string around;
      if (world_ && opt_.avoid_obstacles && (timed_out || blocked_by_obstacle)) {
        if (auto disc = execution::obstacleDisc(obstacles, est, opt_.obstacle_cluster, opt_.obstacle_margin)) {
          blocked.add(*disc, now);
          std::ostringstream os;
          os.setf(std::ios::fixed);
          os.precision(2);
          os << "around obstacle at (" << disc->x << ", " << disc->y << ") r " << disc->radius << " m";
          around = os.str();
        }
      }
      const std::vector<std::string> edits = blocked.edits(now);
      ROS_WARN("executor: %s; replanning from the current belief%s%s", failure.c_str(), around.empty() ? "" : ", ",
               around.c_str());
      std::vector<execution::ExecutionStep> next;
      bool planned = requestPlan(*goal, &ex, edits, &next, &why);
      std::string replan_note = failure;
      if (!planned && !edits.empty()) {
        // No way round: forget the blocks and wait it out on the usual plan.
        std::string list;
        for (const auto& e : edits) list += (list.empty() ? "" : " ") + e;
        ex.noteEvent(std::string("no plan around the blocked area") + (edits.size() > 1 ? "s" : "") + " (" + list +
                     "): " + why +
                     "; replanning without it, to wait for the way to clear");
        ROS_WARN("executor: no plan around %s (%s); replanning without it", list.c_str(), why.c_str());
        blocked.clear();
        around.clear();
        planned = requestPlan(*goal, &ex, {}, &next, &why);
      } else if (!edits.empty()) {
        replan_note += ", " + (around.empty() ? "keeping clear of " + std::to_string(edits.size()) + " blocked area(s)"
                                              : around);
      }
      if (!planned) return finish(1, "replanning failed: " + why, ex, t0);
      ex.noteReplan(replan_note);
      s = ex.setPlan(next, estimate(&trace), ros::Time::now().toSec());
      if (!s) return finish(1, "the new plan cannot be executed: " + s.message(), ex, t0);
    }
    rate.sleep();
  }
  finish(1, "shut down", ex, t0);
}

}  // namespace ros_adapter
}  // namespace mptp
