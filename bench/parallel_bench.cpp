// parallel_bench [--seeds N] [--threads LIST] [--csv FILE]
//
// Parallel motion evaluation in-process (PlannerOptions::threads, issue 14
// item 6): the default A* with MPTP cost on office c = 4, 6, Willow k = 3, 4
// and corridor |R| = 5, for each number of threads (default 1 and 2). Every
// run builds its own roadmap (a fresh facade, so the module's memo starts
// empty), then plans; reported are the search time (roadmap excluded), the
// time inside attachment calls, the calls made and how many of them ran ahead
// of their pop in a parallel batch, and whether the plan equals the one of
// the first thread count (same steps, same cost). Speed-up: median search
// time with the first thread count over the median with this one. Medians
// over the seeds (seed = roadmap and observation seed).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/statistics.h"
#include "mptp/task/plan_request.h"

namespace {

using mptp::bench::machine;

std::string planKey(const mptp::task::PlanResult& r) {
  std::ostringstream os;
  os.precision(17);
  os << r.cost;
  for (const auto& s : r.steps) os << "|" << s.start << " " << s.actionString() << " " << s.cost;
  return os.str();
}

std::vector<int> parseList(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 3;
  std::string csv = "bench/out/parallel_bench.csv", thread_list = "1,2";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--threads") s = mptp::assign(args.value(), &thread_list);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else s = mptp::Status::inputError("unknown option '" + a + "'");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  std::vector<int> threads;
  try {
    threads = parseList(thread_list);
  } catch (const std::exception&) {
    std::fprintf(stderr, "error: --threads: expected a comma-separated list of integers, found '%s'\n",
                 thread_list.c_str());
    return 3;
  }
  if (threads.empty()) return 3;
  const std::string root = mptp::packageDirectory();
  std::ofstream out(csv);
  out << "problem,threads,seed,status,cost,search_s,attachment_s,attachment_calls,calls_ahead,expanded,same_plan\n";
  std::printf("parallel_bench: %s, %u cores; MPTP cost, default A*; medians of %d seeds\n", machine().c_str(),
              std::thread::hardware_concurrency(), seeds);
  std::printf("%-16s | %7s | %9s | %12s | %7s | %11s | %9s | %8s\n", "problem", "threads", "search s", "attachment s",
              "calls", "calls ahead", "same plan", "speed-up");
  struct Problem {
    std::string world, file;
  };
  const std::vector<Problem> problems = {{"office", "office_c4"},   {"office", "office_c6"},
                                         {"willow", "willow_k3"},   {"willow", "willow_k4"},
                                         {"corridor", "corridor_rooms_5"}};
  for (const auto& p : problems) {
    std::vector<std::string> reference(static_cast<size_t>(seeds));
    double base = NAN;
    for (size_t ti = 0; ti < threads.size(); ++ti) {
      std::vector<double> search, attach, calls, ahead;
      int same = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        mptp::task::PlanningSetup setup;
        setup.domain_file = root + "/pddl/" + p.world + "/domain.pddl";
        setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml",
                            {"world_file=" + root + "/config/worlds/" + p.world + ".yaml"}};
        auto facade = mptp::task::PlanningFacade::create(setup);
        if (!facade) {
          std::cerr << facade.status().toString() << "\n";
          return 3;
        }
        auto att = (*facade)->attachment("mptp", seed);  // builds the roadmap, outside the timing
        if (!att) {
          std::cerr << att.status().toString() << "\n";
          return 3;
        }
        mptp::task::PlanRequest req;
        req.problem_path = root + "/pddl/" + p.world + "/problems/" + p.file + ".pddl";
        req.cost_mode = "mptp";
        req.seed = seed;
        req.search.threads = threads[ti];
        req.search.time_limit = 300;
        const mptp::task::PlanResult res = (*facade)->plan(req);
        const std::string key = planKey(res);
        if (ti == 0) reference[static_cast<size_t>(seed - 1)] = key;
        const bool equal = key == reference[static_cast<size_t>(seed - 1)];
        same += equal ? 1 : 0;
        search.push_back(res.stats.total_seconds);
        attach.push_back(res.stats.attachment_seconds);
        calls.push_back(static_cast<double>(res.stats.attachment_calls));
        ahead.push_back(static_cast<double>(res.stats.attachment_calls_ahead));
        out << p.file << "," << threads[ti] << "," << seed << "," << mptp::task::planStatusName(res.status) << ","
            << res.cost << "," << res.stats.total_seconds << "," << res.stats.attachment_seconds << ","
            << res.stats.attachment_calls << "," << res.stats.attachment_calls_ahead << "," << res.stats.expanded
            << "," << (equal ? 1 : 0) << "\n";
      }
      const double med = mptp::median(search);
      if (ti == 0) base = med;
      std::printf("%-16s | %7d | %9.3f | %12.3f | %7.0f | %11.0f | %5d/%-3d | %8.2f\n", p.file.c_str(), threads[ti], med,
                  mptp::median(attach), mptp::median(calls), mptp::median(ahead), same, seeds, base / med);
    }
  }
  std::printf("search s: planning time after the roadmap; speed-up: median search s at %d threads / this row's\n",
              threads.front());
  return 0;
}
