// PETLON as an algorithm (task/petlon_loop.h): plan with optimistic costs,
// motion-plan the plan, replan with the learned costs. On the same attachment
// and cost it must end at the semantic-attachment search's optimum.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_request.h"

using namespace mptp;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;

/// The office cost table, with lower bounds a quarter of the true costs: the
/// loop must learn most costs before its plan is costed for real.
class LooseBoundTable : public task::SemanticAttachment {
 public:
  explicit LooseBoundTable(std::unique_ptr<task::SemanticAttachment> table) : table_(std::move(table)) {}
  std::string name() const override { return "loose_bound_table"; }
  std::set<std::string> indirectFunctions() const override { return table_->indirectFunctions(); }
  std::set<std::string> triggerFunctions() const override { return table_->triggerFunctions(); }
  Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
  task::GeometricContext initialContext() const override { return table_->initialContext(); }
  Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& q, const task::GeometricContext& in) override {
    ++evaluations;
    auto a = table_->evaluate(q, in);
    if (a) {
      std::string key = "(" + q.action;
      for (const auto& arg : q.args) key += " " + arg;
      answered[key + ")"] = a->values.external;
    }
    return a;
  }
  task::AttachmentValues lowerBound(const task::AttachmentQuery& q) const override {
    task::AttachmentValues lb = table_->lowerBound(q);
    lb.external *= 0.25;
    lb.bound *= 0.25;
    return lb;
  }
  int evaluations = 0;
  std::map<std::string, double> answered;  ///< "(action args)" -> the table's cost

 private:
  std::unique_ptr<task::SemanticAttachment> table_;
};

struct LooseFacade {
  std::unique_ptr<task::PlanningFacade> facade;
  LooseBoundTable* attachment = nullptr;  // owned by the facade's cache
};

LooseFacade looseFacade() {
  LooseFacade out;
  task::PlanningSetup setup;
  setup.world_file = kRoot + "/config/worlds/office.yaml";
  setup.domain_file = kRoot + "/pddl/office/domain.pddl";
  setup.attachment = {"loose_bound_table", kRoot + "/pddl/office/tables/office.yaml", {}};
  LooseBoundTable** made = &out.attachment;
  setup.maker = [made](const task::AttachmentSpec& spec,
                       const std::string&) -> Result<std::unique_ptr<task::SemanticAttachment>> {
    auto table = task::makeAttachment("table", spec.config_file, {});
    if (!table) return table.status();
    auto a = std::make_unique<LooseBoundTable>(std::move(table).value());
    *made = a.get();
    return std::unique_ptr<task::SemanticAttachment>(std::move(a));
  };
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  out.facade = std::move(f).value();
  return out;
}

std::unique_ptr<task::PlanningFacade> beliefPrmFacade(const std::string& domain) {
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/" + domain + "/domain.pddl";
  setup.attachment = {"belief_prm", kRoot + "/config/belief_prm.yaml",
                      {"world_file=" + kRoot + "/config/worlds/" + domain + ".yaml"}};
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return std::move(f).value();
}

int moves(const task::PlanResult& r) {
  int n = 0;
  for (const auto& s : r.steps) n += s.attachment_called ? 1 : 0;
  return n;
}
}  // namespace

TEST(PetlonLoop, StrategyNamesParseAndUnknownOnesAreNamed) {
  EXPECT_EQ(*task::parsePlanStrategy("petlon_loop"), task::PlanStrategy::kPetlonLoop);
  EXPECT_EQ(*task::parsePlanStrategy("attachment_search"), task::PlanStrategy::kAttachmentSearch);
  EXPECT_STREQ(task::planStrategyName(task::PlanStrategy::kPetlonLoop), "petlon_loop");
  const auto bad = task::parsePlanStrategy("petlon");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("'petlon'"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("petlon_loop"), std::string::npos) << bad.status().message();
}

