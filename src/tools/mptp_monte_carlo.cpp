// mptp_monte_carlo [--scenario office_c3|corridor_r2_r3|all] [--modes petlon,mptp]
//                  [--belief belief.yaml]
//                  [--plan-json NAME=FILE --world W ...] [--runs N] [--seed N] [--dt S]
//                  [--observation-period S] [--correlation per_edge|per_increment]
//                  [--no-stop-on-collision] [--no-noise] [--set KEY=VALUE ...]
//                  [--csv FILE] [--runs-csv FILE] [--traces-dir DIR]
//
// Monte Carlo execution of planned navigations (paper Figs. BSP and BSP2):
// per scenario and cost mode, `--runs` runs (default 25) with the true start
// drawn from the initial belief, true odometry noise, EKF estimate from
// simulated camera observations, the core's PathFollower steering on the
// estimate. Prints a table (collision rate, mean final position error, mean
// NEES), writes a summary CSV (default bench/out/monte_carlo.csv), a per-run
// CSV and the true/estimated traces (for mptp_plot_plan --traces).
//
// --no-noise: exact start, noise-free motion and measurements (the nominal
// execution; truth == estimate), e.g. to check the follower's own tracking.
// --belief: the planner's and the runs' models (default config/belief.yaml;
// e.g. one that includes a calibration): the plans are made, the truth drawn
// and the estimate filtered with it.
// Scenarios: office_c3 — s -> c3 in the office, one BeliefPrm query per mode;
// corridor_r2_r3 — the temporal planner with the belief_prm attachment on
// pddl/corridor/problems/corridor_r2_r3.pddl, one plan per mode; or any plan
// JSON of mptp_plan (--plan-json NAME=FILE with --world W).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/belief/params.h"
#include "mptp/common/resource_path.h"
#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/task/plan_request.h"
#include "mptp/world/world.h"

namespace {

using mptp::Result;
using mptp::Status;
namespace ex = mptp::execution;

std::string src(const std::string& rel) {
  return mptp::resolveResource(rel);
}

/// A file the user names: as given when it exists from here, else in the package.
std::string userFile(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) ? std::filesystem::absolute(path, ec).string() : src(path);
}

int usage() {
  std::cerr << "usage: mptp_monte_carlo [--scenario office_c3|corridor_r2_r3|all] [--modes petlon,mptp]\n"
               "         [--belief belief.yaml]\n"
               "         [--plan-json NAME=FILE --world W ...] [--runs N] [--seed N] [--dt S]\n"
               "         [--observation-period S] [--correlation per_edge|per_increment]\n"
               "         [--no-stop-on-collision] [--no-noise] [--set KEY=VALUE ...] [--csv FILE] [--runs-csv FILE]\n"
               "         [--traces-dir DIR]\n";
  return 3;
}

struct Job {
  std::string scenario;  ///< e.g. office_c3
  std::string mode;      ///< cost mode or plan name
  std::string world;     ///< world YAML
  ex::ExecutionScenario exec;
  double plan_cost = 0, plan_length = 0;
};

std::map<std::string, std::string> toMap(const std::vector<std::string>& sets) {
  std::map<std::string, std::string> m;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq != std::string::npos) m[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return m;
}

double legLength(const ex::PlanLeg& l) {
  double len = 0;
  for (size_t i = 1; i < l.waypoints.size(); ++i) len += (l.waypoints[i] - l.waypoints[i - 1]).head<2>().norm();
  return len;
}

Result<Job> officeJob(const std::string& mode, const std::string& belief, const std::vector<std::string>& sets) {
  auto overrides = toMap(sets);
  auto prm = mptp::motion::BeliefPrm::create(src("config/worlds/office.yaml"), belief,
                                             src("config/belief_prm.yaml"), overrides);
  if (!prm) return prm.status();
  auto m = mptp::motion::parseCostMode(mode);
  if (!m) return m.status();
  auto ans = (*prm)->gotoRegion((*prm)->initialContext(), "c3", *m);
  if (!ans) return ans.status();
  if (!ans->found) return Status(mptp::StatusCode::kInfeasible, "office s->c3 (" + mode + "): no path");
  Job j;
  j.scenario = "office_c3";
  j.mode = mode;
  j.world = src("config/worlds/office.yaml");
  j.exec.name = j.scenario + "/" + mode;
  j.exec.start = (*prm)->initialContext().belief;
  j.exec.legs.push_back(ex::legFromAnswer(*ans, "goto_region"));
  j.plan_cost = ans->cost;
  j.plan_length = ans->path_length;
  return j;
}

