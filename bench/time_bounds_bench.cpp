// time_bounds_bench (issue 16 item 6): is the time limit of a planning call
// honoured, roadmap construction included? For every shipped problem
// (pddl/<world>/problems/*.pddl, the belief-space PRM on config/worlds/<world>.yaml),
// both search modes and limits T in --limits, one call through a fresh
// PlanningFacade (so the roadmap is built inside the call), timed from the
// outside. overrun = wall - T (when the call ended by its limit); the bound is
// 5 % of T + 50 ms. Prints one CSV row per call, then the worst overrun and
// whether every call kept the bound; exits 1 if one did not. Run on purpose,
// not in CI (timing):
//
//   time_bounds_bench [--limits 0.05,0.2,1] [--modes optimal,anytime] [--worlds office,corridor,willow]
//                     [--cost-mode mptp] [--out FILE.csv]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/resource_path.h"
#include "mptp/task/plan_request.h"

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string limits_arg = "0.05,0.2,1", modes_arg = "optimal,anytime", worlds_arg = "office,corridor,willow";
  std::string cost_mode = "mptp", out_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "time_bounds_bench: " << a << " needs a value\n";
        std::exit(3);
      }
      return argv[++i];
    };
    if (a == "--limits") limits_arg = next();
    else if (a == "--modes") modes_arg = next();
    else if (a == "--worlds") worlds_arg = next();
    else if (a == "--cost-mode") cost_mode = next();
    else if (a == "--out") out_path = next();
    else {
      std::cerr << "time_bounds_bench: unknown option '" << a << "'\n";
      return 3;
    }
  }
  std::vector<double> limits;
  for (const auto& l : splitList(limits_arg)) limits.push_back(std::stod(l));
  const std::string root = mptp::packageDirectory();
  std::ostringstream csv;
  csv << "world,problem,mode,limit_s,wall_s,status,ended_by_limit,overrun_s,bound_s,within\n";
  double worst = -1e9, worst_ratio = 0;
  std::string worst_case;
  int calls = 0, outside = 0;
  for (const auto& world : splitList(worlds_arg)) {
    const std::string dir = root + "/pddl/" + world + "/problems";
    std::vector<std::string> problems;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".pddl") problems.push_back(e.path().string());
    std::sort(problems.begin(), problems.end());
    for (const auto& problem : problems)
      for (const auto& mode : splitList(modes_arg))
        for (double limit : limits) {
          mptp::task::PlanningSetup setup;
          setup.world_file = root + "/config/worlds/" + world + ".yaml";
          setup.domain_file = root + "/pddl/" + world + "/domain.pddl";
          setup.attachment.name = "belief_prm";
          setup.attachment.config_file = root + "/config/belief_prm.yaml";
          setup.attachment.overrides = {"world_file=" + setup.world_file};
          auto facade = mptp::task::PlanningFacade::create(setup);
          if (!facade) {
            std::cerr << "time_bounds_bench: " << facade.status().message() << "\n";
            return 3;
          }
          mptp::task::PlanRequest req;
          req.problem_path = problem;
          req.cost_mode = cost_mode;
          req.search.mode = mode == "anytime" ? mptp::task::SearchMode::kAnytime : mptp::task::SearchMode::kOptimal;
          req.search.time_limit = limit;
          const auto t0 = std::chrono::steady_clock::now();
          const mptp::task::PlanResult r = (*facade)->plan(req);
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          // A call that finished before its limit has nothing to honour.
          const bool by_limit = r.status == mptp::task::PlanStatus::kTimeLimit ||
                                (r.status == mptp::task::PlanStatus::kBestFound &&
                                 r.message.find("time limit") != std::string::npos);
          const double overrun = wall - limit;
          const double bound = 0.05 * limit + 0.05;
          const bool within = overrun <= bound;
          ++calls;
          if (!within) ++outside;
          if (overrun > worst) {
            worst = overrun;
            worst_ratio = overrun / bound;
            worst_case = world + " " + std::filesystem::path(problem).filename().string() + " " + mode + " T=" +
                         std::to_string(limit) + " (" + mptp::task::planStatusName(r.status) + ")";
          }
          csv << world << "," << std::filesystem::path(problem).filename().string() << "," << mode << "," << limit
              << "," << wall << "," << mptp::task::planStatusName(r.status) << "," << (by_limit ? 1 : 0) << ","
              << overrun << "," << bound << "," << (within ? 1 : 0) << "\n";
          std::cerr << "." << std::flush;
        }
  }
  std::cerr << "\n";
  std::ostringstream summary;
  summary << "# time_bounds_bench on " << mptp::bench::machine() << ": " << calls << " calls, cost mode " << cost_mode
          << ", limits " << limits_arg << " s, modes " << modes_arg << "\n"
          << "# worst overrun " << worst << " s (" << worst_ratio << " x its bound 5 % T + 50 ms): " << worst_case
          << "\n"
          << "# " << outside << " of " << calls << " calls outside the bound\n";
  std::cout << summary.str() << csv.str();
  if (!out_path.empty()) {
    std::ofstream f(out_path);
    f << summary.str() << csv.str();
  }
  return outside == 0 ? 0 : 1;
}