TEST(PetlonLoop, NeedsAnAttachment) {
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/office/domain.pddl";
  auto f = task::PlanningFacade::create(setup);
  ASSERT_TRUE(f.isOk());
  task::PlanRequest req;
  req.problem_text =
      "(define (problem p) (:domain office) (:objects r - robot s c1 - cubicle) (:init (at r s)) (:goal (at r s)))";
  req.strategy = task::PlanStrategy::kPetlonLoop;
  const task::PlanResult r = (*f)->plan(req);
  EXPECT_EQ(r.status, task::PlanStatus::kInputError);
  EXPECT_NE(r.message.find("petlon_loop needs an attachment"), std::string::npos) << r.message;
}

TEST(PetlonLoop, LearnsLooseOptimisticCostsUntilThePlanIsCostedByTheMotionPlanner) {
  LooseFacade loose = looseFacade();
  task::PlanRequest req;
  req.problem_path = kRoot + "/pddl/office/problems/office_c3_c4_c6_c9.pddl";
  const task::PlanResult search = loose.facade->plan(req);
  ASSERT_EQ(search.status, task::PlanStatus::kOptimal) << search.message;
  ASSERT_NE(loose.attachment, nullptr);
  loose.attachment->evaluations = 0;
  req.strategy = task::PlanStrategy::kPetlonLoop;
  const task::PlanResult loop = loose.facade->plan(req);
  ASSERT_EQ(loop.status, task::PlanStatus::kOptimal) << loop.message;
  EXPECT_NEAR(loop.cost, search.cost, 1e-9 * search.cost);
  // With bounds a quarter of the costs, one round cannot be enough: the first
  // plan's costs are optimistic, so it is motion-planned and the task replanned.
  EXPECT_GT(loop.stats.loop_iterations, 1);
  // Every round's plan is motion-planned; an action is motion-planned once
  // from each context (the table's contexts are its locations).
  EXPECT_GE(loop.stats.motion_queries, moves(loop));
  EXPECT_EQ(loop.stats.motion_queries, loose.attachment->evaluations);
  EXPECT_EQ(loop.stats.attachment_calls, loop.stats.motion_queries);
  // Every move of the returned plan carries the motion planner's cost, not
  // the optimistic quarter of it.
  for (const auto& s : loop.steps) {
    if (!s.attachment_called) continue;
    const auto it = loose.attachment->answered.find(s.actionString());
    ASSERT_NE(it, loose.attachment->answered.end()) << s.actionString() << " was never motion-planned";
    EXPECT_EQ(s.attachment_values.external, it->second) << s.actionString();
  }
  EXPECT_NE(loop.message.find("petlon_loop: optimal"), std::string::npos) << loop.message;
}

TEST(PetlonLoop, WithPetlonCostItsPlansCostTheSearchsOptimumOnOfficeAndWillow) {
  struct Case {
    std::string domain, problem;
  };
  for (const Case& c : {Case{"office", "office_c2"}, Case{"office", "office_c6"}, Case{"office", "office_c3_c4_c6_c9"},
                        Case{"willow", "willow_k2"}, Case{"willow", "willow_k3"}}) {
    auto facade = beliefPrmFacade(c.domain);
    task::PlanRequest req;
    req.problem_path = kRoot + "/pddl/" + c.domain + "/problems/" + c.problem + ".pddl";
    req.cost_mode = "petlon";
    req.feasibility = task::FeasibilityPolicy::kPrune;
    const task::PlanResult search = facade->plan(req);
    ASSERT_EQ(search.status, task::PlanStatus::kOptimal) << c.problem << ": " << search.message;
    req.strategy = task::PlanStrategy::kPetlonLoop;
    const task::PlanResult loop = facade->plan(req);
    ASSERT_TRUE(loop.hasPlan()) << c.problem << ": " << loop.message;
    EXPECT_NEAR(loop.cost, search.cost, 1e-6 * search.cost) << c.problem << "\n"
                                                            << task::formatPlan(search, 0.01) << "\n"
                                                            << task::formatPlan(loop, 0.01);
    EXPECT_GE(loop.stats.loop_iterations, 1) << c.problem;
    EXPECT_GE(loop.stats.motion_queries, moves(loop)) << c.problem;
    EXPECT_EQ(search.stats.loop_iterations, 0) << c.problem;
  }
}
