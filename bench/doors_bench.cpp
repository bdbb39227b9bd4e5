// doors_bench: the paper's doors study (§V-D, "Overall planning time for
// visiting 7 rooms when the number of rooms directly connected by doors are
// varying", five cases, 25 trials each). Doors are data: each trial writes a
// variant of config/worlds/corridor.yaml with k automatic doors (k = 1..5)
// placed at random among the 8 walls between adjacent rooms (r1-r2, r2-r3,
// r3-r4, r4-r5 on the west side, r6-r7, ..., r9-r10 on the east), each a 1 m
// opening at the wall's middle as in the shipped world, and its map generated
// from the walls (as mptp_make_map does); the shipped files are not touched.
// The trial visits 7 rooms drawn at random from r2..r10, from r1, with each
// cost mode, on roadmap and observation seed = trial; the time includes
// building the roadmap. One CSV row per run (--out).
// Run on purpose (bench/run_paper.sh), not in CI.
//
//   doors_bench [--trials N] [--doors 1,2,3,4,5] [--modes mptp,petlon] [--rooms 7]
//               [--seed S] [--time-limit S] [--out PATH] [--worlds-dir DIR] [--print-plans]
#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/statistics.h"
#include "corridor_variants.h"
#include "paper_bench.h"

using mptp::bench::roomWalls;
using mptp::bench::writeVariant;

