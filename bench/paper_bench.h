// Shared parts of the paper's experiment benches (bench/run_paper.sh): a
// planning facade on a domain and world with the belief-space PRM, one timed
// plan call that builds its own roadmap, and the columns every CSV row of the
// evaluation carries (seed, roadmap nodes and edges, the belief search, whether
// the time includes building the roadmap), after a first line naming the
// machine.
#ifndef MPTP_BENCH_PAPER_BENCH_H
#define MPTP_BENCH_PAPER_BENCH_H

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/resource_path.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/motion/cost.h"
#include "mptp/task/plan_request.h"

namespace mptp {
namespace bench {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// @brief A facade on `domain` (relative to the package) with the belief_prm
///        attachment on `world` (absolute, or relative to the package), and
///        `overrides` of config/belief_prm.yaml. Exits 3 on an input error.
inline std::unique_ptr<task::PlanningFacade> beliefPrmFacade(const std::string& domain, const std::string& world,
                                                             std::vector<std::string> overrides = {}) {
  const std::string root = packageDirectory();
  task::PlanningSetup setup;
  setup.domain_file = resolveResource(domain);
  const std::string w = resolveResource(world);
  setup.world_file = w;
  overrides.insert(overrides.begin(), "world_file=" + w);
  setup.attachment = {"belief_prm", root + "/config/belief_prm.yaml", overrides};
  auto f = task::PlanningFacade::create(setup);
  if (!f) {
    std::cerr << "error: " << f.status().toString() << "\n";
    std::exit(3);
  }
  return std::move(f).value();
}

/// @brief What a CSV row records of the roadmap a run planned on.
struct RoadmapInfo {
  long nodes = 0, edges = 0;
  std::string search = "-";  ///< the belief search (greedy, algorithm2, best_first)
};

inline RoadmapInfo roadmapInfo(task::SemanticAttachment* attachment) {
  RoadmapInfo info;
  if (auto* bp = dynamic_cast<motion::BeliefPrmAttachment*>(attachment)) {
    const auto& m = bp->module();
    info.nodes = static_cast<long>(m.roadmap().nodes().size());
    info.edges = static_cast<long>(m.roadmap().edgeCount());
    info.search = motion::searchAlgorithmName(m.options().search);
  }
  return info;
}

/// @brief One plan call on a fresh attachment: the roadmap for (mode, seed,
///        density) is built inside the timed call, as a user's first request
///        builds it.
struct TimedRun {
  task::PlanResult result;
  double roadmap_s = 0;  ///< building the roadmap (part of total_s)
  double total_s = 0;    ///< roadmap + planning
  RoadmapInfo roadmap;
};

inline TimedRun timedPlan(task::PlanningFacade& facade, task::PlanRequest request) {
  TimedRun run;
  const auto t0 = Clock::now();
  auto made = facade.attachment(request.cost_mode, request.seed, request.density);
  run.roadmap_s = secondsSince(t0);
  if (!made) {
    run.result.status = task::PlanStatus::kInputError;
    run.result.message = made.status().toString();
    run.total_s = run.roadmap_s;
    return run;
  }
  run.roadmap = roadmapInfo(*made);
  if (request.search.time_limit > 0) {
    request.search.time_limit = std::max(1e-3, request.search.time_limit - run.roadmap_s);
  }
  run.result = facade.plan(request);
  run.total_s = secondsSince(t0);
  return run;
}

/// @brief The length [m] of the plan's motion: the sum of the lengths the
///        attachment reported for its steps (as mptp_plan prints it).
inline double planLength(const task::PlanResult& result) {
  double length = 0;
  for (const auto& s : result.steps) {
    if (s.attachment_called && s.attachment_values.length) length += *s.attachment_values.length;
  }
  return length;
}

/// @brief Opens `path` (making its folder) and writes the machine line.
inline std::ofstream openCsv(const std::string& path, const std::string& what) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream csv(path);
  if (!csv) {
    std::cerr << "error: cannot write " << path << "\n";
    std::exit(3);
  }
  csv << "# " << what << "; machine: " << machine() << "\n";
  return csv;
}

/// @brief The columns every evaluation row ends with.
inline const char* metaHeader() { return "nodes,edges,belief_search,roadmap_in_time"; }
inline std::string metaColumns(const RoadmapInfo& r, bool roadmap_in_time) {
  return std::to_string(r.nodes) + "," + std::to_string(r.edges) + "," + r.search + "," +
         (roadmap_in_time ? "1" : "0");
}

}  // namespace bench
}  // namespace mptp

#endif  // MPTP_BENCH_PAPER_BENCH_H
