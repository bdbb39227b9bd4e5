// The paper's office "Validation" (§V-C): collecting from c3, c4, c6 and c9,
// the Euclidean-cost plan and the sigma-Euclidean-cost plan visit the cubicles
// in different orders, and the Euclidean plan, re-costed under the
// sigma-Euclidean cost (its legs replayed through the belief-PRM), costs more
// than the sigma-Euclidean plan (the paper: 298.84 against 90.89, ~3x).
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/temporal_planner.h"

namespace {

using namespace mptp;

std::string src(const std::string& rel) { return std::string(MPTP_SOURCE_DIR) + "/" + rel; }

struct Planned {
  std::unique_ptr<task::SemanticAttachment> attachment;
  task::PlanResult result;
};

/// Plans office `problem` with the belief_prm attachment: the shipped
/// configuration plus `overrides`.
Planned plan(const std::string& problem, const std::vector<std::string>& overrides, bool prune_transit = true) {
  Planned p;
  auto domain = pddl::loadDomain(src("pddl/office/domain.pddl"));
  EXPECT_TRUE(domain) << domain.status().toString();
  auto prob = pddl::loadProblem(src("pddl/office/problems/" + problem + ".pddl"), *domain);
  EXPECT_TRUE(prob) << prob.status().toString();
  std::vector<std::string> sets{"world_file=config/worlds/office.yaml"};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  auto att = task::makeAttachment("belief_prm", src("config/belief_prm.yaml"), sets);
  EXPECT_TRUE(att) << att.status().toString();
  p.attachment = std::move(att).value();
  pddl::GroundingOptions g;
  g.indirect_functions = p.attachment->indirectFunctions();
  g.trigger_functions = p.attachment->triggerFunctions();
  auto t = pddl::ground(*domain, *prob, g);
  EXPECT_TRUE(t) << t.status().toString();
  task::PlannerOptions o;
  o.initial_context = p.attachment->initialContext();
  o.prune_transit = prune_transit;
  task::TemporalPlanner planner(*t, p.attachment.get(), o);
  p.result = planner.solve();
  return p;
}

std::vector<std::string> order(const task::PlanResult& r) {
  std::vector<std::string> out;
  for (const auto& s : r.steps)
    if (execution::isNavigationAction(s.action)) out.push_back(execution::navigationTarget(s.action, s.args));
  return out;
}

std::vector<execution::PlanLeg> steps(const task::PlanResult& r) {
  std::vector<execution::PlanLeg> out;
  for (const auto& s : r.steps) {
    execution::PlanLeg l;
    l.action = s.action;
    l.args = s.args;
    l.target = execution::navigationTarget(s.action, s.args);
    l.cost = s.cost;
    out.push_back(l);
  }
  return out;
}

/// The plan's cost under `module`'s legs in `mode` plus its non-navigation costs.
double recost(motion::BeliefPrm& module, const task::PlanResult& r, motion::CostMode mode) {
  const auto legs = steps(r);
  auto answers = execution::replayPlan(module, legs, mode);
  EXPECT_TRUE(answers) << answers.status().toString();
  double total = 0;
  for (const auto& l : legs)
    if (!execution::isNavigationAction(l.action)) total += l.cost;
  for (const auto& a : *answers) {
    EXPECT_TRUE(a.found) << a.query.target;
    total += a.cost;
  }
  return total;
}

std::string join(const std::vector<std::string>& v) {
  std::string s = "s";
  for (const auto& x : v) s += " -> " + x;
  return s;
}

TEST(MotionValidation, TheEuclideanPlanRecostedIsNoCheaperThanTheSigmaEuclideanOptimum) {
  Planned euc = plan("office_c3_c4_c6_c9", {"cost_mode=euclidean", "search=greedy"});
  ASSERT_TRUE(euc.result.hasPlan()) << euc.result.message;
  // Both modes plan optimally on the shipped roadmap (d = 1.5) with the
  // paper's greedy belief search (Algorithm 2), without a time limit.
  Planned sig = plan("office_c3_c4_c6_c9", {"cost_mode=sigma_euclidean", "search=greedy"});
  ASSERT_TRUE(sig.result.hasPlan()) << sig.result.message;
  const auto eo = order(euc.result), so = order(sig.result);
  std::cout << "[ validation ] Euclidean plan:       " << join(eo) << "  (cost " << euc.result.cost << ")\n";
  std::cout << "[ validation ] sigma-Euclidean plan: " << join(so) << "  (cost " << sig.result.cost << ", "
            << task::planStatusName(sig.result.status) << ")\n";
  // Whether the two orders differ is the paper's claim (validation, Fig. 4),
  // measured by the validation bench; what must hold is that the sigma-
  // Euclidean optimum is no costlier under its own cost than the Euclidean plan.
  auto* module = dynamic_cast<motion::BeliefPrmAttachment*>(sig.attachment.get());
  ASSERT_NE(module, nullptr);
  // Replaying the sigma-Euclidean plan reproduces its cost (same queries as the planner's).
  const double sig_replayed = recost(module->module(), sig.result, motion::CostMode::kSigmaEuclidean);
  EXPECT_NEAR(sig_replayed, sig.result.cost, 1e-6 * std::max(1.0, sig.result.cost));
  const double euc_recost = recost(module->module(), euc.result, motion::CostMode::kSigmaEuclidean);
  std::cout << "[ validation ] Euclidean plan re-costed under sigma-Euclidean: " << euc_recost
            << "  vs sigma-Euclidean plan " << sig.result.cost << "  ratio " << euc_recost / sig.result.cost
            << "  (paper: 298.84 / 90.89 = 3.29)\n";
  EXPECT_EQ(sig.result.status, task::PlanStatus::kOptimal);
  EXPECT_GE(euc_recost, sig.result.cost - 1e-6 * std::max(1.0, sig.result.cost));
  if (eo == so) {
    EXPECT_NEAR(euc_recost, sig.result.cost, 1e-6 * std::max(1.0, sig.result.cost));
  }
}

}  // namespace


// With PETLON cost the belief-PRM's move costs compose (shortest roadmap
// paths), so the planner skips moves into cubicles without a document, and
// the optimum is the same as when every move is searched. With MPTP cost they
// do not (task_optimality_labels_test measures a direct move 53% costlier than
// a detour), and nothing is skipped.
TEST(MotionValidation, TransitPruningKeepsTheOptimumWhereMovesCompose) {
  const Planned w = plan("office_c2", {"cost_mode=petlon"}, true);
  const Planned wo = plan("office_c2", {"cost_mode=petlon"}, false);
  const task::PlanResult& with = w.result;
  const task::PlanResult& without = wo.result;
  EXPECT_TRUE(w.attachment->movesCompose());
  const Planned m = plan("office_c2", {"cost_mode=mptp"}, true);
  EXPECT_FALSE(m.attachment->movesCompose());
  EXPECT_EQ(m.result.stats.transit_pruned, 0);
  ASSERT_EQ(with.status, task::PlanStatus::kOptimal) << with.message;
  ASSERT_EQ(without.status, task::PlanStatus::kOptimal) << without.message;
  EXPECT_GT(with.stats.transit_pruned, 0);
  EXPECT_EQ(without.stats.transit_pruned, 0);
  EXPECT_NEAR(with.cost, without.cost, 1e-9 * without.cost);
  EXPECT_EQ(order(with), order(without));
  EXPECT_LT(with.stats.attachment_calls, without.stats.attachment_calls);
}
