#include "mptp/execution/monte_carlo.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "mptp/common/stable_hash.h"
#include "mptp/motion/belief_propagation.h"

namespace mptp {
namespace execution {

using mptp::wrapAngle;

const char* noiseCorrelationName(NoiseCorrelation c) {
  return c == NoiseCorrelation::kPerEdge ? "per_edge" : "per_increment";
}

Result<NoiseCorrelation> parseNoiseCorrelation(const std::string& name) {
  if (name == "per_edge") return NoiseCorrelation::kPerEdge;
  if (name == "per_increment") return NoiseCorrelation::kPerIncrement;
  return Status::inputError("noise correlation: expected per_edge or per_increment, found '" + name + "'");
}

Status validateMonteCarloOptions(const MonteCarloOptions& o) {
  if (o.runs < 1) return Status::inputError("monte carlo: runs must be >= 1");
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) return Status::inputError("monte carlo: dt must be > 0");
  if (!(o.observation_period >= o.dt)) return Status::inputError("monte carlo: observation_period must be >= dt");
  if (!(o.leg_timeout > 0.0)) return Status::inputError("monte carlo: leg_timeout must be > 0");
  if (o.trace_every < 1) return Status::inputError("monte carlo: trace_every must be >= 1");
  return validatePathFollowerOptions(o.follower);
}

std::uint64_t runSeed(std::uint64_t seed, int run) {
  return mptp::splitmix64(mptp::splitmix64(seed) ^ (0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(run) + 1)));
}

bool isNavigationAction(const std::string& a) {
  return a == "goto_region" || a == "goto_lift" || a == "goto_room" || a == "goto_door" ||
         a == "goto_room_via_door";
}

std::string navigationTarget(const std::string& action, const std::vector<std::string>& args) {
  if (args.empty()) return "";
  if (action == "goto_room_via_door" && args.size() >= 2) return args[1];
  return args.back();
}

Result<PlanFile> loadPlanJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::notFound(path + ": cannot open the plan file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);  // JSON is read as YAML flow style
  } catch (const YAML::Exception& e) {
    return Status::inputError(path + ": not a plan JSON: " + e.what());
  }
  if (!root.IsMap() || !root["steps"] || !root["steps"].IsSequence())
    return Status::inputError(path + ": key 'steps': missing or not a list (expected mptp_plan --json output)");
  PlanFile plan;
  try {
    plan.status = root["status"] ? root["status"].as<std::string>() : "";
    plan.cost = root["cost"] ? root["cost"].as<double>() : 0.0;
    for (const auto& s : root["steps"]) {
      PlanLeg leg;
      leg.action = s["action"].as<std::string>();
      if (s["arguments"])
        for (const auto& a : s["arguments"]) leg.args.push_back(a.as<std::string>());
      leg.target = navigationTarget(leg.action, leg.args);
      leg.cost = s["cost"] ? s["cost"].as<double>() : 0.0;
      if (s["motion_plan"]) {
        for (const auto& w : s["motion_plan"]) {
          leg.waypoints.emplace_back(w["x"].as<double>(), w["y"].as<double>(), w["theta"].as<double>());
          Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
          if (w["covariance"] && w["covariance"].size() == 9)
            for (int k = 0; k < 9; ++k) c(k / 3, k % 3) = w["covariance"][static_cast<size_t>(k)].as<double>();
          leg.covariances.push_back(c);
        }
      }
      plan.steps.push_back(std::move(leg));
    }
  } catch (const YAML::Exception& e) {
    return Status::inputError(path + ": malformed step: " + e.what());
  }
  return plan;
}

