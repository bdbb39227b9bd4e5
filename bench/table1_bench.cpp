// table1_bench: the paper's Table 1 (§V "Scalability") on our office world:
// c = 2, 4, 6 cubicles (pddl/office/problems/office_c{2,4,6}.pddl) x sample
// density d = 1, 1.5, 2 x {MPTP cost, PETLON cost}, over N seeds (roadmap seed
// = observation seed = seed), with the planner in its default optimal mode.
// For every cell it prints medians of the overall time (attachment creation,
// i.e. roadmap building, + planning) and of the planning time alone, the median
// cost of the seeds with a plan, how many seeds found no feasible plan ("-" as
// in the paper when that is most of them; "TO" when most hit the time limit), roadmap size, EKF steps, attachment
// calls, planner expansions, peak RSS, the paper's figure and the speed-up.
// Writes one CSV row per run to bench/out/table1.csv (--out to change).
// Run on purpose, not in CI.
//
// Both feasibility policies of the paper's eta check are run (--feasibility):
// prune (an action whose goal covariance exceeds eta is no successor) and
// check_final (the plan is searched without it and rejected at the end).
// The table gives medians with the interquartile range (IQR) of time and cost.
//
//   table1_bench [--seeds N] [--c 2,4,6] [--d 1,1.5,2] [--modes mptp,petlon]
//                [--feasibility prune,check_final] [--time-limit S] [--out PATH]
//                [--world PATH]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "paper_bench.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/statistics.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/task/plan_request.h"

namespace {

using Clock = std::chrono::steady_clock;

double peakRssMb() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kB
}

/// The paper's Table 1: {time [s], cost} per (mode, d, c); NaN = "-".
struct PaperCell {
  double time, cost;
};
PaperCell paper(const std::string& mode, const std::string& d, int c) {
  static const std::map<std::string, std::vector<PaperCell>> t = {
      {"mptp/1", {{1.34, 83.84}, {2.24, 90.27}, {NAN, NAN}}},
      {"mptp/1.5", {{3.41, 88.18}, {7.16, 101.01}, {14.04, 237.59}}},
      {"mptp/2", {{9.11, 92.32}, {28.48, 126.96}, {46.15, 260.092}}},
      {"petlon/1", {{0.47, 47.80}, {0.77, 84.88}, {1.77, 161.47}}},
      {"petlon/1.5", {{3.17, 55.77}, {4.91, 95.74}, {7.10, 174.90}}},
      {"petlon/2", {{6.08, 56.19}, {9.86, 95.77}, {15.14, 181.06}}},
  };
  auto it = t.find(mode + "/" + d);
  const int k = c == 2 ? 0 : c == 4 ? 1 : c == 6 ? 2 : -1;
  if (it == t.end() || k < 0) return {NAN, NAN};
  return it->second[static_cast<size_t>(k)];
}

/// A planning facade on the office domain with the belief_prm attachment.
std::unique_ptr<mptp::task::PlanningFacade> officeFacade(const std::string& root, const std::string& world) {
  mptp::task::PlanningSetup setup;
  setup.domain_file = root + "/pddl/office/domain.pddl";
  setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml", {"world_file=" + world}};
  auto f = mptp::task::PlanningFacade::create(setup);
  if (!f) {
    std::cerr << f.status().toString() << "\n";
    std::exit(3);
  }
  return std::move(f).value();
}

/// Plans `problem` (A*, optimal) within `time_limit` [s] with the facade's
/// attachment for (mode, seed, d).
mptp::task::PlanResult planWith(mptp::task::PlanningFacade& facade, const std::string& problem,
                                const std::string& mode, int seed, double d, double time_limit,
                                mptp::task::FeasibilityPolicy feasibility = mptp::task::FeasibilityPolicy::kPrune) {
  mptp::task::PlanRequest req;
  req.problem_path = problem;
  req.cost_mode = mode;
  req.seed = seed;
  req.density = d;
  req.search.time_limit = time_limit;
  req.feasibility = feasibility;
  return facade.plan(req);
}