int main(int argc, char** argv) {
  int trials = 25, seed = 1, visit = 7;
  bool print_plans = false;
  double time_limit = 300;
  std::vector<std::string> door_counts{"1", "2", "3", "4", "5"}, modes{"mptp", "petlon"};
  std::string out_path = "bench/out/doors.csv", worlds_dir = "bench/out/doors_worlds";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--trials") s = mptp::assign(args.integer(1), &trials);
    else if (a == "--doors") { s = mptp::assign(args.value(), &v); door_counts = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--rooms") s = mptp::assign(args.integer(1), &visit);
    else if (a == "--seed") s = mptp::assign(args.integer(0), &seed);
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else if (a == "--worlds-dir") s = mptp::assign(args.value(), &worlds_dir);
    else if (a == "--print-plans") print_plans = true;
    else s = mptp::Status::inputError("unknown option '" + a + "' (usage: doors_bench [--trials N] [--doors 1,..,5] "
                                      "[--modes mptp,petlon] [--rooms 7] [--seed S] [--time-limit S] [--out PATH] "
                                      "[--worlds-dir DIR] [--print-plans])");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  std::vector<std::string> rooms{"r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "r10"};
  if (visit > static_cast<int>(rooms.size())) {
    std::fprintf(stderr, "error: --rooms %d: the corridor world has 9 rooms besides r1\n", visit);
    return 3;
  }
  const std::string base = mptp::resolveResource("config/worlds/corridor.yaml");
  worlds_dir = std::filesystem::absolute(worlds_dir).string();
  std::ofstream csv = mptp::bench::openCsv(
      out_path, "doors_bench: visit " + std::to_string(visit) + " rooms from r1 in variants of " + base +
                    " with k automatic doors, optimal A*, time limit " + std::to_string(time_limit) +
                    " s; total_s includes building the roadmap");
  csv << "doors,trial,door_pairs,rooms,mode,seed,status,plan,total_s,roadmap_s,plan_s,cost,length_m,doors_opened,"
         "expanded,attachment_calls,world,"
      << mptp::bench::metaHeader() << "\n";
  std::printf("doors_bench: %s; %d trials per door count, %d rooms, time limit %.0f s\n",
              mptp::bench::machine().c_str(), trials, visit, time_limit);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::map<std::pair<int, std::string>, std::vector<double>> times;
  std::map<std::pair<int, std::string>, int> plans;
  for (const auto& k_s : door_counts) {
    const int k = std::atoi(k_s.c_str());
    if (k < 1 || k > static_cast<int>(roomWalls().size())) {
      std::fprintf(stderr, "error: --doors: %s is not in 1..8\n", k_s.c_str());
      return 3;
    }
    for (int t = 1; t <= trials; ++t) {
      std::vector<int> idx(roomWalls().size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
      std::shuffle(idx.begin(), idx.end(), rng);
      std::vector<int> walls(idx.begin(), idx.begin() + k);
      std::sort(walls.begin(), walls.end());
      std::vector<std::string> goal = rooms;
      std::shuffle(goal.begin(), goal.end(), rng);
      goal.resize(static_cast<std::size_t>(visit));
      std::sort(goal.begin(), goal.end(), [](const std::string& a, const std::string& b) {
        return std::stoi(a.substr(1)) < std::stoi(b.substr(1));
      });
      const std::string world = worlds_dir + "/doors_k" + std::to_string(k) + "_t" + std::to_string(t) + ".yaml";
      if (mptp::Status s = writeVariant(base, walls, world); !s) {
        std::fprintf(stderr, "error: %s\n", s.toString().c_str());
        return 3;
      }
      std::string pairs, goal_s;
      for (int i : walls) pairs += (pairs.empty() ? "" : " ") + roomWalls()[i].a + "-" + roomWalls()[i].b;
      for (const auto& g : goal) goal_s += (goal_s.empty() ? "" : " ") + g;
      for (const auto& mode : modes) {
        auto facade = mptp::bench::beliefPrmFacade("pddl/corridor/domain.pddl", world);
        mptp::task::PlanRequest req;
        req.goal_regions = goal;
        req.cost_mode = mode;
        req.seed = t;
        req.search.time_limit = time_limit;
        const auto run = mptp::bench::timedPlan(*facade, req);
        const auto& r = run.result;
        if (r.status == mptp::task::PlanStatus::kInputError) {
          std::fprintf(stderr, "error: %s: %s\n", world.c_str(), r.message.c_str());
          return 3;
        }
        int used = 0;
        for (const auto& st : r.steps) used += st.action == "goto_door" ? 1 : 0;  // doors opened (a room may then be left through it by goto_room)
        times[{k, mode}].push_back(run.total_s);
        plans[{k, mode}] += r.hasPlan() ? 1 : 0;
        csv << k << "," << t << "," << pairs << "," << goal_s << "," << mode << "," << t << ","
            << mptp::task::planStatusName(r.status) << "," << (r.hasPlan() ? 1 : 0) << "," << run.total_s << ","
            << run.roadmap_s << "," << run.total_s - run.roadmap_s << "," << (r.hasPlan() ? r.cost : NAN) << ","
            << (r.hasPlan() ? mptp::bench::planLength(r) : NAN) << "," << used << "," << r.stats.expanded << ","
            << r.stats.attachment_calls << "," << std::filesystem::path(world).filename().string() << ","
            << mptp::bench::metaColumns(run.roadmap, true) << "\n";
        csv.flush();
        std::printf("  doors=%d trial %d/%d %-6s {%s} [%s]: %s, %.3f s, %d door(s) opened\n", k, t, trials,
                    mode.c_str(), pairs.c_str(), goal_s.c_str(), mptp::task::planStatusName(r.status), run.total_s,
                    used);
        if (print_plans) {
          for (const auto& st : r.steps) std::printf("    %8.3f: %s ; cost %.3f\n", st.start, st.actionString().c_str(), st.cost);
        }
        std::fflush(stdout);
      }
    }
  }
  std::printf("%-5s %-6s | %5s %9s %9s | %5s\n", "doors", "mode", "runs", "mean [s]", "median", "plans");
  for (const auto& [key, v] : times) {
    double mean = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    std::printf("%-5d %-6s | %5zu %9.3f %9.3f | %5d\n", key.first, key.second.c_str(), v.size(), mean,
                mptp::median(v), plans[key]);
  }
  std::printf("CSV: %s\n", out_path.c_str());
  return 0;
}
