// corridor_scaling_bench: the paper's corridor scalability study (§V-D,
// "Overall task-motion planning time for different number of rooms that need
// to be visited", 25 runs per |R|). From r1, visit a set R of the rooms
// r2..r10, |R| = 1..9, with MPTP cost and PETLON cost. Per |R|, 25 trials: the
// sets are drawn at random with replacement (set seed --set-seed), or all sets
// are taken where fewer than 25 exist (|R| = 8: 9 sets, |R| = 9: one).
// Trial t plans on roadmap and observation seed t, both cost modes on the
// same sets and seeds; each run builds its roadmap inside the timed call.
// One CSV row per run (--out); a table of mean and median times per |R|.
// Run on purpose (bench/run_paper.sh), not in CI.
//
//   corridor_scaling_bench [--trials N] [--sizes 1,...,9] [--modes mptp,petlon]
//                          [--set-seed S] [--time-limit S] [--out PATH]
#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/statistics.h"
#include "paper_bench.h"

namespace {

using mptp::bench::TimedRun;

/// All k-subsets of `items`, in lexicographic order.
void subsets(const std::vector<std::string>& items, std::size_t k, std::size_t from, std::vector<std::string>* cur,
             std::vector<std::vector<std::string>>* out) {
  if (cur->size() == k) {
    out->push_back(*cur);
    return;
  }
  for (std::size_t i = from; i < items.size(); ++i) {
    cur->push_back(items[i]);
    subsets(items, k, i + 1, cur, out);
    cur->pop_back();
  }
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 25, set_seed = 1;
  double time_limit = 300;
  std::vector<std::string> sizes{"1", "2", "3", "4", "5", "6", "7", "8", "9"}, modes{"mptp", "petlon"};
  std::string out_path = "bench/out/corridor_scaling.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--trials") s = mptp::assign(args.integer(1), &trials);
    else if (a == "--sizes") { s = mptp::assign(args.value(), &v); sizes = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--set-seed") s = mptp::assign(args.integer(0), &set_seed);
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else s = mptp::Status::inputError("unknown option '" + a + "' (usage: corridor_scaling_bench [--trials N] "
                                      "[--sizes 1,..,9] [--modes mptp,petlon] [--set-seed S] [--time-limit S] "
                                      "[--out PATH])");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::vector<std::string> rooms{"r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "r10"};
  std::ofstream csv = mptp::bench::openCsv(
      out_path, "corridor_scaling_bench: visit |R| rooms from r1 in config/worlds/corridor.yaml, optimal A*, time "
                "limit " + std::to_string(time_limit) + " s; total_s includes building the roadmap");
  csv << "size,trial,rooms,mode,seed,status,plan,total_s,roadmap_s,plan_s,cost,length_m,expanded,attachment_calls,"
      << mptp::bench::metaHeader() << "\n";
  std::mt19937 rng(static_cast<unsigned>(set_seed));
  std::printf("corridor_scaling_bench: %s; %d trials per |R|, time limit %.0f s\n", mptp::bench::machine().c_str(),
              trials, time_limit);
  struct Cell {
    std::vector<double> total;
    int plans = 0, runs = 0, timeouts = 0;
  };
  std::map<std::pair<int, std::string>, Cell> cells;
  for (const auto& size_s : sizes) {
    const int size = std::atoi(size_s.c_str());
    if (size < 1 || size > static_cast<int>(rooms.size())) {
      std::fprintf(stderr, "error: --sizes: %s is not in 1..9\n", size_s.c_str());
      return 3;
    }
    std::vector<std::vector<std::string>> all, sets;
    std::vector<std::string> cur;
    subsets(rooms, static_cast<std::size_t>(size), 0, &cur, &all);
    if (static_cast<int>(all.size()) <= trials) {
      sets = all;
    } else {
      std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
      for (int t = 0; t < trials; ++t) sets.push_back(all[pick(rng)]);
    }
    for (std::size_t t = 0; t < sets.size(); ++t) {
      for (const auto& mode : modes) {
        auto facade = mptp::bench::beliefPrmFacade("pddl/corridor/domain.pddl", "config/worlds/corridor.yaml");
        mptp::task::PlanRequest req;
        req.goal_regions = sets[t];
        req.cost_mode = mode;
        req.seed = static_cast<int>(t) + 1;
        req.search.time_limit = time_limit;
        const TimedRun run = mptp::bench::timedPlan(*facade, req);
        const auto& r = run.result;
        if (r.status == mptp::task::PlanStatus::kInputError) {
          std::fprintf(stderr, "error: %s\n", r.message.c_str());
          return 3;
        }
        const bool timeout = r.status == mptp::task::PlanStatus::kTimeLimit ||
                             (r.status == mptp::task::PlanStatus::kBestFound && run.total_s >= time_limit);
        Cell& c = cells[{size, mode}];
        c.total.push_back(run.total_s);
        c.runs++;
        c.plans += r.hasPlan() ? 1 : 0;
        c.timeouts += timeout ? 1 : 0;
        csv << size << "," << t + 1 << "," << join(sets[t], " ") << "," << mode << "," << req.seed << ","
            << mptp::task::planStatusName(r.status) << "," << (r.hasPlan() ? 1 : 0) << "," << run.total_s << ","
            << run.roadmap_s << "," << run.total_s - run.roadmap_s << "," << (r.hasPlan() ? r.cost : NAN) << ","
            << (r.hasPlan() ? mptp::bench::planLength(r) : NAN) << "," << r.stats.expanded << ","
            << r.stats.attachment_calls << "," << mptp::bench::metaColumns(run.roadmap, true) << "\n";
        csv.flush();
        std::printf("  |R|=%d trial %zu/%zu %-6s {%s}: %s, %.3f s\n", size, t + 1, sets.size(), mode.c_str(),
                    join(sets[t], ",").c_str(), mptp::task::planStatusName(r.status), run.total_s);
        std::fflush(stdout);
      }
    }
  }
  std::printf("%-3s %-6s | %5s %9s %9s %9s | %5s %3s\n", "|R|", "mode", "runs", "mean [s]", "median", "max",
              "plans", "TO");
  for (const auto& [key, c] : cells) {
    double mean = 0;
    for (double x : c.total) mean += x / static_cast<double>(c.total.size());
    std::printf("%-3d %-6s | %5d %9.3f %9.3f %9.3f | %5d %3d\n", key.first, key.second.c_str(), c.runs, mean,
                mptp::median(c.total), *std::max_element(c.total.begin(), c.total.end()), c.plans, c.timeouts);
  }
  std::printf("CSV: %s\n", out_path.c_str());
  return 0;
}
