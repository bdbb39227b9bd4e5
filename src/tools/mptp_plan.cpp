// mptp_plan DOMAIN PROBLEM [--attachment NAME] [--attachment-config FILE]
//           [--set KEY=VALUE ...] [--seed N] [-n] [-t SECONDS] [--memory-limit MB]
//           [--json FILE] [--epsilon E] [--heuristic lmcut|hmax|blind] [--no-dominance]
//           [--dominance-epsilon E] [--no-transit-pruning] [--block X,Y,R ...]
//           [--greedy-stall N] [--threads N]
//
// Plans with the POPF-style temporal planner. Prints the plan in the common
// temporal format (as mptp_validate and VAL read it), then "; cost", then the
// search statistics. Exit codes: 0 plan found, 2 no plan (proven unsolvable, or
// no feasible plan on this roadmap), 3 input error, 4 time limit with no plan,
// 5 memory limit with no plan. The planner's notes come first as "; note: "
// lines, among them "PDDL warning: file:line:col: ..." where the domain or
// problem strays from the PDDL BNF but is read as VAL reads it (pddl/parser.h).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/common/resource_path.h"
#include "mptp/common/cli.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/plan_request.h"

namespace {

using mptp::task::PlanResult;

int usage() {
  std::cerr << "usage: mptp_plan DOMAIN PROBLEM [--attachment NAME] [--attachment-config FILE]\n"
               "                 [--set KEY=VALUE ...] [--seed N] [-n] [-t SECONDS] [--memory-limit MB]\n"
               "                 [--json FILE] [--epsilon E] [--heuristic lmcut|hmax|blind] [--no-dominance]\n"
               "                 [--dominance-epsilon E] [--no-transit-pruning] [--block X,Y,R ...]\n"
               "                 [--greedy-stall N] [--threads N]\n"
               "                 [--strategy attachment_search|petlon_loop]\n"
               "  --strategy petlon_loop plans as PETLON does: optimistic costs, motion-plan the plan, replan\n"
               "                with the learned costs until the plan's costs are all learned (needs --attachment)\n"
               "  --greedy-stall N  -n: the greedy phase gives up after N expansions without a lower h^FF\n"
               "                (default 30; 0 = never) and A* finds the first plan\n"
               "  --threads N   attachment calls evaluated at once, in-process (default 0: the number of cores;\n"
               "                1 = one at a time); the plan is the same for every N\n"
               "  --set feasibility=prune|check_final chooses the feasibility policy\n"
               "  --seed N sets the attachment's roadmap seed and observation seed (seed=N, observation_seed=N)\n"
               "  --block X,Y,R keeps every motion clear of the disc at (X, Y), radius R [m, map frame]\n"
               "                (roadmap edit blocked:X,Y,R in force from the start; repeatable)\n";
  return 3;
}

int inputError(const std::string& m) {
  std::cerr << "error: " << m << "\n";
  return 3;
}

/// Prints "warning: file:line:col: ..." to stderr wherever the domain or
/// problem strays from the PDDL BNF but is read leniently. Input errors are
/// left to the planning facade, which reports them as before.
mptp::Status readHeuristic(const std::string& v, mptp::task::HeuristicKind* out) {
  if (v == "lmcut") *out = mptp::task::HeuristicKind::kLmCut;
  else if (v == "hmax") *out = mptp::task::HeuristicKind::kHmax;
  else if (v == "blind") *out = mptp::task::HeuristicKind::kBlind;
  else return mptp::Status::inputError("--heuristic expects lmcut, hmax or blind, found '" + v + "'");
  return mptp::Status::ok();
}

std::string jsonEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    o += c;
  }
  return o;
}

void printStats(const PlanResult& r, std::ostream& os) {
  const auto& s = r.stats;
  os << std::fixed << std::setprecision(3);
  os << "; states expanded " << s.expanded << ", generated " << s.generated << ", duplicates " << s.duplicates
     << ", dominated " << s.dominated << ", infeasible pruned " << s.infeasible_pruned
     << ", transit moves pruned " << s.transit_pruned << "\n";
  os << "; attachment calls " << s.attachment_calls;
  if (s.attachment_calls_ahead > 0) os << " (" << s.attachment_calls_ahead << " made ahead in parallel batches)";
  os << " (" << s.attachment_seconds << " s), heuristic evaluations " << s.heuristic_evaluations << "\n";
  if (s.lower_bound_violations > 0)
    os << "; " << s.lower_bound_violations << " attachment answers fell below their lower bounds\n";
  if (s.greedy_stalled_after > 0)
    os << "; anytime: the greedy phase found no lower h^FF for " << s.greedy_stalled_after
       << " expansions and gave up; the admissible A* found the first plan\n";
  if (s.loop_iterations > 0)
    os << "; petlon_loop: " << s.loop_iterations << " task-planning rounds, " << s.motion_queries << " motion queries\n";
  os << "; first plan " << s.first_plan_seconds << " s, total time " << s.total_seconds << " s, peak memory "
     << std::setprecision(1) << s.peak_memory_mb << " MB\n";
}