PlanFile planFileFromResult(const task::PlanResult& result) {
  PlanFile pf;
  pf.status = task::planStatusName(result.status);
  pf.cost = result.cost;
  for (const auto& s : result.steps) {
    PlanLeg leg;
    leg.action = s.action;
    leg.args = s.args;
    leg.target = navigationTarget(s.action, s.args);
    leg.cost = s.cost;
    for (const auto& w : s.motion_plan) {
      leg.waypoints.emplace_back(w.x, w.y, w.theta);
      Eigen::Matrix3d c;
      for (int k = 0; k < 9; ++k) c(k / 3, k % 3) = w.covariance[static_cast<size_t>(k)];
      leg.covariances.push_back(c);
    }
    pf.steps.push_back(std::move(leg));
  }
  return pf;
}

ExecutionScenario scenarioFromPlan(const PlanFile& plan, const world::World& world, const std::string& name) {
  ExecutionScenario sc;
  sc.name = name;
  sc.start.mean = world.robot().start;
  sc.start.cov = world.robot().start_covariance;
  for (const auto& s : plan.steps) {
    if (!isNavigationAction(s.action)) continue;
    if (s.action == "goto_door" && !s.args.empty()) sc.open_doors.insert(s.args.back());
    if (s.action == "goto_room_via_door" && s.args.size() >= 3) sc.open_doors.insert(s.args[2]);
    if (!s.waypoints.empty()) sc.legs.push_back(s);
  }
  return sc;
}

Result<std::vector<motion::MotionAnswer>> replayPlan(motion::BeliefPrm& prm, const std::vector<PlanLeg>& steps,
                                                     motion::CostMode mode) {
  std::vector<motion::MotionAnswer> out;
  motion::MotionContext ctx = prm.initialContext();
  for (const auto& s : steps) {
    if (!isNavigationAction(s.action)) continue;
    auto ans = s.action == "goto_door" ? prm.gotoDoor(ctx, s.target, mode) : prm.gotoRegion(ctx, s.target, mode);
    if (!ans) return Status(ans.status().code(), "replaying (" + s.action + " ... " + s.target + "): " + ans.status().message());
    ctx = ans->successor;
    out.push_back(std::move(ans).value());
  }
  return out;
}

PlanLeg legFromAnswer(const motion::MotionAnswer& a, const std::string& action) {
  PlanLeg leg;
  leg.action = action;
  leg.target = a.query.target;
  leg.args = {a.query.target};
  leg.cost = a.cost;
  for (const auto& p : a.path) {
    leg.waypoints.push_back(p.pose);
    leg.covariances.push_back(p.belief.cov);
  }
  return leg;
}

MonteCarlo::MonteCarlo(const world::World& world, const belief::BeliefParams& params, MonteCarloOptions options)
    : world_(world), params_(params), options_(std::move(options)) {}

bool MonteCarlo::collides(const Eigen::Vector2d& p, const std::set<std::string>& open_doors) const {
  world::DoorState doors;
  doors.open = open_doors;
  return !world_.isPointFree(p, world_.robot().radius, doors);
}

