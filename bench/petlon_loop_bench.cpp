// petlon_loop_bench: the semantic-attachment search (the paper's Algorithm 1)
// against PETLON as an algorithm (task/petlon_loop.h: plan with optimistic
// costs, motion-plan the plan, replan with the learned costs), on the same
// roadmap, attachment and cost mode. The paper compares them on Willow
// (§V: PETLON cost 3.69 s for k = 2, against about 15 s for PETLON itself).
//
// Each run gets two fresh facades on the same seed (the same roadmap): one
// plans with the attachment search, the other with the loop, so neither reads
// motion answers memoised by the other. Times are planning only (the roadmap
// is built before the clock starts). One CSV row per (problem, mode, seed,
// strategy) to bench/out/petlon_loop.csv (--out to change).
// Run on purpose, not in CI.
//
//   petlon_loop_bench [--seeds N] [--problems willow_k2,office_c2,...]
//                     [--modes petlon,mptp] [--time-limit S] [--out PATH]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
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

using mptp::bench::machine;

/// "willow_k2" -> "willow".
std::string domainOf(const std::string& problem) { return problem.substr(0, problem.find('_')); }

std::unique_ptr<mptp::task::PlanningFacade> facadeFor(const std::string& root, const std::string& domain) {
  mptp::task::PlanningSetup setup;
  setup.domain_file = root + "/pddl/" + domain + "/domain.pddl";
  setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml",
                      {"world_file=" + root + "/config/worlds/" + domain + ".yaml"}};
  auto f = mptp::task::PlanningFacade::create(setup);
  if (!f) {
    std::cerr << f.status().toString() << "\n";
    std::exit(3);
  }
  return std::move(f).value();
}

struct Run {
  std::string status;
  bool plan = false;
  double seconds = 0, cost = NAN, length = NAN;
  double roadmap_s = 0;  ///< building the roadmap, before the planning clock starts
  std::string search = "-";
  long iterations = 0, motion_queries = 0, calls = 0, expanded = 0, nodes = 0, edges = 0;
};

