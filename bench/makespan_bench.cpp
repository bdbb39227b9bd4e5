// makespan_bench [--csv FILE]
//
// Makespan optimisation (issue 14 item 4) on the project's own temporal
// domains (test/data/pddl/gate, crane) with (:metric minimize (total-time)):
// the gate_2 fixture, 10 generated gate instances and 10 generated one-beam
// crane instances (the instances of task_temporal_soundness_test). Per
// instance: the default A* (makespan, status, time, expansions), anytime
// mode's first plan (makespan, time), and the brute force of
// test/unit/brute_force.h (the optimum over plans of up to 24 happenings for
// gate and 14 for crane, found without the planner's search; its time).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "../test/unit/brute_force.h"
#include "../test/unit/temporal_instances.h"
#include "bench_machine.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/temporal_planner.h"

namespace {

using Clock = std::chrono::steady_clock;

using mptp::bench::machine;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  std::string csv = "bench/out/makespan_bench.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else s = mptp::Status::inputError("unknown option '" + a + "'");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  struct Instance {
    std::string name, domain, problem;
    int max_happenings;
  };
  std::vector<Instance> all;
  const std::string gate = readFile(root + "/test/data/pddl/gate/domain.pddl");
  const std::string crane = readFile(root + "/test/data/pddl/crane/domain.pddl");
  all.push_back({"gate_2", gate, mptp::instances::withMakespanMetric(readFile(root + "/test/data/pddl/gate/gate_2.pddl")), 24});
  std::mt19937 rng(20261219);
  for (int i = 0; i < 10; ++i)
    all.push_back({"gate_gen_" + std::to_string(i), gate,
                   mptp::instances::withMakespanMetric(mptp::instances::gateProblem(rng, i)), 24});
  std::mt19937 rng2(1219);
  for (int i = 0, made = 0; made < 10; ++i) {
    const std::string p = mptp::instances::craneProblem(rng2, i);
    if (p.find(" b1 ") != std::string::npos || p.find(" b1)") != std::string::npos) continue;
    ++made;
    all.push_back({"crane_gen_" + std::to_string(i), crane, mptp::instances::withMakespanMetric(p), 14});
  }
  std::ofstream out(csv);
  out << "instance,astar_status,astar_makespan,astar_s,expanded,first_makespan,first_s,brute_makespan,brute_s,"
         "brute_nodes,brute_complete\n";
  std::printf("makespan_bench: %s\n", machine().c_str());
  std::printf("%-13s | %-8s | %9s | %8s | %8s | %14s | %8s | %11s | %8s | %5s\n", "instance", "A*", "makespan", "A* s",
              "expanded", "first makespan", "first s", "brute force", "brute s", "agree");
  int agree = 0;
  for (const auto& in : all) {
    auto d = mptp::pddl::parseDomain(in.domain, "domain.pddl");
    auto p = d ? mptp::pddl::parseProblem(in.problem, in.name + ".pddl", *d)
               : mptp::Result<mptp::pddl::Problem>(d.status());
    auto gt = p ? mptp::pddl::ground(*d, *p) : mptp::Result<mptp::pddl::GroundTask>(p.status());
    if (!gt) {
      std::cerr << in.name << ": " << gt.status().toString() << "\n";
      return 3;
    }
    mptp::task::PlannerOptions opt;
    auto t0 = Clock::now();
    const mptp::task::PlanResult a = mptp::task::TemporalPlanner(*gt, nullptr, opt).solve();
    const double a_s = seconds(t0);
    mptp::task::PlannerOptions any = opt;
    any.mode = mptp::task::SearchMode::kAnytime;
    const mptp::task::PlanResult n = mptp::task::TemporalPlanner(*gt, nullptr, any).solve();
    const double first = n.improvements.empty() ? NAN : n.improvements.front().second;
    t0 = Clock::now();
    mptp::bruteforce::BruteForce brute(*d, *p, *gt, mptp::bruteforce::BruteObjective::kMakespan, in.max_happenings,
                                        20000000, opt.epsilon);
    const mptp::bruteforce::BruteForceResult b = brute.solve();
    const double b_s = seconds(t0);
    const bool same = a.hasPlan() && b.found && b.complete && std::fabs(a.cost - b.value) < 1e-6;
    agree += same ? 1 : 0;
    std::printf("%-13s | %-8s | %9.3f | %8.3f | %8ld | %14.3f | %8.3f | %11.3f | %8.3f | %5s\n", in.name.c_str(),
                mptp::task::planStatusName(a.status), a.cost, a_s, a.stats.expanded, first,
                n.stats.first_plan_seconds, b.value, b_s, same ? "yes" : (b.complete ? "NO" : "limit"));
    out << in.name << "," << mptp::task::planStatusName(a.status) << "," << a.cost << "," << a_s << ","
        << a.stats.expanded << "," << first << "," << n.stats.first_plan_seconds << "," << b.value << "," << b_s
        << "," << b.nodes << "," << (b.complete ? 1 : 0) << "\n";
  }
  std::printf("%d of %zu A* makespans equal the brute force's optimum; first: anytime mode's first plan\n", agree,
              all.size());
  return 0;
}
