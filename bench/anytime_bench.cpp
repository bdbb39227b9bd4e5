// anytime_bench [--seeds N] [--memory-limit MB] [--time-limit S] [--csv FILE]
//
// Anytime mode (-n) against the default A* on problems with numeric goals:
// Willow k = 2, 3, 4 ("collect any k of 9 objects, then deliver", goal
// (>= (collected-count) k)) with the belief-space PRM, PETLON and MPTP cost.
// Per run: the roadmap is built first (its time reported apart), then each
// mode plans on it: time to the first plan, whether the greedy phase gave
// up, the final status and cost, and the process's peak resident memory.
// Medians over the seeds (seed = roadmap and observation seed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/statistics.h"
#include "mptp/task/plan_request.h"

namespace {

using Clock = std::chrono::steady_clock;

using mptp::bench::machine;

struct Run {
  double roadmap_s = 0, first_s = NAN, total_s = 0, cost = NAN, peak_mb = 0;
  long stalled_after = 0, expanded = 0;
  std::string status;
};

}  // namespace

int main(int argc, char** argv) {
  int seeds = 3;
  double memory_limit = 2000, time_limit = 60;
  std::string csv = "bench/out/anytime_bench.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--memory-limit") s = mptp::assign(args.number(1), &memory_limit);
    else if (a == "--time-limit") s = mptp::assign(args.number(1), &time_limit);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else s = mptp::Status::inputError("unknown option '" + a + "'");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  std::ofstream out(csv);
  out << "problem,cost_mode,search,seed,roadmap_s,first_plan_s,total_s,greedy_stalled_after,status,cost,expanded,"
         "peak_memory_mb\n";
  std::printf("anytime_bench: %s; memory limit %.0f MB, time limit %.0f s, medians of %d seeds\n", machine().c_str(),
              memory_limit, time_limit, seeds);
  std::printf("%-10s | %-6s | %-8s | %9s | %10s | %9s | %7s | %-8s | %9s | %8s\n", "problem", "cost", "search",
              "roadmap s", "first [s]", "total [s]", "stalled", "status", "cost", "peak MB");
  for (const std::string problem : {"willow_k2", "willow_k3", "willow_k4"}) {
    for (const std::string mode : {"petlon", "mptp"}) {
      for (const bool anytime : {false, true}) {
        std::vector<double> roadmap, first, total, cost, peak;
        long stalled = 0;
        std::string status;
        for (int seed = 1; seed <= seeds; ++seed) {
          mptp::task::PlanningSetup setup;
          setup.domain_file = root + "/pddl/willow/domain.pddl";
          setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml",
                              {"world_file=" + root + "/config/worlds/willow.yaml"}};
          auto facade = mptp::task::PlanningFacade::create(setup);
          if (!facade) {
            std::cerr << facade.status().toString() << "\n";
            return 3;
          }
          Run r;
          const auto t0 = Clock::now();
          auto att = (*facade)->attachment(mode, seed);  // builds the roadmap
          if (!att) {
            std::cerr << att.status().toString() << "\n";
            return 3;
          }
          r.roadmap_s = std::chrono::duration<double>(Clock::now() - t0).count();
          mptp::task::PlanRequest req;
          req.problem_path = root + "/pddl/willow/problems/" + problem + ".pddl";
          req.cost_mode = mode;
          req.seed = seed;
          req.search.mode = anytime ? mptp::task::SearchMode::kAnytime : mptp::task::SearchMode::kOptimal;
          req.search.memory_limit_mb = memory_limit;
          req.search.time_limit = time_limit;
          const mptp::task::PlanResult res = (*facade)->plan(req);
          r.status = mptp::task::planStatusName(res.status);
          r.first_s = res.stats.first_plan_seconds;
          r.total_s = res.stats.total_seconds;
          r.stalled_after = res.stats.greedy_stalled_after;
          r.expanded = res.stats.expanded;
          r.peak_mb = res.stats.peak_memory_mb;
          if (res.hasPlan()) r.cost = res.cost;
          out << problem << "," << mode << "," << (anytime ? "anytime" : "astar") << "," << seed << "," << r.roadmap_s
              << "," << r.first_s << "," << r.total_s << "," << r.stalled_after << "," << r.status << "," << r.cost
              << "," << r.expanded << "," << r.peak_mb << "\n";
          roadmap.push_back(r.roadmap_s);
          if (r.first_s >= 0) first.push_back(r.first_s);
          total.push_back(r.total_s);
          if (std::isfinite(r.cost)) cost.push_back(r.cost);
          peak.push_back(r.peak_mb);
          stalled += r.stalled_after > 0 ? 1 : 0;
          if (status.empty()) status = r.status;
          else if (status != r.status) status = "mixed";
        }
        const auto med = [](const std::vector<double>& v) { return v.empty() ? NAN : mptp::median(v); };
        std::printf("%-10s | %-6s | %-8s | %9.2f | %10.3f | %9.3f | %3ld/%-3d | %-8s | %9.3f | %8.1f\n",
                    problem.c_str(), mode.c_str(), anytime ? "anytime" : "A*", med(roadmap), med(first), med(total),
                    stalled, seeds, status.c_str(), med(cost), med(peak));
      }
    }
  }
  std::printf("first [s]: search time to the first plan, after the roadmap; stalled: runs whose greedy phase gave up\n");
  return 0;
}