Run plan(const std::string& root, const std::string& problem, const std::string& mode, int seed,
         mptp::task::PlanStrategy strategy, double time_limit) {
  const std::string domain = domainOf(problem);
  auto facade = facadeFor(root, domain);
  Run r;
  const auto t_roadmap = Clock::now();
  auto att = facade->attachment(mode, seed);
  r.roadmap_s = std::chrono::duration<double>(Clock::now() - t_roadmap).count();
  if (!att) {
    std::cerr << att.status().toString() << "\n";
    std::exit(3);
  }
  const mptp::bench::RoadmapInfo info = mptp::bench::roadmapInfo(*att);
  r.nodes = info.nodes;
  r.edges = info.edges;
  r.search = info.search;
  mptp::task::PlanRequest req;
  req.problem_path = root + "/pddl/" + domain + "/problems/" + problem + ".pddl";
  req.cost_mode = mode;
  req.seed = seed;
  req.strategy = strategy;
  req.search.time_limit = time_limit;
  const auto t0 = Clock::now();
  const mptp::task::PlanResult res = facade->plan(req);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.status = mptp::task::planStatusName(res.status);
  r.plan = res.hasPlan();
  if (r.plan) {
    r.cost = res.cost;
    r.length = mptp::bench::planLength(res);
  }
  r.iterations = res.stats.loop_iterations;
  r.motion_queries = res.stats.motion_queries;
  r.calls = res.stats.attachment_calls;
  r.expanded = res.stats.expanded;
  if (res.status == mptp::task::PlanStatus::kInputError) std::cerr << problem << ": " << res.message << "\n";
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = mptp::packageDirectory();
  int seeds = 5;
  std::vector<std::string> problems{"willow_k2", "willow_k3", "willow_k4", "office_c2", "office_c4", "office_c6"};
  std::vector<std::string> modes{"petlon", "mptp"};
  double time_limit = 120;
  std::string out_path = root + "/bench/out/petlon_loop.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--problems") { s = mptp::assign(args.value(), &v); problems = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else {
      std::cerr << "usage: petlon_loop_bench [--seeds N] [--problems willow_k2,office_c2,...] "
                   "[--modes petlon,mptp] [--time-limit S] [--out PATH]\n";
      return 3;
    }
    if (!s) {
      std::cerr << "error: " << s.message() << "\n";
      return 3;
    }
  }
  std::filesystem::create_directories(std::filesystem::path(out_path).parent_path());
  std::ofstream csv(out_path);
  csv << "# machine: " << machine() << "; belief search: the configuration's (config/belief_prm.yaml); "
      << "times exclude building the roadmap\n";
  csv << "problem,mode,seed,strategy,status,plan,seconds,cost,loop_iterations,motion_queries,attachment_calls,"
         "expanded,nodes,edges,length_m,belief_search,roadmap_in_time,roadmap_s\n";
  (void)plan(root, problems.front(), modes.front(), 1, mptp::task::PlanStrategy::kAttachmentSearch, 0);  // warm-up

  std::printf("Attachment search against the PETLON loop, same roadmap per seed, %d seed(s), time limit %.0f s\n"
              "(times: medians in s, planning only; machine: %s)\n",
              seeds, time_limit, machine().c_str());
  std::printf("%-10s %-6s | %9s %9s %7s | %9s %9s %7s %6s %7s | %5s\n", "problem", "mode", "search_s", "cost",
              "calls", "loop_s", "cost", "rounds", "mq", "ratio", "same");
  for (const auto& problem : problems) {
    for (const auto& mode : modes) {
      std::vector<double> ts, tl, cs, cl, calls, rounds, mq;
      int same = 0, both = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        const Run s = plan(root, problem, mode, seed, mptp::task::PlanStrategy::kAttachmentSearch, time_limit);
        const Run l = plan(root, problem, mode, seed, mptp::task::PlanStrategy::kPetlonLoop, time_limit);
        for (const auto* r : {&s, &l}) {
          csv << problem << "," << mode << "," << seed << ","
              << (r == &s ? "attachment_search" : "petlon_loop") << "," << r->status << "," << (r->plan ? 1 : 0)
              << "," << r->seconds << "," << r->cost << "," << r->iterations << "," << r->motion_queries << ","
              << r->calls << "," << r->expanded << "," << r->nodes << "," << r->edges << "," << r->length << ","
              << r->search << ",0," << r->roadmap_s << "\n";
        }
        csv.flush();
        ts.push_back(s.seconds);
        tl.push_back(l.seconds);
        if (s.plan) cs.push_back(s.cost);
        if (l.plan) cl.push_back(l.cost);
        calls.push_back(static_cast<double>(s.calls));
        rounds.push_back(static_cast<double>(l.iterations));
        mq.push_back(static_cast<double>(l.motion_queries));
        if (s.plan && l.plan) {
          ++both;
          same += std::abs(s.cost - l.cost) <= 1e-6 * std::max(1.0, s.cost) ? 1 : 0;
        }
      }
      std::printf("%-10s %-6s | %9.3f %9.2f %7.0f | %9.3f %9.2f %7.0f %6.0f %6.1fx | %2d/%-2d\n", problem.c_str(),
                  mode.c_str(), mptp::median(ts), mptp::median(cs), mptp::median(calls), mptp::median(tl), mptp::median(cl), mptp::median(rounds),
                  mptp::median(mq), mptp::median(tl) / mptp::median(ts), same, both);
      std::fflush(stdout);
    }
  }
  std::printf("columns: calls = the search's attachment calls; rounds = the loop's task-planning rounds; mq = its "
              "motion queries; ratio = loop time / search time; same = seeds where both costs agree to 1e-6\n"
              "CSV: %s\n",
              out_path.c_str());
  return 0;
}
