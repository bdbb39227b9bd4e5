// pddl_bench [--repeat N]: parse and ground every shipped problem; prints a
// CSV table (ms per run, median of N runs) with the ground-task counts.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <dirent.h>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/statistics.h"
#include "mptp/common/resource_path.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/table_attachment.h"

namespace {

std::vector<std::string> list(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".pddl") out.push_back(n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 21;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {  // other arguments are ignored
    mptp::Status s;
    if (args.arg() == "--repeat") s = mptp::assign(args.integer(1), &repeat);
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  mptp::task::TableAttachment table;
  mptp::pddl::GroundingOptions opt;
  opt.indirect_functions = table.indirectFunctions();
  opt.trigger_functions = table.triggerFunctions();
  std::printf("domain,problem,facts,numeric_vars,actions,candidates,pruned_static,pruned_unreachable,"
              "parse_ms,ground_ms,total_ms\n");
  double worst = 0;
  for (const std::string name : {"office", "corridor", "willow"}) {
    const std::string dir = root + "/pddl/" + name;
    for (const auto& f : list(dir + "/problems")) {
      std::vector<double> parse_ms, ground_ms;
      mptp::pddl::GroundingStats stats;
      for (int i = 0; i < repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        auto d = mptp::pddl::loadDomain(dir + "/domain.pddl");
        if (!d) { std::fprintf(stderr, "%s\n", d.status().toString().c_str()); return 3; }
        auto p = mptp::pddl::loadProblem(dir + "/problems/" + f, *d);
        if (!p) { std::fprintf(stderr, "%s\n", p.status().toString().c_str()); return 3; }
        const auto t1 = std::chrono::steady_clock::now();
        auto t = mptp::pddl::ground(*d, *p, opt);
        if (!t) { std::fprintf(stderr, "%s\n", t.status().toString().c_str()); return 3; }
        const auto t2 = std::chrono::steady_clock::now();
        parse_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        ground_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
        stats = t->stats;
      }
      const double pm = mptp::median(parse_ms), gm = mptp::median(ground_ms);
      worst = std::max(worst, pm + gm);
      std::printf("%s,%s,%zu,%zu,%zu,%zu,%zu,%zu,%.3f,%.3f,%.3f\n", name.c_str(), f.c_str(), stats.facts,
                  stats.variables, stats.actions, stats.candidate_actions, stats.static_pruned,
                  stats.unreachable_pruned, pm, gm, pm + gm);
    }
  }
  std::printf("# worst parse+ground: %.3f ms (target < 50 ms), median of %d runs\n", worst, repeat);
  return 0;
}
