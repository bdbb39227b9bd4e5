// plan_length_bench: the paper's plan length against overall planning time
// (§V-C "Scalability", Fig. "Plan length with overall planning time": PETLON
// cost, d = 1.5; c = 6 took about 7 s for about 150 m). Office c = 2, 4, 6
// cubicles (pddl/office/problems/office_c{2,4,6}.pddl), optimal A*, one run per
// seed (roadmap and observation seed), each building its roadmap inside the
// timed call. One CSV row per run (--out): time, plan length, cost.
// Run on purpose (bench/run_paper.sh), not in CI.
//
//   plan_length_bench [--seeds N] [--c 2,4,6] [--d 1.5] [--modes petlon]
//                     [--time-limit S] [--out PATH]
#include <cstdio>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/statistics.h"
#include "paper_bench.h"

int main(int argc, char** argv) {
  int seeds = 25;
  std::vector<std::string> cs{"2", "4", "6"}, modes{"petlon"};
  double density = 1.5, time_limit = 300;
  std::string out_path = "bench/out/plan_length.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--c") { s = mptp::assign(args.value(), &v); cs = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--d") s = mptp::assign(args.number(0.0), &density);
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else s = mptp::Status::inputError("unknown option '" + a + "' (usage: plan_length_bench [--seeds N] "
                                      "[--c 2,4,6] [--d 1.5] [--modes petlon] [--time-limit S] [--out PATH])");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  std::ofstream csv = mptp::bench::openCsv(
      out_path, "plan_length_bench: office, d = " + std::to_string(density) +
                    ", optimal A*; total_s includes building the roadmap");
  csv << "c,mode,d,seed,status,plan,total_s,roadmap_s,plan_s,cost,length_m,expanded," << mptp::bench::metaHeader()
      << "\n";
  std::printf("plan_length_bench: %s; d = %.2f, %d seed(s)\n", mptp::bench::machine().c_str(), density, seeds);
  std::printf("%-6s %-2s | %9s %9s %9s | %5s\n", "mode", "c", "time [s]", "length", "cost", "plans");
  for (const auto& mode : modes) {
    for (const auto& c : cs) {
      std::vector<double> t, len, cost;
      for (int seed = 1; seed <= seeds; ++seed) {
        auto facade = mptp::bench::beliefPrmFacade("pddl/office/domain.pddl", "config/worlds/office.yaml");
        mptp::task::PlanRequest req;
        req.problem_path = mptp::resolveResource("pddl/office/problems/office_c" + c + ".pddl");
        req.cost_mode = mode;
        req.seed = seed;
        req.density = density;
        req.search.time_limit = time_limit;
        const auto run = mptp::bench::timedPlan(*facade, req);
        const auto& r = run.result;
        if (r.status == mptp::task::PlanStatus::kInputError) {
          std::fprintf(stderr, "error: %s\n", r.message.c_str());
          return 3;
        }
        const double length = r.hasPlan() ? mptp::bench::planLength(r) : NAN;
        csv << c << "," << mode << "," << density << "," << seed << "," << mptp::task::planStatusName(r.status) << ","
            << (r.hasPlan() ? 1 : 0) << "," << run.total_s << "," << run.roadmap_s << ","
            << run.total_s - run.roadmap_s << "," << (r.hasPlan() ? r.cost : NAN) << "," << length << ","
            << r.stats.expanded << "," << mptp::bench::metaColumns(run.roadmap, true) << "\n";
        csv.flush();
        t.push_back(run.total_s);
        if (r.hasPlan()) {
          len.push_back(length);
          cost.push_back(r.cost);
        }
        std::printf("  %s c=%s seed %d: %s, %.3f s, %.2f m\n", mode.c_str(), c.c_str(), seed,
                    mptp::task::planStatusName(r.status), run.total_s, length);
        std::fflush(stdout);
      }
      std::printf("%-6s %-2s | %9.3f %9.2f %9.2f | %2zu/%-2d\n", mode.c_str(), c.c_str(), mptp::median(t),
                  len.empty() ? NAN : mptp::median(len), cost.empty() ? NAN : mptp::median(cost), len.size(), seeds);
    }
  }
  std::printf("medians over the seeds; CSV: %s\n", out_path.c_str());
  return 0;
}