void writeJson(const PlanResult& r, const std::string& path) {
  std::ofstream o(path);
  o << std::setprecision(10);
  o << "{\n  \"status\": \"" << mptp::task::planStatusName(r.status) << "\",\n";
  o << "  \"exit_code\": " << r.exitCode() << ",\n";
  o << "  \"message\": \"" << jsonEscape(r.message) << "\",\n";
  o << "  \"cost\": " << r.cost << ",\n  \"makespan\": " << r.makespan << ",\n  \"steps\": [";
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const auto& s = r.steps[i];
    o << (i ? "," : "") << "\n    {\"time\": " << s.start << ", \"action\": \"" << s.action << "\", \"arguments\": [";
    for (size_t k = 0; k < s.args.size(); ++k) o << (k ? ", " : "") << "\"" << s.args[k] << "\"";
    o << "], \"duration\": " << s.duration << ", \"cost\": " << s.cost << ", \"feasible\": " << (s.feasible ? "true" : "false");
    if (!s.feasible) o << ", \"infeasible_reason\": \"" << jsonEscape(s.infeasible_reason) << "\"";
    o << ", \"attachment_values\": {";
    size_t k = 0;
    if (s.attachment_called)
      for (const auto& [name, v] : s.attachment_values.byName()) o << (k++ ? ", " : "") << "\"" << name << "\": " << v;
    o << "}, \"motion_plan\": [";
    for (size_t w = 0; w < s.motion_plan.size(); ++w) {
      const auto& wp = s.motion_plan[w];
      o << (w ? ", " : "") << "{\"x\": " << wp.x << ", \"y\": " << wp.y << ", \"theta\": " << wp.theta
        << ", \"covariance\": [";
      for (int c = 0; c < 9; ++c) o << (c ? ", " : "") << wp.covariance[static_cast<size_t>(c)];
      o << "]}";
    }
    o << "]}";
  }
  const auto& st = r.stats;
  o << "\n  ],\n  \"improvements\": [";
  for (size_t i = 0; i < r.improvements.size(); ++i)
    o << (i ? ", " : "") << "{\"time\": " << r.improvements[i].first << ", \"cost\": " << r.improvements[i].second << "}";
  o << "],\n  \"statistics\": {\"expanded\": " << st.expanded << ", \"generated\": " << st.generated
    << ", \"duplicates\": " << st.duplicates << ", \"dominated\": " << st.dominated
    << ", \"infeasible_pruned\": " << st.infeasible_pruned << ", \"transit_pruned\": " << st.transit_pruned << ", \"attachment_calls\": " << st.attachment_calls
    << ", \"attachment_calls_ahead\": " << st.attachment_calls_ahead
    << ", \"attachment_seconds\": " << st.attachment_seconds << ", \"heuristic_evaluations\": "
    << st.heuristic_evaluations << ", \"first_plan_seconds\": " << st.first_plan_seconds
    << ", \"total_seconds\": " << st.total_seconds << ", \"peak_memory_mb\": " << st.peak_memory_mb
    << ", \"loop_iterations\": " << st.loop_iterations << ", \"motion_queries\": " << st.motion_queries << "}\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional, overrides;
  std::vector<mptp::task::RoadmapEdit> blocks;
  int seed = -1;
  std::string attachment_name, attachment_config, json_path;
  mptp::task::PlannerOptions options;
  mptp::task::PlanStrategy strategy = mptp::task::PlanStrategy::kAttachmentSearch;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--attachment") s = mptp::assign(args.value(), &attachment_name);
    else if (a == "--attachment-config") s = mptp::assign(args.value(), &attachment_config);
    else if (a == "--set") { s = mptp::assign(args.value(), &v); overrides.push_back(v); }
    else if (a == "--seed") s = mptp::assign(args.integer(0, "a non-negative integer"), &seed);
    else if (a == "-n") options.mode = mptp::task::SearchMode::kAnytime;
    else if (a == "-t")
      s = mptp::assign(args.number(0.0, false, "a positive number of seconds"), &options.time_limit);
    else if (a == "--memory-limit")
      s = mptp::assign(args.number(0.0, false, "a positive number of MB"), &options.memory_limit_mb);
    else if (a == "--json") s = mptp::assign(args.value(), &json_path);
    else if (a == "--epsilon") s = mptp::assign(args.number(0.0, false, "a positive number"), &options.epsilon);
    else if (a == "--heuristic") {
      s = mptp::assign(args.value(), &v);
      if (s) s = readHeuristic(v, &options.heuristic);
    } else if (a == "--dominance-epsilon")
      s = mptp::assign(args.number(0.0, true, "a number >= 0"), &options.dominance_epsilon);
    else if (a == "--greedy-stall") {
      int n = 0;
      s = mptp::assign(args.integer(0), &n);
      options.greedy_stall_expansions = n;
    } else if (a == "--threads") {
      s = mptp::assign(args.integer(0, "a non-negative integer (0: the number of cores)"), &options.threads);
    }
    else if (a == "--block") {
      s = mptp::assign(args.value(), &v);
      if (s) {
        auto d = mptp::task::parseBlockedEdit(mptp::task::kBlockedEditPrefix + v);
        if (!d) return inputError("--block " + v + ": " + d.status().message());
        blocks.push_back(mptp::task::RoadmapEdit::blocked(*d));
      }
    } else if (a == "--strategy") {
      s = mptp::assign(args.value(), &v);
      if (s) {
        auto st = mptp::task::parsePlanStrategy(v);
        if (!st) return inputError("--strategy: " + st.status().message());
        strategy = *st;
      }
    } else if (a == "--no-transit-pruning") options.prune_transit = false;
    else if (a == "--no-dominance") options.dominance = false;
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else if (!a.empty() && a[0] == '-') { std::cerr << "error: unknown option '" << a << "'\n"; return usage(); }
    else positional.push_back(a);
    if (!s) return inputError(s.message());
  }
  if (positional.size() != 2) return usage();
  if (attachment_name.empty() && (!attachment_config.empty() || !overrides.empty()))
    return inputError("--attachment-config, --set and --seed need --attachment NAME");
  if (attachment_name.empty() && !blocks.empty())
    return inputError("--block needs --attachment NAME (a motion module that plans around it)");

  mptp::task::PlanningSetup setup;
  setup.attachment = {attachment_name, attachment_config, overrides};
  auto facade = mptp::task::PlanningFacade::create(setup);
  if (!facade) return inputError(facade.status().message());
  if (attachment_name == "belief_prm" && (*facade)->worldFile().empty()) {
    // Convenience: the world of a shipped domain (office, corridor, willow),
    // unless the configuration or --set names one.
    auto domain = mptp::pddl::loadDomain(positional[0]);
    if (!domain) return inputError(domain.status().message());
    const std::string guess = mptp::resolveResource("config/worlds/" + domain->name + ".yaml");
    if (std::ifstream(guess).good()) {
      setup.attachment.overrides.push_back("world_file=" + guess);
      std::cout << "; world_file: " << guess << " (the domain's world; --set world_file=... to change)\n";
      facade = mptp::task::PlanningFacade::create(setup);
      if (!facade) return inputError(facade.status().message());
    }
  }
  mptp::task::PlanRequest request;
  request.domain_path = positional[0];
  request.problem_path = positional[1];
  request.seed = seed;
  request.roadmap_edits = blocks;
  request.strategy = strategy;
  const double eps = options.epsilon;
  if (options.mode == mptp::task::SearchMode::kAnytime) {
    options.on_plan = [eps](const PlanResult& r) {
      std::cout << "; plan found after " << std::fixed << std::setprecision(3) << r.stats.total_seconds
                << " s, cost " << r.cost << "\n"
                << mptp::task::formatPlan(r, eps) << std::flush;
    };
  }
  request.search = options;
  const PlanResult result = (*facade)->plan(request);
  if (result.ground_counts.empty()) return inputError(result.message);  // refused before the search
  std::cout << "; " << result.ground_counts << "\n";
  for (const auto& n : result.notes) std::cout << "; note: " << n << "\n";
  std::cout << "; status: " << mptp::task::planStatusName(result.status) << " — " << result.message << "\n";
  if (result.hasPlan() || result.status == mptp::task::PlanStatus::kNoFeasiblePlan) {
    if (!result.hasPlan()) std::cout << "; the rejected plan:\n";
    std::cout << mptp::task::formatPlan(result, eps);
    double length = 0;
    bool has_length = false;
    for (const auto& s : result.steps) {
      if (s.attachment_called && s.attachment_values.length) {
        length += *s.attachment_values.length;
        has_length = true;
      }
    }
    std::cout << std::fixed << std::setprecision(3) << "; cost " << result.cost << "\n";
    if (has_length) std::cout << "; path length " << std::setprecision(2) << length << " m\n";
    std::cout << "; makespan " << std::setprecision(3) << result.makespan << "\n";
  }
  printStats(result, std::cout);
  if (!json_path.empty()) writeJson(result, json_path);
  return result.exitCode();
}