struct Run {
  bool ok = false;        ///< ran (no input error)
  bool plan = false;      ///< a feasible plan was found
  bool timeout = false;   ///< hit the time limit
  double create_s = 0, plan_s = 0, cost = NAN;
  double length = NAN;          ///< the plan's path length [m]
  double max_goal_trace = NAN;  ///< the largest tr(Sigma) at an action's goal (what eta bounds) [m^2 + rad^2]
  long nodes = 0, edges = 0, ekf = 0, calls = 0, expanded = 0, memo_hits = 0, topped_up = 0;
  double free_area = 0;
  std::string status;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string root = mptp::packageDirectory();
  int seeds = 25;
  std::vector<std::string> cs{"2", "4", "6"}, ds{"1", "1.5", "2"}, modes{"mptp", "petlon"},
      feasibilities{"prune", "check_final"};
  double time_limit = 60;
  std::string out_path = root + "/bench/out/table1.csv";
  std::string world = "config/worlds/office.yaml";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--c") { s = mptp::assign(args.value(), &v); cs = mptp::splitList(v); }
    else if (a == "--d") { s = mptp::assign(args.value(), &v); ds = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--feasibility") { s = mptp::assign(args.value(), &v); feasibilities = mptp::splitList(v); }
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else if (a == "--world") s = mptp::assign(args.value(), &world);
    else {
      std::cerr << "usage: table1_bench [--seeds N] [--c 2,4,6] [--d 1,1.5,2] [--modes mptp,petlon] "
                   "[--feasibility prune,check_final] [--time-limit S] [--out PATH] [--world PATH]\n";
      return 3;
    }
    if (!s) {
      std::cerr << "error: " << s.message() << "\n";
      return 3;
    }
  }
  if (seeds < 1) {
    std::cerr << "--seeds must be >= 1\n";
    return 3;
  }
  std::filesystem::create_directories(std::filesystem::path(out_path).parent_path());
  for (const auto& f : feasibilities) {
    if (f != "prune" && f != "check_final") {
      std::cerr << "--feasibility: '" << f << "' is not prune or check_final\n";
      return 3;
    }
  }
  std::ofstream csv(out_path);
  csv << "# table1_bench on " << world << ", optimal A*, time limit " << time_limit
      << " s; total_s includes building the roadmap; machine: " << mptp::bench::machine() << "\n";
  csv << "feasibility,mode,d,c,seed,status,plan,timeout,create_s,plan_s,total_s,cost,nodes,edges,ekf_steps,attachment_calls,"
         "memo_hits,expanded,peak_rss_mb,free_area_m2,topped_up_regions,belief_search,roadmap_in_time,length_m,max_goal_trace\n";

  // Warm-up, untimed: the process's one-time costs (shared libraries' lazy
  // binding, first page faults of the allocator's arenas, the map image's
  // first read) would otherwise land on whichever cell runs first.
  {
    auto warm = officeFacade(root, world);
    (void)planWith(*warm, root + "/pddl/office/problems/office_c2.pddl", "mptp", -1, 1.0, 0.0);
  }

