// time_bounds_bench (issue 16 item 6): is the time limit of a planning call
// honoured, roadmap construction included? For every shipped problem
// (pddl/<world>/problems/*.pddl, the belief-space PRM on config/worlds/<world>.yaml),
// both search modes and limits T in --limits, one call through a fresh
// PlanningFacade (so the roadmap is built inside the call), timed from the
// outside. overrun = wall - T (when the call ended by its limit); the bound is
// 5 % of T + 50 ms. Prints one CSV row per call, then the worst overrun and
// whether every call kept the bound; exits 1 if one did not. With
// --generated N (default 4) it also runs the evaluation's generated benches:
// N corridor variants with 5 automatic doors and 7 rooms to visit (as
// doors_bench makes them, under bench/out/time_bounds_worlds/) and N random
// sets of 8 rooms on the shipped corridor (as corridor_scaling_bench draws
// them), from --seed. Run on purpose, not in CI (timing):
//
//   time_bounds_bench [--limits 0.05,0.2,1] [--modes optimal,anytime] [--worlds office,corridor,willow]
//                     [--cost-mode mptp] [--generated N] [--seed S] [--out FILE.csv]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "corridor_variants.h"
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
  int generated = 4, seed = 1;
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
    else if (a == "--generated") generated = std::stoi(next());
    else if (a == "--seed") seed = std::stoi(next());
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
  // One case: a world file, its domain, and a problem file or goal regions.
  struct Case {
    std::string label, world_file, domain, problem;
    std::vector<std::string> goals;
  };
  std::vector<Case> cases;
  for (const auto& world : splitList(worlds_arg)) {
    const std::string dir = root + "/pddl/" + world + "/problems";
    std::vector<std::string> problems;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".pddl") problems.push_back(e.path().string());
    std::sort(problems.begin(), problems.end());
    for (const auto& problem : problems)
      cases.push_back({world, root + "/config/worlds/" + world + ".yaml", root + "/pddl/" + world + "/domain.pddl",
                       problem, {}});
  }
  std::mt19937 rng(static_cast<unsigned>(seed));
  const std::vector<std::string> rooms{"r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "r10"};
  const std::string worlds_dir = root + "/bench/out/time_bounds_worlds";
  for (int i = 1; i <= generated; ++i) {
    std::vector<int> idx(mptp::bench::roomWalls().size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int>(k);
    std::shuffle(idx.begin(), idx.end(), rng);
    std::vector<int> walls(idx.begin(), idx.begin() + 5);
    std::sort(walls.begin(), walls.end());
    const std::string w = worlds_dir + "/doors5_" + std::to_string(i) + ".yaml";
    if (mptp::Status st = mptp::bench::writeVariant(root + "/config/worlds/corridor.yaml", walls, w); !st) {
      std::cerr << "time_bounds_bench: " << st.toString() << "\n";
      return 3;
    }
    std::vector<std::string> seven = rooms, eight = rooms;
    std::shuffle(seven.begin(), seven.end(), rng);
    seven.resize(7);
    std::shuffle(eight.begin(), eight.end(), rng);
    eight.resize(8);
    cases.push_back({"doors5_" + std::to_string(i), w, root + "/pddl/corridor/domain.pddl", "", seven});
    cases.push_back({"corridor", root + "/config/worlds/corridor.yaml", root + "/pddl/corridor/domain.pddl", "",
                     eight});
  }
  for (const auto& c : cases) {
    std::string problem_name = std::filesystem::path(c.problem).filename().string();
    if (c.problem.empty()) {
      problem_name = "visit";
      for (const auto& g : c.goals) problem_name += "_" + g;
    }
    const std::string world = c.label;
    for (const auto& mode : splitList(modes_arg))
        for (double limit : limits) {
          mptp::task::PlanningSetup setup;
          setup.world_file = c.world_file;
          setup.domain_file = c.domain;
          setup.attachment.name = "belief_prm";
          setup.attachment.config_file = root + "/config/belief_prm.yaml";
          setup.attachment.overrides = {"world_file=" + setup.world_file};
          auto facade = mptp::task::PlanningFacade::create(setup);
          if (!facade) {
            std::cerr << "time_bounds_bench: " << facade.status().message() << "\n";
            return 3;
          }
          mptp::task::PlanRequest req;
          req.problem_path = c.problem;
          req.goal_regions = c.goals;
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
            worst_case = world + " " + problem_name + " " + mode + " T=" +
                         std::to_string(limit) + " (" + mptp::task::planStatusName(r.status) + ")";
          }
          csv << world << "," << problem_name << "," << mode << "," << limit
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
