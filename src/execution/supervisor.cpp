#include "mptp/execution/supervisor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mptp/execution/scan_matcher.h"

namespace mptp {
namespace execution {

const char* decisionName(Decision d) {
  switch (d) {
    case Decision::kContinue: return "continue";
    case Decision::kRelocalise: return "re-localise";
    case Decision::kWiden: return "widen";
    case Decision::kTurnForView: return "turn for a view";
    case Decision::kReplanWithBlocks: return "replan with blocks";
    case Decision::kReplanWithout: return "replan without blocks";
    case Decision::kDone: return "done";
    case Decision::kAbort: return "abort";
  }
  return "?";
}

Status validateSupervisorOptions(const SupervisorOptions& o) {
  if (!(o.wall_tolerance >= 0)) return Status::inputError("wall_tolerance must be >= 0 m");
  if (!(o.map_match_min >= 0 && o.map_match_min <= 1)) return Status::inputError("map_match_min must be in [0, 1]");
  if (!(o.map_check_time > 0)) return Status::inputError("map_check_time must be > 0 s");
  if (!(o.map_check_sigmas > 0)) return Status::inputError("map_check_sigmas must be > 0");
  if (!(o.lost_position_sigma > 0) || !(o.lost_heading_sigma > 0))
    return Status::inputError("lost_position_sigma and lost_heading_sigma must be > 0");
  if (!(o.obstacle_cluster > 0)) return Status::inputError("obstacle_cluster must be > 0 m");
  if (!(o.obstacle_margin >= 0)) return Status::inputError("obstacle_margin must be >= 0 m");
  if (!(o.obstacle_memory >= 0)) return Status::inputError("obstacle_memory must be >= 0 s");
  if (o.look_around_turn > 0.0 && !(o.look_around_speed > 0.0))
    return Status::inputError("look_around_speed must be > 0 rad/s when look_around_turn is > 0");
  return Status::ok();
}

namespace {
world::Vec2 toMap(const Eigen::Vector3d& est, const Eigen::Vector2d& p) {
  const double c = std::cos(est.z()), s = std::sin(est.z());
  return world::Vec2(est.x() + c * p.x() - s * p.y(), est.y() + s * p.x() + c * p.y());
}
std::string fixed2(double v) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << v;
  return os.str();
}
}  // namespace

Supervisor::Supervisor(const world::World* world, SupervisorOptions options, PlanExecutorOptions executor_options)
    : world_(world), opt_(options), ex_(executor_options), blocked_(options.obstacle_memory) {}

Status Supervisor::start(const std::vector<ExecutionStep>& steps, const Eigen::Vector3d& estimate, double now) {
  return ex_.setPlan(steps, estimate, now);
}

bool Supervisor::tryRelocalise(const Perception& p, Action* out, std::string* log) const {
  auto match = matchScan(world_->map(), p.scan_points, p.estimate, p.covariance, ScanMatchOptions{}, p.free_rays);
  if (!match) return false;
  std::ostringstream os;
  if (match->accepted) {
    const Eigen::Vector3d& e = p.estimate;
    os << "(" << fixed2(e.x()) << ", " << fixed2(e.y()) << ", " << fixed2(e.z()) << ") -> (" << fixed2(match->pose.x())
       << ", " << fixed2(match->pose.y()) << ", " << fixed2(match->pose.z()) << "), " << match->hits << "/"
       << match->points << " scan points on walls (" << match->hits_at_mean << " before)";
    out->decision = Decision::kRelocalise;
    out->pose = match->pose;
    out->covariance = match->covariance;
  } else {
    os << match->hits << "/" << match->points << " points on walls, " << match->hits_at_mean << " at the estimate";
  }
  *log = os.str();
  return match->accepted;
}

SupervisorTick Supervisor::tick(const Perception& p) {
  SupervisorTick out;
  const Eigen::Vector3d& est = p.estimate;
  const double now = p.now;
  const double trace = p.covariance.trace();
  // Scan points on the map's walls (placed with the estimate) only stop the
  // robot before contact; the rest (other robots, closed doors) are avoided.
  std::vector<Eigen::Vector2d> obstacles = p.near_points, walls;
  if (world_) {
    std::vector<Eigen::Vector2d> others;
    for (const auto& q : obstacles) (world_->map().clearance(toMap(est, q)) <= opt_.wall_tolerance ? walls : others).push_back(q);
    obstacles.swap(others);
  }
  bool lost = false, relocalised = false;
  std::string lost_why;
  // Recovery: held up for a while in front of what the estimate says is open
  // space? Match the scan against the map within the belief's window. In
  // front of a door, being held up is expected (a closed leaf, which the map
  // does not have; a human door opens after a wait).
  const double held = ex_.follower().heldSince();
  bool near_door = false;
  if (world_)
    for (const auto& d : world_->doors())
      if (d.opening != world::Door::Opening::kOpen && (d.center - est.head<2>()).norm() < 2.0) near_door = true;
  const bool held_long = held >= 0.0 && now - held >= opt_.scan_match_after && now >= scan_match_next_;
  const bool look_done = look_match_pending_ && now >= look_until_;
  if (world_ && opt_.scan_match_recovery && !near_door && (held_long || look_done)) {
    out.stop_first = true;
    look_match_pending_ = false;
    scan_match_next_ = now + opt_.scan_match_retry;
    Action reset;
    std::string log;
    if (tryRelocalise(p, &reset, &log)) {
      reset.why = "re-localised by scan matching: " + log;
      lost_why = reset.why;
      relocalised = true;
      out.actions.push_back(reset);
    } else if (!log.empty()) {
      const bool look = opt_.look_around_turn > 0.0 && !look_done;
      if (look) {
        // Another view of the walls (e.g. along a corridor, which fixes the
        // position along it) often settles an ambiguous match: turn on the
        // spot, alternating sides, and match again at once.
        look_sign_ = -look_sign_;
        look_until_ = now + opt_.look_around_turn / opt_.look_around_speed;
        look_match_pending_ = true;
      }
      std::ostringstream os;
      os << "held up for " << fixed2(held >= 0.0 ? now - held : 0.0) << " s; scan match rejected (" << log << ")"
         << (look ? "; turning on the spot for another view" : "");
      out.log.push_back(os.str());
    }
  }
  // Localisation integrity: do the scan's points fall on the map's walls?
  const bool moving = ex_.currentStep() != nullptr && isMotionAction(ex_.currentStep()->action);
  if (!relocalised && world_ && opt_.map_check && moving &&
      static_cast<int>(p.scan_points.size()) >= opt_.map_check_min_points) {
    const double var_pos = std::max(p.covariance(0, 0), p.covariance(1, 1)), var_th = p.covariance(2, 2);
    // A point is consistent with the map if it lies on a wall within the
    // belief's own map_check_sigmas-sigma error of a point at that range:
    // only an error beyond what the belief admits counts.
    int on_walls = 0;
    for (const auto& q : p.scan_points) {
      const double sigma = std::sqrt(std::max(0.0, var_pos) + q.squaredNorm() * std::max(0.0, var_th));
      if (world_->map().clearance(toMap(est, q)) <= std::max(opt_.wall_tolerance, opt_.map_check_sigmas * sigma))
        ++on_walls;
    }
    const double match = static_cast<double>(on_walls) / static_cast<double>(p.scan_points.size());
    if (match < opt_.map_match_min) {
      if (mismatch_since_ < 0) mismatch_since_ = now;
      if (now - mismatch_since_ >= opt_.map_check_time) {
        std::ostringstream os;
        os.precision(2);
        os << "localisation disagrees with the map (" << 100.0 * match << " % of " << p.scan_points.size()
           << " scan points on walls)";
        lost = true;
        lost_why = os.str();
      }
    } else {
      mismatch_since_ = -1.0;
    }
  } else {
    mismatch_since_ = -1.0;
  }
  const ExecutorTick t = lost || relocalised ? ex_.abortStep(lost_why)
                                             : ex_.tick(est, trace, now, p.collided, opt_.use_scan ? &obstacles : nullptr,
                                                        opt_.use_scan && world_ ? &walls : nullptr);
  out.executor = t;
  if (lost && t.status == ExecutorTick::Status::kNeedReplan) {
    // Widen the belief around the same mean, so that the replan starts from
    // an honest uncertainty (and re-localises at landmarks).
    Action widen;
    widen.decision = Decision::kWiden;
    widen.pose = est;
    widen.covariance = p.covariance;
    const double vp = opt_.lost_position_sigma * opt_.lost_position_sigma;
    const double vh = opt_.lost_heading_sigma * opt_.lost_heading_sigma;
    widen.covariance(0, 0) = std::max(widen.covariance(0, 0), vp);
    widen.covariance(1, 1) = std::max(widen.covariance(1, 1), vp);
    widen.covariance(2, 2) = std::max(widen.covariance(2, 2), vh);
    widen.why = lost_why + "; widening the belief (initialpose) before replanning";
    out.actions.push_back(widen);
    mismatch_since_ = -1.0;
  }
  using S = ExecutorTick::Status;
  Action last;
  if (t.status == S::kDone) {
    last.decision = Decision::kDone;
    last.why = "mission complete";
  } else if (t.status == S::kFailed) {
    last.decision = Decision::kAbort;
    last.why = "failed: " + ex_.lastFailure();
  } else if (t.status == S::kNeedReplan) {
    const FailureKind kind = ex_.lastFailureKind();
    if (world_ && opt_.scan_match_recovery && kind == FailureKind::kPathBlocked) {
      // Blocked by a wall the estimate did not expect: re-localise on the map
      // first, if the scan says clearly where the robot is.
      Action reset;
      std::string log;
      if (tryRelocalise(p, &reset, &log)) {
        reset.why = "re-localised by scan matching before replanning: " + log;
        out.actions.push_back(reset);
      }
    }
    // Held up by an obstacle (not a wall) until the step failed: plan around
    // it (a robot parked in a doorway) rather than along it again.
    const bool timed_out = kind == FailureKind::kTimeOut && held >= 0.0;
    const bool blocked_by_obstacle = kind == FailureKind::kPathBlocked && ex_.lastFailureObstacleAhead();
    around_.clear();
    if (world_ && opt_.avoid_obstacles && (timed_out || blocked_by_obstacle)) {
      if (auto disc = obstacleDisc(obstacles, est, opt_.obstacle_cluster, opt_.obstacle_margin)) {
        blocked_.add(*disc, now);
        around_ = "around obstacle at (" + fixed2(disc->x) + ", " + fixed2(disc->y) + ") r " + fixed2(disc->radius) + " m";
      }
    }
    pending_edits_ = blocked_.edits(now);
    replan_note_ = ex_.lastFailure();
    last.decision = Decision::kReplanWithBlocks;
    last.edits = pending_edits_;
    last.why = ex_.lastFailure() + "; replanning from the current belief" + (around_.empty() ? "" : ", ") + around_;
  } else {
    last.decision = Decision::kContinue;
    last.v = t.v;
    last.w = t.w;
    if (now < look_until_ && t.status == S::kRunning) {
      last.decision = Decision::kTurnForView;
      last.v = 0.0;  // a turn on the spot is free of contact for the round base
      last.w = look_sign_ * opt_.look_around_speed;
    }
  }
  out.actions.push_back(last);
  return out;
}

Action Supervisor::onReplan(bool planned, const std::vector<ExecutionStep>& steps, const std::string& why,
                            const Eigen::Vector3d& estimate, double now) {
  Action a;
  if (!planned && pending_edits_.size() > 1 && blocked_.size() > 1) {
    // No way round them all: the disc recorded first is the one most likely
    // to have cleared (the newest is what the robot is facing now), so ask
    // again around the others.
    std::string list;
    for (const auto& e : pending_edits_) list += (list.empty() ? "" : " ") + e;
    const std::string dropped = blocked_.forgetOldest();
    pending_edits_ = blocked_.edits(now);
    ex_.noteEvent("no plan around the blocked areas (" + list + "): " + why + "; forgetting the oldest, " + dropped +
                  ", and replanning around the rest");
    a.decision = Decision::kReplanWithout;
    a.edits = pending_edits_;
    a.why = "no plan around " + list + " (" + why + "); replanning without the oldest, " + dropped;
    return a;
  }
  if (!planned && !pending_edits_.empty()) {
    // No way round: forget the blocks and wait it out on the usual plan.
    std::string list;
    for (const auto& e : pending_edits_) list += (list.empty() ? "" : " ") + e;
    ex_.noteEvent(std::string("no plan around the blocked area") + (pending_edits_.size() > 1 ? "s" : "") + " (" +
                  list + "): " + why + "; replanning without it, to wait for the way to clear");
    blocked_.clear();
    around_.clear();
    pending_edits_.clear();
    a.decision = Decision::kReplanWithout;
    a.why = "no plan around " + list + " (" + why + "); replanning without it";
    return a;
  }
  if (!planned) {
    a.decision = Decision::kAbort;
    a.why = "replanning failed: " + why;
    return a;
  }
  std::string note = replan_note_;
  if (!pending_edits_.empty())
    note += ", " + (around_.empty() ? "keeping clear of " + std::to_string(pending_edits_.size()) + " blocked area(s)"
                                    : around_);
  ex_.noteReplan(note);
  pending_edits_.clear();
  Status s = ex_.setPlan(steps, estimate, now);
  if (!s) {
    a.decision = Decision::kAbort;
    a.why = "the new plan cannot be executed: " + s.message();
    return a;
  }
  a.decision = Decision::kContinue;
  a.why = "replanned: " + note;
  return a;
}

}  // namespace execution
}  // namespace mptp