namespace {

/// A sample of N(0, cov) (cov positive semidefinite).
Eigen::Vector3d sampleGaussian(const Eigen::Matrix3d& cov, mptp::Random& rng) {
  const auto d = drawLastFirst<3>([&](std::size_t) { return rng.normal(); });
  const Eigen::Vector3d n(d[0], d[1], d[2]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(belief::symmetrise(cov));
  const Eigen::Vector3d sd = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return es.eigenvectors() * sd.cwiseProduct(n);
}

}  // namespace

Result<RunResult> MonteCarlo::run(const ExecutionScenario& sc, int run_index) const {
  Status valid = validateMonteCarloOptions(options_);
  if (!valid) return valid;
  const MonteCarloOptions& o = options_;
  RunResult r;
  r.run = run_index;
  r.seed = runSeed(o.seed, run_index);
  mptp::Random rng(r.seed);

  const belief::MotionModel mm(params_.motion);
  const belief::ObservationModel om(params_.observation);
  const belief::Ekf ekf(mm, om);
  const motion::BeliefPropagator prop(world_, params_);
  world::DoorState doors;
  doors.open = sc.open_doors;
  PathFollowerOptions fo = o.follower;
  fo.robot_radius = world_.robot().radius;

  const double sigma_b = params_.motion.heading_bias_stddev;
  // The run's heading-rate bias (a gyro's residual bias over one power-up).
  const double bias = o.motion_noise && sigma_b > 0.0 ? sigma_b * rng.normal() : 0.0;
  belief::Belief est = sc.start;
  Eigen::Vector3d truth = est.mean;
  if (o.sample_start) {
    truth += sampleGaussian(est.cov, rng);
    truth(2) = wrapAngle(truth(2));
  }
  double t = 0.0, next_obs = o.observation_period, nees_sum = 0.0;
  long nees_n = 0;
  auto record = [&](bool force) {
    if (force || r.ticks % o.trace_every == 0) r.trace.push_back(TraceSample{t, truth, est.mean});
  };
  record(true);
  bool stop = false;
  r.completed = true;
  for (size_t li = 0; li < sc.legs.size() && !stop; ++li) {
    const PlanLeg& leg = sc.legs[li];
    if (leg.waypoints.size() < 2) continue;  // start already in the goal region
    r.final_goal = leg.waypoints.back();
    std::vector<Eigen::Vector3d> wps(leg.waypoints.begin() + 1, leg.waypoints.end());
    PathFollower follower(fo);
    Status st = follower.setPath(wps, est.mean, t);
    if (!st) return Status(st.code(), sc.name + " leg " + std::to_string(li) + ": " + st.message());
    size_t segment = follower.currentWaypoint();
    double driven = 0.0;  // S: control size driven on the current edge
    double edge_time = 0.0;  // tau: time on the current edge
    const auto standardNormal3 = [&rng]() {
      const auto d = drawLastFirst<3>([&](std::size_t) { return rng.normal(); });
      return Eigen::Vector3d(d[0], d[1], d[2]);
    };
    Eigen::Vector3d xi = standardNormal3();
    const double leg_start = t;
    while (true) {
      const FollowCommand cmd = follower.update(est.mean, t);
      if (cmd.status == FollowStatus::kReached) break;
      if (cmd.status != FollowStatus::kRunning) {
        r.completed = false;
        r.failure = "leg " + std::to_string(li) + ": follower " + followStatusName(cmd.status) + ": " +
                    follower.statusMessage();
        stop = true;
        break;
      }
      if (t - leg_start > o.leg_timeout) {
        r.completed = false;
        r.failure = "leg " + std::to_string(li) + ": timeout";
        stop = true;
        break;
      }
      if (follower.currentWaypoint() != segment) {
        segment = follower.currentWaypoint();
        driven = 0.0;
        edge_time = 0.0;
        xi = standardNormal3();
      }
      const Eigen::Vector3d u(0.5 * cmd.w * o.dt, cmd.v * o.dt, 0.5 * cmd.w * o.dt);
      const double size = u.cwiseAbs().sum();
      // Truth: the odometry's u less the run's heading-rate bias, plus W's noise.
      const Eigen::Vector3d u_true = u - Eigen::Vector3d(0.5 * bias * o.dt, 0.0, 0.5 * bias * o.dt);
      if (!o.motion_noise) {
        truth = belief::MotionModel::transition(truth, u);
      } else if (o.correlation == NoiseCorrelation::kPerIncrement) {
        truth = mm.sample(truth, u_true, rng);
      } else {
        const Eigen::Vector3d sd = mm.controlNoise(u).diagonal().cwiseMax(0.0).cwiseSqrt();
        truth = belief::MotionModel::transition(truth, u_true + sd.cwiseProduct(xi));
      }
      // Estimate (eq:predict, process noise scaled for the edge correlation).
      double k = 1.0;
      if (o.correlation == NoiseCorrelation::kPerEdge && size > 0.0) k = (2.0 * driven + size) / size;
      const Eigen::Matrix3d F = belief::MotionModel::stateJacobian(est.mean, u);
      const Eigen::Matrix3d V = belief::MotionModel::controlJacobian(est.mean, u);
      Eigen::Matrix3d w = k * mm.controlNoise(u);
      if (sigma_b > 0.0) {
        // The bias per edge, as the planner takes it: heading variance
        // sigma_b^2 tau^2 at time tau into the edge, split over both rotations.
        const double grow = sigma_b * sigma_b * ((edge_time + o.dt) * (edge_time + o.dt) - edge_time * edge_time);
        const Eigen::Vector3d half(0.5, 0.0, 0.5);
        w += grow * half * half.transpose();
      }
      est.cov = belief::symmetrise(F * est.cov * F.transpose() + V * w * V.transpose());
      est.mean = belief::MotionModel::transition(est.mean, u);
      driven += size;
      edge_time += o.dt;
      t += o.dt;
      ++r.ticks;
      // Collision of the true robot.
      if (!r.collided && collides(truth.head<2>(), sc.open_doors)) {
        r.collided = true;
        r.collision_time = t;
        r.collision_point = truth.head<2>();
        r.collision_leg = static_cast<int>(li);
        if (o.stop_on_collision) {
          r.completed = false;
          r.failure = "collision";
          stop = true;
        }
      }
      // Camera.
      if (t >= next_obs - 1e-9) {
        next_obs += o.observation_period;
        for (int idx : prop.observableLandmarks(truth, doors)) {
          const auto& lm = world_.landmarks()[static_cast<size_t>(idx)];
          const Eigen::Vector2d l(lm.x, lm.y);
          // The camera as the model has it: h + the calibrated bias (+ Q's noise).
          const Eigen::Vector2d z = o.observation_noise ? om.simulate(truth, l, rng) : om.expected(truth, l);
          auto upd = ekf.update(est, z, l);
          if (upd) {
            est = *upd;
            ++r.observations;
          } else if (upd.status().code() != StatusCode::kInfeasible) {
            return Status(upd.status().code(), sc.name + " run " + std::to_string(run_index) + ": " +
                                                   upd.status().message());
          }
        }
      }
      auto e = belief::nees(truth, est);
      if (e) {
        nees_sum += *e;
        ++nees_n;
        r.final_nees = *e;
      }
      record(false);
      if (stop) break;
    }
  }
  record(true);
  r.duration = t;
  r.final_truth = truth;
  r.final_estimate = est;
  r.final_position_error = (truth.head<2>() - est.mean.head<2>()).norm();
  r.final_goal_error = (truth.head<2>() - r.final_goal.head<2>()).norm();
  r.mean_nees = nees_n > 0 ? nees_sum / static_cast<double>(nees_n) : 0.0;
  return r;
}

Result<MonteCarloSummary> MonteCarlo::runAll(const ExecutionScenario& sc) const {
  MonteCarloSummary s;
  s.scenario = sc.name;
  for (int i = 0; i < options_.runs; ++i) {
    auto r = run(sc, i);
    if (!r) return r.status();
    s.results.push_back(std::move(r).value());
  }
  s.runs = static_cast<int>(s.results.size());
  for (const auto& r : s.results) {
    s.collisions += r.collided ? 1 : 0;
    s.completed += r.completed ? 1 : 0;
    s.mean_final_position_error += r.final_position_error;
    s.mean_final_goal_error += r.final_goal_error;
    s.mean_nees += r.mean_nees;
    s.mean_final_trace += r.final_estimate.trace();
  }
  const double n = static_cast<double>(s.runs);
  s.collision_rate = s.collisions / n;
  s.mean_final_position_error /= n;
  s.mean_final_goal_error /= n;
  s.mean_nees /= n;
  s.mean_final_trace /= n;
  return s;
}

}  // namespace execution
}  // namespace mptp
