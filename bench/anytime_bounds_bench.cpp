// anytime_bounds_bench: the paper's anytime study (§V-C, Fig. "Anytime
// property of MPTP": Willow, collect any 3 of the 9 objects, PETLON cost; time
// bounds from 1 s upward by 1 s until the optimum, 78.63 m at 4 s). Anytime
// mode (-n) under each bound T (0.02, 0.05, 0.1, 0.25, 0.5, 1, 2, 3, 4 s, then doubling until
// the optimum is proven or --max-bound), each run a fresh facade so that T
// bounds the whole call, roadmap construction included, as `mptp_plan -n -t T`
// does. Per (mode, seed, T): the status, the best cost and length, the time
// to the first plan. One CSV row per run (--out).
// Run on purpose (bench/run_paper.sh), not in CI.
//
//   anytime_bounds_bench [--seeds N] [--problem willow_k3] [--modes petlon,mptp]
//                        [--bounds 0.02,0.05,0.1,0.25,0.5,1,2,3,4] [--max-bound S] [--out PATH]
#include <cstdio>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "paper_bench.h"

int main(int argc, char** argv) {
  int seeds = 5;
  std::string problem = "willow_k3", out_path = "bench/out/anytime_bounds.csv";
  // The paper's bounds (1-4 s) and shorter ones, where this planner ends sooner.
  std::vector<std::string> modes{"petlon", "mptp"}, bounds_s{"0.02", "0.05", "0.1", "0.25", "0.5", "1", "2", "3", "4"};
  double max_bound = 64;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--problem") s = mptp::assign(args.value(), &problem);
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--bounds") { s = mptp::assign(args.value(), &v); bounds_s = mptp::splitList(v); }
    else if (a == "--max-bound") s = mptp::assign(args.number(0.0), &max_bound);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else s = mptp::Status::inputError("unknown option '" + a + "' (usage: anytime_bounds_bench [--seeds N] "
                                      "[--problem willow_k3] [--modes petlon,mptp] [--bounds 0.25,...] "
                                      "[--max-bound S] [--out PATH])");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string domain = problem.substr(0, problem.find('_'));
  std::ofstream csv = mptp::bench::openCsv(
      out_path, "anytime_bounds_bench: " + problem + ", anytime mode under time bound T, which includes building "
                    "the roadmap");
  csv << "problem,mode,seed,bound_s,status,plan,optimal,cost,length_m,first_plan_s,total_s,improvements,"
      << mptp::bench::metaHeader() << "\n";
  std::printf("anytime_bounds_bench: %s; %s, %d seed(s)\n", mptp::bench::machine().c_str(), problem.c_str(), seeds);
  for (const auto& mode : modes) {
    for (int seed = 1; seed <= seeds; ++seed) {
      std::vector<double> bounds;
      for (const auto& b : bounds_s) bounds.push_back(std::atof(b.c_str()));
      for (std::size_t i = 0; i < bounds.size(); ++i) {
        const double T = bounds[i];
        auto facade =
            mptp::bench::beliefPrmFacade("pddl/" + domain + "/domain.pddl", "config/worlds/" + domain + ".yaml");
        mptp::task::PlanRequest req;
        req.problem_path = mptp::resolveResource("pddl/" + domain + "/problems/" + problem + ".pddl");
        req.cost_mode = mode;
        req.seed = seed;
        req.search.mode = mptp::task::SearchMode::kAnytime;
        req.search.time_limit = T;
        const auto t0 = mptp::bench::Clock::now();
        const auto r = facade->plan(req);
        const double total = mptp::bench::secondsSince(t0);
        if (r.status == mptp::task::PlanStatus::kInputError) {
          std::fprintf(stderr, "error: %s\n", r.message.c_str());
          return 3;
        }
        auto att = facade->attachment(mode, seed);
        const auto info = att ? mptp::bench::roadmapInfo(*att) : mptp::bench::RoadmapInfo{};
        const bool optimal = r.status == mptp::task::PlanStatus::kOptimal;
        csv << problem << "," << mode << "," << seed << "," << T << "," << mptp::task::planStatusName(r.status) << ","
            << (r.hasPlan() ? 1 : 0) << "," << (optimal ? 1 : 0) << "," << (r.hasPlan() ? r.cost : NAN) << ","
            << (r.hasPlan() ? mptp::bench::planLength(r) : NAN) << "," << r.stats.first_plan_seconds << "," << total
            << "," << r.improvements.size() << "," << mptp::bench::metaColumns(info, true) << "\n";
        csv.flush();
        std::printf("  %s seed %d T=%.2f s: %s, cost %.2f, length %.2f m, first plan %.3f s, %.3f s\n", mode.c_str(),
                    seed, T, mptp::task::planStatusName(r.status), r.hasPlan() ? r.cost : NAN,
                    r.hasPlan() ? mptp::bench::planLength(r) : NAN, r.stats.first_plan_seconds, total);
        std::fflush(stdout);
        if (optimal) break;
        if (i + 1 == bounds.size() && T * 2 <= max_bound) bounds.push_back(T * 2);
      }
    }
  }
  std::printf("CSV: %s\n", out_path.c_str());
  return 0;
}
