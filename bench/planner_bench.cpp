// planner_bench [--reps N] [--csv FILE]
// The office domain with the `table` attachment for c = 2, 4, 6 and 9
// cubicles: time to the first plan (anytime mode), time to the optimal plan
// and to the proof, expansions per second, and expansions with LM-cut against
// h = 0. Then how close to a -t bound the planner exits. Medians over N runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/statistics.h"
#include "mptp/task/plan_request.h"

using namespace mptp;

int main(int argc, char** argv) {
  int reps = 5;
  std::string csv = "bench/out/planner_bench.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {  // other arguments are ignored
    const std::string a = args.arg();
    Status s;
    if (a == "--reps") s = mptp::assign(args.integer(1), &reps);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  task::PlanningSetup setup;
  setup.domain_file = root + "/pddl/office/domain.pddl";
  setup.attachment = {"table", root + "/pddl/office/tables/office.yaml", {}};
  auto made = task::PlanningFacade::create(setup);
  if (!made) {
    std::fprintf(stderr, "%s\n", made.status().toString().c_str());
    return 3;
  }
  task::PlanningFacade& facade = **made;
  auto plan = [&](int c, const task::PlannerOptions& o) {
    task::PlanRequest req;
    req.problem_path = root + "/pddl/office/problems/office_c" + std::to_string(c) + ".pddl";
    req.search = o;
    return facade.plan(req);
  };
  std::ofstream out(csv);
  out << "c,mode,heuristic,first_plan_s,optimal_s,total_s,cost,expanded,expansions_per_s\n";
  std::printf("office domain, table attachment, median of %d runs\n", reps);
  std::printf("%3s | %-22s | %10s | %10s | %10s | %9s | %9s | %12s\n", "c", "search", "first [s]", "optimal [s]",
              "proof [s]", "cost", "expanded", "expanded/s");
  std::printf("----+------------------------+------------+------------+------------+-----------+-----------+-------------\n");
  for (int c : {2, 4, 6, 9}) {
    struct Config {
      const char* name;
      task::SearchMode mode;
      task::HeuristicKind h;
    };
    for (const Config& cfg : {Config{"A* LM-cut", task::SearchMode::kOptimal, task::HeuristicKind::kLmCut},
                              Config{"A* h=0", task::SearchMode::kOptimal, task::HeuristicKind::kBlind},
                              Config{"anytime (h^FF, AWA*)", task::SearchMode::kAnytime, task::HeuristicKind::kLmCut}}) {
      std::vector<double> first, optimal, total, rate;
      double cost = 0;
      long expanded = 0;
      for (int r = 0; r < reps; ++r) {
        task::PlannerOptions o;
        o.mode = cfg.mode;
        o.heuristic = cfg.h;
        const auto res = plan(c, o);
        if (res.status == task::PlanStatus::kInputError) {
          std::fprintf(stderr, "%s\n", res.message.c_str());
          return 3;
        }
        first.push_back(res.stats.first_plan_seconds);
        optimal.push_back(res.improvements.empty() ? -1 : res.improvements.back().first);
        total.push_back(res.stats.total_seconds);
        rate.push_back(res.stats.expanded / std::max(1e-9, res.stats.total_seconds));
        cost = res.cost;
        expanded = res.stats.expanded;
      }
      std::printf("%3d | %-22s | %10.4f | %10.4f | %10.4f | %9.3f | %9ld | %12.0f\n", c, cfg.name, median(first),
                  median(optimal), median(total), cost, expanded, median(rate));
      out << c << "," << (cfg.mode == task::SearchMode::kOptimal ? "optimal" : "anytime") << ","
          << (cfg.h == task::HeuristicKind::kBlind ? "blind" : "lmcut") << "," << median(first) << ","
          << median(optimal) << "," << median(total) << "," << cost << "," << expanded << "," << median(rate) << "\n";
    }
  }
  // Time bound: anytime search with h = 0 on c = 9 so it cannot finish early.
  std::printf("\n-t bound (anytime, h=0 bound, office c=9): wall-clock exit time\n");
  std::printf("%10s | %10s | %10s | %s\n", "bound [s]", "exit [s]", "over [ms]", "status");
  for (double bound : {0.02, 0.05, 0.1, 0.2}) {
    task::PlannerOptions o;
    o.mode = task::SearchMode::kAnytime;
    o.heuristic = task::HeuristicKind::kBlind;
    o.time_limit = bound;
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = plan(9, o);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%10.3f | %10.4f | %10.2f | %s\n", bound, t, (t - bound) * 1000.0, task::planStatusName(res.status));
  }
  std::printf("\nCSV: %s\n", csv.c_str());
  return 0;
}
