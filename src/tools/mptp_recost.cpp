// mptp_recost (--plan FILE.json | DOMAIN PROBLEM) --world W [--plan-mode MODE] [--mode MODE]
//             [--set KEY=VALUE ...]
//
// Re-costs a task plan under another cost mode, as the paper's office
// "Validation" does (§V-C: the Euclidean-cost plan is given to the motion
// planner to compute its cost due to uncertainty; 298.84 against the
// sigma-Euclidean plan's 90.89). The plan's navigation steps (goto_region,
// goto_lift, goto_room, goto_door, goto_room_via_door) are replayed leg by leg
// through the belief-PRM from the world's start belief, each leg from the
// previous leg's successor context, once under --plan-mode (default
// euclidean, the mode the plan was made with) and once under --mode (default
// sigma_euclidean). Non-navigation steps keep their plan cost (e.g.
// collect_document: 4). With DOMAIN PROBLEM the plan is first computed by the
// temporal planner with the belief_prm attachment under --plan-mode.
// Prints per-leg and total costs under both modes.
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/temporal_planner.h"

namespace {

namespace ex = mptp::execution;

std::string src(const std::string& rel) {
  if (rel.empty() || rel.front() == '/') return rel;
  return std::string(MPTP_SOURCE_DIR) + "/" + rel;
}

int usage() {
  std::cerr << "usage: mptp_recost (--plan FILE.json | DOMAIN PROBLEM) --world W [--plan-mode MODE] [--mode MODE]\n"
               "                   [--set KEY=VALUE ...]\n";
  return 3;
}

int fail(const mptp::Status& s) {
  std::cerr << "error: " << s.toString() << "\n";
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  std::string plan_json, world_path, plan_mode = "euclidean", mode = "sigma_euclidean";
  std::vector<std::string> positional, sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (a == "--plan") plan_json = next();
    else if (a == "--world") world_path = next();
    else if (a == "--plan-mode") plan_mode = next();
    else if (a == "--mode") mode = next();
    else if (a == "--set") sets.push_back(next());
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else if (!a.empty() && a[0] == '-') { std::cerr << "error: unknown option '" << a << "'\n"; return usage(); }
    else positional.push_back(a);
  }
  if (world_path.empty() || (plan_json.empty() == (positional.size() != 2))) return usage();
  auto pm = mptp::motion::parseCostMode(plan_mode);
  if (!pm) return fail(pm.status());
  auto tm = mptp::motion::parseCostMode(mode);
  if (!tm) return fail(tm.status());

  ex::PlanFile plan;
  if (!plan_json.empty()) {
    auto pf = ex::loadPlanJson(plan_json);
    if (!pf) return fail(pf.status());
    plan = *pf;
  } else {
    auto domain = mptp::pddl::loadDomain(positional[0]);
    if (!domain) return fail(domain.status());
    auto problem = mptp::pddl::loadProblem(positional[1], *domain);
    if (!problem) return fail(problem.status());
    std::vector<std::string> ov = sets;
    ov.push_back("world_file=" + world_path);
    ov.push_back("cost_mode=" + plan_mode);
    auto att = mptp::task::makeAttachment("belief_prm", src("config/belief_prm.yaml"), ov);
    if (!att) return fail(att.status());
    mptp::pddl::GroundingOptions g;
    g.indirect_functions = (*att)->indirectFunctions();
    g.trigger_functions = (*att)->triggerFunctions();
    auto task = mptp::pddl::ground(*domain, *problem, g);
    if (!task) return fail(task.status());
    mptp::task::PlannerOptions po;
    po.initial_context = (*att)->initialContext();
    mptp::task::TemporalPlanner planner(*task, att->get(), po);
    const auto r = planner.solve();
    if (!r.hasPlan()) return fail(mptp::Status(mptp::StatusCode::kUnsolvable, r.message));
    plan.status = mptp::task::planStatusName(r.status);
    plan.cost = r.cost;
    for (const auto& s : r.steps) {
      ex::PlanLeg l;
      l.action = s.action;
      l.args = s.args;
      l.target = ex::navigationTarget(s.action, s.args);
      l.cost = s.cost;
      plan.steps.push_back(l);
    }
  }

  std::map<std::string, std::string> overrides;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq != std::string::npos) overrides[s.substr(0, eq)] = s.substr(eq + 1);
  }
  auto prm = mptp::motion::BeliefPrm::create(src(world_path), src("config/belief.yaml"), src("config/belief_prm.yaml"),
                                             overrides);
  if (!prm) return fail(prm.status());
  auto under_plan = ex::replayPlan(**prm, plan.steps, *pm);
  if (!under_plan) return fail(under_plan.status());
  auto under_target = ex::replayPlan(**prm, plan.steps, *tm);
  if (!under_target) return fail(under_target.status());

  std::cout << std::fixed << std::setprecision(2);
  std::cout << "; plan (" << plan.steps.size() << " steps, plan cost " << plan.cost << ") re-costed: " << plan_mode
            << " -> " << mode << "\n";
  std::cout << std::left << std::setw(36) << "step" << std::right << std::setw(14) << plan_mode << std::setw(18) << mode
            << std::setw(11) << "length" << std::setw(11) << "sum tr" << std::setw(11) << "goal tr" << "  feasible\n";
  double total_plan = 0, total_target = 0, other = 0;
  size_t k = 0;
  for (const auto& s : plan.steps) {
    std::string name = "(" + s.action;
    for (const auto& a : s.args) name += " " + a;
    name += ")";
    if (!ex::isNavigationAction(s.action)) {
      other += s.cost;
      std::cout << std::left << std::setw(36) << name << std::right << std::setw(14) << s.cost << std::setw(18) << s.cost
                << "\n";
      continue;
    }
    const auto& a = (*under_plan)[k];
    const auto& b = (*under_target)[k];
    ++k;
    total_plan += a.cost;
    total_target += b.cost;
    std::cout << std::left << std::setw(36) << name << std::right << std::setw(14) << a.cost << std::setw(18) << b.cost
              << std::setw(11) << b.path_length << std::setw(11) << b.sum_trace << std::setw(11) << b.goal_trace
              << "  " << (b.found && b.feasible ? "yes" : "no: " + b.reason) << "\n";
  }
  std::cout << std::left << std::setw(36) << "total" << std::right << std::setw(14) << total_plan + other
            << std::setw(18) << total_target + other << "\n";
  std::cout << "; total under " << plan_mode << ": " << total_plan + other << "  under " << mode << ": "
            << total_target + other << "  (navigation " << total_plan << " / " << total_target << ", other steps "
            << other << ")\n";
  return 0;
}