  std::printf("Table 1 on world %s, %d seed(s), time limit %.0f s per run (times: medians in s; "
              "'total' includes building the roadmap, 'plan' does not; after one untimed warm-up run)\n",
              world.c_str(), seeds, time_limit);
  std::printf("machine: %s\n", mptp::bench::machine().c_str());
  std::printf("%-11s %-6s %-4s %-2s | %8s %15s %8s %9s %17s %7s | %8s %8s %8s | %3s %3s | %6s %6s %9s %6s %6s %7s\n",
              "feasibility", "mode", "d", "c", "total", "IQR", "plan", "cost", "IQR", "no-plan", "paper_t", "paper_c",
              "speedup", "TO", "ok", "nodes", "edges", "ekf", "calls", "expand", "rss_MB");
  std::vector<std::string> timeouts;
  for (const auto& feas : feasibilities) {
  const auto policy = feas == "prune" ? mptp::task::FeasibilityPolicy::kPrune : mptp::task::FeasibilityPolicy::kCheckFinal;
  for (const auto& mode : modes) {
    for (const auto& d : ds) {
      for (const auto& c : cs) {
        const std::string problem_path = root + "/pddl/office/problems/office_c" + c + ".pddl";
        std::vector<Run> runs;
        for (int seed = 1; seed <= seeds; ++seed) {
          Run r;
          // A facade of its own per run: its time includes building the roadmap.
          auto facade = officeFacade(root, world);
          const auto t0 = Clock::now();
          auto made = facade->attachment(mode, seed, std::atof(d.c_str()));
          r.create_s = std::chrono::duration<double>(Clock::now() - t0).count();
          if (!made) {
            std::cerr << made.status().toString() << "\n";
            return 3;
          }
          mptp::task::SemanticAttachment* attachment = *made;
          const auto t1 = Clock::now();
          const mptp::task::PlanResult res = planWith(*facade, problem_path, mode, seed, std::atof(d.c_str()), time_limit, policy);
          r.plan_s = std::chrono::duration<double>(Clock::now() - t1).count();
          r.ok = res.status != mptp::task::PlanStatus::kInputError;
          r.plan = res.hasPlan();
          r.timeout = res.status == mptp::task::PlanStatus::kTimeLimit ||
                      (res.status == mptp::task::PlanStatus::kBestFound && r.plan_s >= time_limit);
          r.status = mptp::task::planStatusName(res.status);
          if (r.plan) {
            r.cost = res.cost;
            r.length = mptp::bench::planLength(res);
            r.max_goal_trace = 0;
            for (const auto& st : res.steps)
              if (st.attachment_called) r.max_goal_trace = std::max(r.max_goal_trace, st.attachment_values.bound);
          }
          r.calls = res.stats.attachment_calls;
          r.expanded = res.stats.expanded;
          if (auto* bp = dynamic_cast<mptp::motion::BeliefPrmAttachment*>(attachment)) {
            const auto& m = bp->module();
            r.nodes = static_cast<long>(m.roadmap().nodes().size());
            r.edges = static_cast<long>(m.roadmap().edgeCount());
            r.free_area = m.roadmap().freeArea();
            r.topped_up = m.roadmap().toppedUpRegions();
            r.ekf = m.ekfPredicts() + m.ekfUpdates();
            r.memo_hits = m.memoHits();
          }
          if (!r.ok) std::cerr << "run " << mode << " d=" << d << " c=" << c << " seed " << seed << ": "
                               << res.message << "\n";
          std::string search = "-";
          if (auto* bp = dynamic_cast<mptp::motion::BeliefPrmAttachment*>(attachment))
            search = mptp::motion::searchAlgorithmName(bp->module().options().search);
          csv << feas << "," << mode << "," << d << "," << c << "," << seed << "," << r.status << "," << (r.plan ? 1 : 0) << ","
              << (r.timeout ? 1 : 0) << "," << r.create_s << "," << r.plan_s << "," << r.create_s + r.plan_s << ","
              << r.cost << "," << r.nodes << "," << r.edges << "," << r.ekf << "," << r.calls << "," << r.memo_hits
              << "," << r.expanded << "," << peakRssMb() << "," << r.free_area << "," << r.topped_up << "," << search
              << ",1," << r.length << "," << r.max_goal_trace << "\n";
          csv.flush();
          if (r.timeout) timeouts.push_back(feas + " " + mode + " d=" + d + " c=" + c + " seed " + std::to_string(seed));
          runs.push_back(r);
        }
        std::vector<double> total, plan, cost, nodes, edges, ekf, calls, exp;
        int no_plan = 0, to = 0, ok = 0;
        for (const auto& r : runs) {
          total.push_back(r.create_s + r.plan_s);
          plan.push_back(r.plan_s);
          if (r.plan) cost.push_back(r.cost);
          else ++no_plan;
          to += r.timeout ? 1 : 0;
          ok += r.ok ? 1 : 0;
          nodes.push_back(static_cast<double>(r.nodes));
          edges.push_back(static_cast<double>(r.edges));
          ekf.push_back(static_cast<double>(r.ekf));
          calls.push_back(static_cast<double>(r.calls));
          exp.push_back(static_cast<double>(r.expanded));
        }
        const PaperCell pc = paper(mode, d, std::atoi(c.c_str()));
        const double mt = mptp::median(total);
        char cost_s[32], paper_t[32], paper_c[32], speed[32];
        if (2 * to > static_cast<int>(runs.size())) std::snprintf(cost_s, sizeof cost_s, "TO");
        else if (2 * no_plan > static_cast<int>(runs.size()) || cost.empty()) std::snprintf(cost_s, sizeof cost_s, "-");
        else std::snprintf(cost_s, sizeof cost_s, "%.2f", mptp::median(cost));
        if (std::isnan(pc.time)) {
          std::snprintf(paper_t, sizeof paper_t, "-");
          std::snprintf(paper_c, sizeof paper_c, "-");
          std::snprintf(speed, sizeof speed, "-");
        } else {
          std::snprintf(paper_t, sizeof paper_t, "%.2f", pc.time);
          std::snprintf(paper_c, sizeof paper_c, "%.2f", pc.cost);
          std::snprintf(speed, sizeof speed, "%.1fx", pc.time / mt);
        }
        char tiqr[32], ciqr[32];
        std::snprintf(tiqr, sizeof tiqr, "%.3f-%.3f", mptp::quantile(total, 0.25), mptp::quantile(total, 0.75));
        if (cost.empty()) std::snprintf(ciqr, sizeof ciqr, "-");
        else std::snprintf(ciqr, sizeof ciqr, "%.2f-%.2f", mptp::quantile(cost, 0.25), mptp::quantile(cost, 0.75));
        std::printf("%-11s %-6s %-4s %-2s | %8.3f %15s %8.3f %9s %17s %4d/%-2zu | %8s %8s %8s | %3d %3d | %6.0f %6.0f %9.0f %6.0f %6.0f %7.1f\n",
                    feas.c_str(), mode.c_str(), d.c_str(), c.c_str(), mt, tiqr, mptp::median(plan), cost_s, ciqr, no_plan, runs.size(), paper_t,
                    paper_c, speed, to, ok, mptp::median(nodes), mptp::median(edges), mptp::median(ekf), mptp::median(calls), mptp::median(exp),
                    peakRssMb());
        std::fflush(stdout);
      }
    }
  }
  }
  if (timeouts.empty()) {
    std::printf("no run hit the %.0f s time limit\n", time_limit);
  } else {
    std::printf("runs that hit the %.0f s time limit:\n", time_limit);
    for (const auto& t : timeouts) std::printf("  %s\n", t.c_str());
  }
  std::printf("CSV: %s\n", out_path.c_str());
  return 0;
}
