// speed_bench [--seeds N] [--threads N] [--only PROBLEM] [--mode COST_MODE] [--belief FILE] [--csv FILE]
//
// Search speed where beliefs multiply states (issue 14 item 7), against the
// issue's targets: corridor |R| = 3, 5, 7, 9 with MPTP cost (|R| = 9: <= 2 s),
// office c = 4, 6 with MPTP cost (c = 6: <= 0.5 s), Willow k = 2, 3, 4 with
// PETLON (<= 0.2 s) and MPTP cost (<= 0.5 s), roadmap construction included.
//
// Each run makes a fresh facade in this process, so the world is loaded and
// the roadmap built anew and the module's memo starts empty:
//   setup s  = world file, roadmap, visibility and lower-bound tables
//              (PlanningFacade::attachment), timed on the wall clock;
//   search s = PlanResult::stats.total_seconds (grounding to the proof);
//   total s  = setup s + search s, the figure the targets are about.
// Process start-up (shared libraries) is outside all three. Medians over the
// seeds (seed = roadmap and observation seed), default threads = the cores.
// The CSV's peak_mb is the process's resident peak so far (runs share it).
// --belief plans with another motion and sensing model (belief_file), e.g. a
// copy of config/belief.yaml without its calibration (the hand-set noise).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/statistics.h"
#include "mptp/task/plan_request.h"

int main(int argc, char** argv) {
  int seeds = 3, threads = 0;
  std::string csv = "bench/out/speed_bench.csv", only, only_mode, belief;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--threads") s = mptp::assign(args.integer(0), &threads);
    else if (a == "--only") s = mptp::assign(args.value(), &only);
    else if (a == "--mode") s = mptp::assign(args.value(), &only_mode);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else if (a == "--belief") s = mptp::assign(args.value(), &belief);
    else s = mptp::Status::inputError("unknown option '" + a + "'");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  std::ofstream out(csv);
  out << "problem,cost_mode,seed,status,cost,setup_s,search_s,total_s,expanded,generated,attachment_calls,"
         "attachment_s,heuristic_evaluations,peak_mb\n";
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf("speed_bench: %s, %u cores, threads %d (0 = cores); default A*; medians of %d seeds; model %s\n",
              mptp::bench::machine().c_str(), cores, threads, seeds,
              belief.empty() ? "config/belief.yaml" : belief.c_str());
  std::printf("%-16s | %-6s | %7s | %8s | %8s | %7s | %4s | %8s | %6s | %8s | %s\n", "problem", "cost", "setup s",
              "search s", "total s", "target", "met", "expanded", "calls", "attach s", "status");
  struct Problem {
    std::string world, file, mode;
    double target;  // [s], NaN: no target in the issue
  };
  const double none = NAN;
  const std::vector<Problem> problems = {
      {"corridor", "corridor_rooms_3", "mptp", none}, {"corridor", "corridor_rooms_5", "mptp", none},
      {"corridor", "corridor_rooms_7", "mptp", none}, {"corridor", "corridor_rooms_9", "mptp", 2.0},
      {"office", "office_c4", "mptp", none},          {"office", "office_c6", "mptp", 0.5},
      {"willow", "willow_k2", "petlon", 0.2},         {"willow", "willow_k3", "petlon", 0.2},
      {"willow", "willow_k4", "petlon", 0.2},         {"willow", "willow_k2", "mptp", 0.5},
      {"willow", "willow_k3", "mptp", 0.5},           {"willow", "willow_k4", "mptp", 0.5}};
  for (const auto& p : problems) {
    if ((!only.empty() && p.file != only) || (!only_mode.empty() && p.mode != only_mode)) continue;
    std::vector<double> setup_s, search_s, total_s, expanded, calls, attach;
    std::string status;
    for (int seed = 1; seed <= seeds; ++seed) {
      mptp::task::PlanningSetup setup;
      setup.domain_file = root + "/pddl/" + p.world + "/domain.pddl";
      setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml",
                          {"world_file=" + root + "/config/worlds/" + p.world + ".yaml"}};
      if (!belief.empty()) setup.attachment.overrides.push_back("belief_file=" + belief);
      const auto t0 = std::chrono::steady_clock::now();
      auto facade = mptp::task::PlanningFacade::create(setup);
      if (!facade) {
        std::cerr << facade.status().toString() << "\n";
        return 3;
      }
      auto att = (*facade)->attachment(p.mode, seed);
      if (!att) {
        std::cerr << att.status().toString() << "\n";
        return 3;
      }
      const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      mptp::task::PlanRequest req;
      req.problem_path = root + "/pddl/" + p.world + "/problems/" + p.file + ".pddl";
      req.cost_mode = p.mode;
      req.seed = seed;
      req.search.threads = threads;
      req.search.time_limit = 300;
      const mptp::task::PlanResult res = (*facade)->plan(req);
      const std::string st = mptp::task::planStatusName(res.status);
      if (status.empty()) status = st;
      else if (status.find(st) == std::string::npos) status += "/" + st;
      setup_s.push_back(setup_seconds);
      search_s.push_back(res.stats.total_seconds);
      total_s.push_back(setup_seconds + res.stats.total_seconds);
      expanded.push_back(static_cast<double>(res.stats.expanded));
      calls.push_back(static_cast<double>(res.stats.attachment_calls));
      attach.push_back(res.stats.attachment_seconds);
      out << p.file << "," << p.mode << "," << seed << "," << st << "," << res.cost << "," << setup_seconds << ","
          << res.stats.total_seconds << "," << setup_seconds + res.stats.total_seconds << "," << res.stats.expanded
          << "," << res.stats.generated << "," << res.stats.attachment_calls << "," << res.stats.attachment_seconds
          << "," << res.stats.heuristic_evaluations << "," << res.stats.peak_memory_mb << "\n";
      out.flush();
    }
    const double total = mptp::median(total_s);
    char target[16] = "-", met[8] = "-";
    if (!std::isnan(p.target)) {
      std::snprintf(target, sizeof target, "%.1f", p.target);
      std::snprintf(met, sizeof met, "%s", total <= p.target ? "yes" : "no");
    }
    std::printf("%-16s | %-6s | %7.3f | %8.3f | %8.3f | %7s | %4s | %8.0f | %6.0f | %8.3f | %s\n",
                p.file.c_str(), p.mode.c_str(), mptp::median(setup_s), mptp::median(search_s), total, target, met,
                mptp::median(expanded), mptp::median(calls), mptp::median(attach), status.c_str());
    std::fflush(stdout);
  }
  std::printf("total s = setup s (world, roadmap, tables) + search s; target and met: issue 14 item 7\n");
  return 0;
}