Result<Job> corridorJob(const std::string& mode, const std::string& belief, const std::vector<std::string>& sets) {
  mptp::task::PlanningSetup setup;
  setup.domain_file = src("pddl/corridor/domain.pddl");
  setup.attachment = {"belief_prm", src("config/belief_prm.yaml"), sets};
  setup.attachment.overrides.push_back("world_file=config/worlds/corridor.yaml");
  setup.attachment.overrides.push_back("belief_file=" + belief);
  auto facade = mptp::task::PlanningFacade::create(setup);
  if (!facade) return facade.status();
  mptp::task::PlanRequest req;
  req.problem_path = src("pddl/corridor/problems/corridor_r2_r3.pddl");
  req.cost_mode = mode;
  const auto plan = (*facade)->plan(req);
  if (plan.status == mptp::task::PlanStatus::kInputError) return Status::inputError(plan.message);
  if (!plan.hasPlan()) return Status(mptp::StatusCode::kUnsolvable, "corridor r2,r3 (" + mode + "): " + plan.message);
  const ex::PlanFile pf = ex::planFileFromResult(plan);
  auto world = mptp::world::World::load(src("config/worlds/corridor.yaml"));
  if (!world) return world.status();
  Job j;
  j.scenario = "corridor_r2_r3";
  j.mode = mode;
  j.world = src("config/worlds/corridor.yaml");
  j.exec = ex::scenarioFromPlan(pf, *world, j.scenario + "/" + mode);
  j.plan_cost = plan.cost;
  for (const auto& l : j.exec.legs) j.plan_length += legLength(l);
  std::cerr << "; corridor " << mode << " plan:";
  for (const auto& s : plan.steps) std::cerr << " " << s.actionString();
  std::cerr << "\n";
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "all", modes = "petlon,mptp", world_path, csv = src("bench/out/monte_carlo.csv");
  std::string runs_csv, traces_dir = src("bench/out"), belief = "config/belief.yaml";
  bool belief_given = false;
  std::vector<std::string> sets, plan_jsons;
  ex::MonteCarloOptions mc;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    Status s;
    if (a == "--scenario") s = mptp::assign(args.value(), &scenario);
    else if (a == "--modes") s = mptp::assign(args.value(), &modes);
    else if (a == "--belief") {
      s = mptp::assign(args.value(), &belief);
      belief_given = true;
    }
    else if (a == "--plan-json") { s = mptp::assign(args.value(), &v); plan_jsons.push_back(v); }
    else if (a == "--world") s = mptp::assign(args.value(), &world_path);
    else if (a == "--runs") s = mptp::assign(args.integer(1), &mc.runs);
    else if (a == "--seed") s = mptp::assign(args.integer(0), &mc.seed);
    else if (a == "--dt") s = mptp::assign(args.number(0.0, false), &mc.dt);
    else if (a == "--observation-period") s = mptp::assign(args.number(0.0, false), &mc.observation_period);
    else if (a == "--correlation") {
      s = mptp::assign(args.value(), &v);
      if (s) s = mptp::assign(ex::parseNoiseCorrelation(v), &mc.correlation);
    } else if (a == "--no-stop-on-collision") mc.stop_on_collision = false;
    else if (a == "--no-noise") mc.sample_start = mc.motion_noise = mc.observation_noise = false;
    else if (a == "--set") { s = mptp::assign(args.value(), &v); sets.push_back(v); }
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else if (a == "--runs-csv") s = mptp::assign(args.value(), &runs_csv);
    else if (a == "--traces-dir") s = mptp::assign(args.value(), &traces_dir);
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else { std::cerr << "error: unknown argument '" << a << "'\n"; return usage(); }
    if (!s) { std::cerr << "error: " << s.message() << "\n"; return 3; }
  }
  if (Status v = ex::validateMonteCarloOptions(mc); !v) { std::cerr << "error: " << v.message() << "\n"; return 3; }
  belief = belief_given ? userFile(belief) : src(belief);
  auto follower = mptp::execution::loadPathFollowerOptions(src("config/path_follower.yaml"));
  if (!follower) { std::cerr << "error: " << follower.status().message() << "\n"; return 3; }
  mc.follower = *follower;
  auto params = mptp::belief::loadBeliefParams(belief);
  if (!params) { std::cerr << "error: " << params.status().message() << "\n"; return 3; }

  std::vector<Job> jobs;
  auto add = [&](Result<Job> j) {
    if (!j) { std::cerr << "error: " << j.status().toString() << "\n"; return false; }
    jobs.push_back(std::move(j).value());
    return true;
  };
  if (!plan_jsons.empty()) {
    if (world_path.empty()) { std::cerr << "error: --plan-json needs --world W\n"; return 3; }
    auto world = mptp::world::World::load(src(world_path));
    if (!world) { std::cerr << "error: " << world.status().message() << "\n"; return 3; }
    for (const auto& pj : plan_jsons) {
      const auto eq = pj.find('=');
      const std::string name = eq == std::string::npos ? pj : pj.substr(0, eq);
      const std::string file = eq == std::string::npos ? pj : pj.substr(eq + 1);
      auto pf = ex::loadPlanJson(file);
      if (!pf) { std::cerr << "error: " << pf.status().message() << "\n"; return 3; }
      Job j;
      j.scenario = world->name();
      j.mode = name;
      j.world = src(world_path);
      j.exec = ex::scenarioFromPlan(*pf, *world, j.scenario + "/" + name);
      j.plan_cost = pf->cost;
      for (const auto& l : j.exec.legs) j.plan_length += legLength(l);
      jobs.push_back(std::move(j));
    }
  } else {
    for (const auto& m : mptp::splitList(modes)) {
      if ((scenario == "all" || scenario == "office_c3") && !add(officeJob(m, belief, sets))) return 3;
    }
    for (const auto& m : mptp::splitList(modes)) {
      if ((scenario == "all" || scenario == "corridor_r2_r3") && !add(corridorJob(m, belief, sets))) return 3;
    }
    if (jobs.empty()) { std::cerr << "error: unknown scenario '" << scenario << "'\n"; return usage(); }
  }

  std::filesystem::create_directories(std::filesystem::path(csv).parent_path());
  std::filesystem::create_directories(traces_dir);
  std::ofstream out(csv);
  out << "scenario,mode,runs,seed,dt,observation_period,correlation,plan_cost,plan_length_m,collisions,"
         "collision_rate,completed,mean_final_position_error_m,mean_final_goal_error_m,mean_nees,mean_final_trace\n";
  std::ofstream per_run;
  if (!runs_csv.empty()) {
    per_run.open(runs_csv);
    per_run << "scenario,mode,run,seed,collided,collision_time,collision_x,collision_y,completed,failure,duration,"
               "final_position_error,final_goal_error,mean_nees,final_trace,observations\n";
  }
  std::cout << std::fixed;
  std::cout << "scenario         mode     plan cost  length[m]  collisions  rate   final |x-x^| [m]  goal err [m]  "
               "mean NEES  final tr\n";
  std::map<std::string, std::unique_ptr<mptp::world::World>> worlds;
  for (const auto& j : jobs) {
    if (!worlds.count(j.world)) {
      auto w = mptp::world::World::load(j.world);
      if (!w) { std::cerr << "error: " << w.status().message() << "\n"; return 3; }
      worlds[j.world] = std::make_unique<mptp::world::World>(std::move(w).value());
    }
    ex::MonteCarlo sim(*worlds[j.world], *params, mc);
    auto s = sim.runAll(j.exec);
    if (!s) { std::cerr << "error: " << s.status().toString() << "\n"; return 3; }
    std::cout << std::left << std::setw(17) << j.scenario << std::setw(8) << j.mode << std::right
              << std::setprecision(2) << std::setw(10) << j.plan_cost << std::setw(11) << j.plan_length
              << std::setw(8) << s->collisions << "/" << std::left << std::setw(3) << s->runs << std::right
              << std::setw(6) << std::setprecision(0) << 100.0 * s->collision_rate << "%" << std::setprecision(3)
              << std::setw(17) << s->mean_final_position_error << std::setw(14) << s->mean_final_goal_error
              << std::setw(11) << s->mean_nees << std::setw(10) << s->mean_final_trace << "\n";
    out << j.scenario << "," << j.mode << "," << s->runs << "," << mc.seed << "," << mc.dt << ","
        << mc.observation_period << "," << ex::noiseCorrelationName(mc.correlation) << "," << std::setprecision(4)
        << j.plan_cost << "," << j.plan_length << "," << s->collisions << "," << s->collision_rate << ","
        << s->completed << "," << s->mean_final_position_error << "," << s->mean_final_goal_error << ","
        << s->mean_nees << "," << s->mean_final_trace << "\n";
    const std::string tpath = traces_dir + "/mc_traces_" + j.scenario + "_" + j.mode + ".csv";
    std::ofstream tr(tpath);
    tr << "run,collided,t,true_x,true_y,true_theta,est_x,est_y,est_theta\n" << std::setprecision(4);
    for (const auto& r : s->results) {
      for (const auto& p : r.trace)
        tr << r.run << "," << (r.collided ? 1 : 0) << "," << p.t << "," << p.truth.x() << "," << p.truth.y() << ","
           << p.truth.z() << "," << p.estimate.x() << "," << p.estimate.y() << "," << p.estimate.z() << "\n";
      if (per_run.is_open())
        per_run << j.scenario << "," << j.mode << "," << r.run << "," << r.seed << "," << (r.collided ? 1 : 0) << ","
                << r.collision_time << "," << r.collision_point.x() << "," << r.collision_point.y() << ","
                << (r.completed ? 1 : 0) << ",\"" << r.failure << "\"," << r.duration << ","
                << r.final_position_error << "," << r.final_goal_error << "," << r.mean_nees << ","
                << r.final_estimate.trace() << "," << r.observations << "\n";
    }
  }
  std::cout << "; " << mc.runs << " runs per mode, seed " << mc.seed << ", dt " << mc.dt << " s, camera every "
            << mc.observation_period << " s, motion noise " << ex::noiseCorrelationName(mc.correlation)
            << "; summary: " << csv << ", traces: " << traces_dir << "/mc_traces_*.csv\n";
  return 0;
}
