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

#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/task/plan_request.h"

namespace {

namespace ex = mptp::execution;

std::string src(const std::string& rel) {
  return mptp::resolveResource(rel);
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
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--plan") s = mptp::assign(args.value(), &plan_json);
    else if (a == "--world") s = mptp::assign(args.value(), &world_path);
    else if (a == "--plan-mode") s = mptp::assign(args.value(), &plan_mode);
    else if (a == "--mode") s = mptp::assign(args.value(), &mode);
    else if (a == "--set") { s = mptp::assign(args.value(), &v); sets.push_back(v); }
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else if (!a.empty() && a[0] == '-') { std::cerr << "error: unknown option '" << a << "'\n"; return usage(); }
    else positional.push_back(a);
    if (!s) return fail(s);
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
    mptp::task::PlanningSetup setup;
    setup.attachment = {"belief_prm", src("config/belief_prm.yaml"), sets};
    setup.attachment.overrides.push_back("world_file=" + world_path);
    auto facade = mptp::task::PlanningFacade::create(setup);
    if (!facade) return fail(facade.status());
    mptp::task::PlanRequest req;
    req.domain_path = positional[0];
    req.problem_path = positional[1];
    req.cost_mode = plan_mode;
    const auto r = (*facade)->plan(req);
    if (r.status == mptp::task::PlanStatus::kInputError) return fail(mptp::Status::inputError(r.message));
    if (!r.hasPlan()) return fail(mptp::Status(mptp::StatusCode::kUnsolvable, r.message));
    plan = ex::planFileFromResult(r);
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
