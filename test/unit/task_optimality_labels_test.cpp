// Honest optimality labels (issue 14 item 2). The default search rests on
// three approximations that are not exact argument: the attachment's lower
// bounds (the belief-PRM's trace floor at nominal poses, scaled by 0.25),
// transit pruning (moves compose), and state dominance with ε = 0.02. The
// default search is compared, on 50 small belief-PRM instances (office: one
// cubicle, 4 roadmap seeds; corridor: one or two rooms, 2 seeds; MPTP cost),
// with a reference that uses none of them: blind search (no lower bounds, no
// deferred calls), exact dominance (ε = 0) and no transit pruning. Where the
// default says "optimal", the reference must find the same cost.
//  - Transit pruning did not survive: with MPTP cost the module's answers are
//    not exact belief-space optima (bounded label search, ε-dominance), so a
//    direct move can cost far more than a detour (office seed 2, goal c3:
//    155.6 with pruning, 101.8 without). The belief-PRM now claims that
//    moves compose only for petlon and euclidean costs, where it is exact.
//  - The lower bounds are named in the status, and every answer of the search
//    is checked against its own bound; one below voids the claim.
//  - ε-dominance is named in the status.
//
// Tolerance: relative 1e-9. Both searches ask the same module, whose answers
// depend only on their queries, so an optimal plan of each is costed by the
// same answers; the tolerance covers only the order of floating-point sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_request.h"

using namespace mptp;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;

struct Instance {
  std::string world;
  int seed;
  std::vector<std::string> goals;
};

std::vector<Instance> instances() {
  std::vector<Instance> out;
  for (int seed : {1, 2, 3, 4})
    for (const char* c : {"c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"}) out.push_back({"office", seed, {c}});
  const std::vector<std::vector<std::string>> corridor = {{"r2"}, {"r3"}, {"r5"}, {"r7"}, {"r8"}, {"r2", "r3"}, {"r4", "r6"}};
  for (int seed : {1, 2})
    for (const auto& g : corridor) out.push_back({"corridor", seed, g});
  return out;
}

std::unique_ptr<task::PlanningFacade> facade(const std::string& world, int seed) {
  task::PlanningSetup setup;
  setup.world_file = kRoot + "/config/worlds/" + world + ".yaml";
  setup.domain_file = kRoot + "/pddl/" + world + "/domain.pddl";
  setup.attachment = {"belief_prm", kRoot + "/config/belief_prm.yaml",
                      {"world_file=" + setup.world_file, "cost_mode=mptp", "seed=" + std::to_string(seed),
                       "observation_seed=" + std::to_string(seed)}};
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return std::move(f).value();
}

std::string describe(const Instance& in) {
  std::string s = in.world + " seed " + std::to_string(in.seed) + " goals";
  for (const auto& g : in.goals) s += " " + g;
  return s;
}
}  // namespace

TEST(OptimalityLabels, TheDefaultSearchAgreesWithAnExactReferenceWhereItClaimsOptimal) {
  const auto all = instances();
  ASSERT_EQ(all.size(), 50u);
  int optimal = 0, agreed = 0, named_bounds = 0;
  std::unique_ptr<task::PlanningFacade> f;
  std::string current;
  for (const auto& in : all) {
    const std::string key = in.world + std::to_string(in.seed);
    if (key != current) {
      f = facade(in.world, in.seed);
      current = key;
    }
    task::PlanRequest req;
    req.goal_regions = in.goals;
    const task::PlanResult def = f->plan(req);
    task::PlanRequest exact = req;
    exact.search.heuristic = task::HeuristicKind::kBlind;
    exact.search.defer_attachment_calls = false;
    exact.search.dominance_epsilon = 0.0;
    exact.search.prune_transit = false;
    const task::PlanResult ref = f->plan(exact);
    const std::string what = describe(in) + ": default '" + def.message + "', reference '" + ref.message + "'";
    ASSERT_TRUE(def.status == task::PlanStatus::kOptimal || def.status == task::PlanStatus::kBestFound) << what;
    ASSERT_TRUE(ref.status == task::PlanStatus::kOptimal || ref.status == task::PlanStatus::kBestFound) << what;
    EXPECT_EQ(def.stats.lower_bound_violations, 0) << what;
    EXPECT_EQ(def.stats.transit_pruned, 0) << what;  // MPTP cost: moves do not compose
    // The reference never loses to the default: it prunes nothing the default keeps.
    EXPECT_LE(ref.cost, def.cost * (1 + 1e-9)) << what;
    if (def.status != task::PlanStatus::kOptimal) continue;
    ++optimal;
    if (std::fabs(def.cost - ref.cost) <= 1e-9 * std::max(1.0, ref.cost)) ++agreed;
    EXPECT_NEAR(def.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << what;
    // The status names what the claim rests on.
    EXPECT_NE(def.message.find("0.02 m^2 + rad^2 are merged"), std::string::npos) << what;
    if (def.message.find("trace floor at nominal poses") != std::string::npos) ++named_bounds;
  }
  // Office claims optimal (the corridor's goto_door could overlap itself:
  // best found there), so most instances test the claim.
  EXPECT_GE(optimal, 25);
  EXPECT_EQ(agreed, optimal);
  EXPECT_EQ(named_bounds, optimal);
  std::cout << "[ optimality labels ] " << optimal << " of " << all.size() << " instances claimed optimal; " << agreed
            << " agree with the exact reference\n";
}

TEST(OptimalityLabels, AnAnswerBelowItsLowerBoundVoidsTheClaim) {
  // A table whose lower bounds overstate one move: the search may then miss
  // the optimum, and must not call its plan optimal.
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/office/domain.pddl";
  setup.world_file = kRoot + "/config/worlds/office.yaml";
  setup.attachment = {"inflated_bound_table", kRoot + "/pddl/office/tables/office.yaml", {}};
  setup.maker = [](const task::AttachmentSpec& spec,
                   const std::string&) -> Result<std::unique_ptr<task::SemanticAttachment>> {
    class Inflated : public task::SemanticAttachment {
     public:
      explicit Inflated(std::unique_ptr<task::SemanticAttachment> t) : t_(std::move(t)) {}
      std::string name() const override { return "inflated_bound_table"; }
      std::set<std::string> indirectFunctions() const override { return t_->indirectFunctions(); }
      std::set<std::string> triggerFunctions() const override { return t_->triggerFunctions(); }
      Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
      task::GeometricContext initialContext() const override { return t_->initialContext(); }
      Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& q, const task::GeometricContext& in) override {
        return t_->evaluate(q, in);
      }
      task::AttachmentValues lowerBound(const task::AttachmentQuery& q) const override {
        task::AttachmentValues lb = t_->lowerBound(q);
        lb.external *= 10.0;
        return lb;
      }

     private:
      std::unique_ptr<task::SemanticAttachment> t_;
    };
    auto table = task::makeAttachment("table", spec.config_file, {});
    if (!table) return table.status();
    return std::unique_ptr<task::SemanticAttachment>(new Inflated(std::move(table).value()));
  };
  auto f = task::PlanningFacade::create(setup);
  ASSERT_TRUE(f.isOk()) << f.status().message();
  task::PlanRequest req;
  req.problem_path = kRoot + "/pddl/office/problems/office_c2.pddl";
  const task::PlanResult r = (*f)->plan(req);
  ASSERT_EQ(r.status, task::PlanStatus::kBestFound) << r.message;
  EXPECT_GT(r.stats.lower_bound_violations, 0);
  EXPECT_NE(r.message.find("below its lower bound"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("optimality is not claimed"), std::string::npos) << r.message;
}
