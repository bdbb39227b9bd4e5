// The core planning facade (task/plan_request.h): the one request sequence
// that the plan service, the tools and the benches share.
#include <gtest/gtest.h>

#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_request.h"

using namespace mptp;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;

std::unique_ptr<task::PlanningFacade> tableFacade() {
  task::PlanningSetup setup;
  setup.world_file = kRoot + "/config/worlds/office.yaml";
  setup.domain_file = kRoot + "/pddl/office/domain.pddl";
  setup.attachment = {"table", kRoot + "/pddl/office/tables/office.yaml", {}};
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return std::move(f).value();
}

std::unique_ptr<task::PlanningFacade> beliefPrmFacade() {
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/office/domain.pddl";
  setup.attachment = {"belief_prm", kRoot + "/config/belief_prm.yaml",
                      {"world_file=" + kRoot + "/config/worlds/office.yaml"}};
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return std::move(f).value();
}

task::Waypoint startBelief(double x, double y, double sigma) {
  task::Waypoint w;
  w.x = x;
  w.y = y;
  w.covariance = {sigma * sigma, 0, 0, 0, sigma * sigma, 0, 0, 0, 0.01};
  return w;
}
}  // namespace

TEST(FactAtom, ParsesGroundAtomsAndSaysWhatIsWrong) {
  auto f = task::parseFactAtom(" (collected c3) ");
  ASSERT_TRUE(f.isOk()) << f.status().message();
  EXPECT_EQ(f->predicate, "collected");
  EXPECT_EQ(f->args, std::vector<std::string>{"c3"});
  EXPECT_EQ(f->toString(), "(collected c3)");
  for (const std::string bad : {"collected c3", "()", "(collected ?c)", "(a (b))", ""}) {
    auto b = task::parseFactAtom(bad);
    ASSERT_FALSE(b.isOk()) << bad;
    EXPECT_EQ(b.status().code(), StatusCode::kInputError);
    EXPECT_NE(b.status().message().find("'" + bad + "'"), std::string::npos) << b.status().message();
  }
}

TEST(RoadmapEdit, DoorsAndDiscsRoundTrip) {
  auto d = task::parseRoadmapEdit("a2");
  ASSERT_TRUE(d.isOk());
  EXPECT_EQ(d->kind, task::RoadmapEdit::Kind::kOpenDoor);
  EXPECT_EQ(d->toString(), "a2");
  auto b = task::parseRoadmapEdit("blocked:1.5,4.9,0.35");
  ASSERT_TRUE(b.isOk()) << b.status().message();
  EXPECT_EQ(b->kind, task::RoadmapEdit::Kind::kBlockedDisc);
  EXPECT_DOUBLE_EQ(b->disc.radius, 0.35);
  EXPECT_EQ(b->toString(), "blocked:1.5,4.9,0.35");
  EXPECT_EQ(*task::parseRoadmapEdit(b->toString()), *b);
  EXPECT_FALSE(task::parseRoadmapEdit("").isOk());
  EXPECT_FALSE(task::parseRoadmapEdit("blocked:1,2").isOk());
  EXPECT_FALSE(task::parseRoadmapEdit("blocked:1,2,-1").isOk());
}

TEST(PlanningFacade, PlansTheSamePlanAsTheSequenceItReplaces) {
  // The sequence the facade took over: load, ground, initial context, solve.
  auto domain = pddl::loadDomain(kRoot + "/pddl/office/domain.pddl");
  ASSERT_TRUE(domain.isOk());
  auto problem = pddl::loadProblem(kRoot + "/pddl/office/problems/office_c3_c4_c6_c9.pddl", *domain);
  ASSERT_TRUE(problem.isOk());
  auto table = task::makeAttachment("table", kRoot + "/pddl/office/tables/office.yaml", {});
  ASSERT_TRUE(table.isOk());
  pddl::GroundingOptions g;
  g.indirect_functions = (*table)->indirectFunctions();
  g.trigger_functions = (*table)->triggerFunctions();
  auto gt = pddl::ground(*domain, *problem, g);
  ASSERT_TRUE(gt.isOk());
  task::PlannerOptions po;
  po.initial_context = (*table)->initialContext();
  const task::PlanResult direct = task::TemporalPlanner(*gt, table->get(), po).solve();
  ASSERT_TRUE(direct.hasPlan());

  auto facade = tableFacade();
  task::PlanRequest req;
  req.problem_path = kRoot + "/pddl/office/problems/office_c3_c4_c6_c9.pddl";
  const task::PlanResult via = facade->plan(req);
  ASSERT_TRUE(via.hasPlan()) << via.message;
  EXPECT_EQ(via.status, direct.status);
  EXPECT_DOUBLE_EQ(via.cost, direct.cost);
  EXPECT_EQ(task::formatPlan(via, 0.01), task::formatPlan(direct, 0.01));
  EXPECT_EQ(via.ground_counts, pddl::describeCounts(*gt));
}

TEST(PlanningFacade, AStartBeliefBetweenRegionsStandsInTheNearestRegionNotStillToBeAchieved) {
  auto facade = tableFacade();
  task::PlanRequest req;
  req.goal_regions = {"c7"};
  req.start_belief = startBelief(17.0, 8.0, 0.1);  // open floor, 2.9 m north of c7, 3.2 m from c8
  task::PlanResult r = facade->plan(req);
  ASSERT_TRUE(r.hasPlan()) << r.message;
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("'c8'"), std::string::npos) << r.notes[0];
  EXPECT_EQ(r.steps.front().args[1], "c8") << r.steps.front().actionString();

  auto done = task::parseFactAtom("(collected c7)");
  ASSERT_TRUE(done.isOk());
  req.achieved = {*done};
  r = facade->plan(req);
  ASSERT_TRUE(r.hasPlan()) << r.message;
  EXPECT_NE(r.notes[0].find("'c7'"), std::string::npos) << r.notes[0];
}

TEST(PlanningFacade, AMeanInAWallIsMovedWithin3SigmaOrRefused) {
  auto facade = tableFacade();
  task::PlanRequest req;
  req.goal_regions = {"c6"};
  req.start_belief = startBelief(16.0, 22.0, 0.22);  // in the 0.15 m wall x = 16 between c2 and c3
  task::PlanResult r = facade->plan(req);
  ASSERT_TRUE(r.hasPlan()) << r.message;
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("not in free space"), std::string::npos) << r.notes[0];

  req.start_belief = startBelief(16.0, 22.0, 0.01);
  r = facade->plan(req);
  EXPECT_EQ(r.status, task::PlanStatus::kInputError);
  EXPECT_NE(r.message.find("no free pose lies within 3 sigma"), std::string::npos) << r.message;
}

TEST(PlanningFacade, BadRequestsAreRefusedAndTheNextOneIsServed) {
  auto facade = tableFacade();
  std::vector<std::pair<task::PlanRequest, std::string>> bad(8);
  bad[0].first.goal_regions = {"c42"};
  bad[0].second = "c42";
  bad[1].first.goal_regions = {"c2"};
  bad[1].first.roadmap_edits = {task::RoadmapEdit::openDoor("no_such_door")};
  bad[1].second = "'no_such_door' is neither a blocked area";
  bad[2].first.problem_path = "/nonexistent/problem.pddl";
  bad[2].second = "/nonexistent/problem.pddl";
  bad[3].first.goal_regions = {"c2"};
  bad[3].first.search.time_limit = -1;
  bad[3].second = "time_limit";
  bad[4].second = "no problem";
  // Covariances that are no covariance: a negative variance, an asymmetric
  // matrix, a correlation above 1 (not positive semi-definite).
  bad[5].first.goal_regions = {"c2"};
  bad[5].first.start_belief = startBelief(2.0, 12.5, 0.1);
  bad[5].first.start_belief->covariance[0] = -0.01;
  bad[5].second = "not positive semi-definite";
  bad[6].first.goal_regions = {"c2"};
  bad[6].first.start_belief = startBelief(2.0, 12.5, 0.1);
  bad[6].first.start_belief->covariance[1] = 0.005;  // (0, 1) without (1, 0)
  bad[6].second = "not symmetric";
  bad[7].first.goal_regions = {"c2"};
  bad[7].first.start_belief = startBelief(2.0, 12.5, 0.1);
  bad[7].first.start_belief->covariance[1] = bad[7].first.start_belief->covariance[3] = 0.02;  // |rho| = 2
  bad[7].second = "not positive semi-definite";
  for (const auto& [req, what] : bad) {
    const task::PlanResult r = facade->plan(req);
    EXPECT_EQ(r.status, task::PlanStatus::kInputError) << what;
    EXPECT_NE(r.message.find(what), std::string::npos) << r.message;
  }
  task::PlanRequest good;
  good.goal_regions = {"c2"};
  EXPECT_TRUE(facade->plan(good).hasPlan());
}

TEST(PlanningFacade, CostModesShareOneRoadmapAndPlanAsAFreshAttachmentDoes) {
  auto facade = beliefPrmFacade();
  auto mptp_att = facade->attachment("mptp");
  ASSERT_TRUE(mptp_att.isOk()) << mptp_att.status().message();
  auto petlon_att = facade->attachment("petlon");
  ASSERT_TRUE(petlon_att.isOk()) << petlon_att.status().message();
  auto* a = dynamic_cast<motion::BeliefPrmAttachment*>(*mptp_att);
  auto* b = dynamic_cast<motion::BeliefPrmAttachment*>(*petlon_att);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NE(a, b);
  EXPECT_EQ(&a->module(), &b->module());  // one roadmap
  EXPECT_EQ(b->costMode(), motion::CostMode::kPetlon);
  // Another seed is another roadmap.
  auto other = facade->attachment("petlon", 7);
  ASSERT_TRUE(other.isOk());
  EXPECT_NE(&dynamic_cast<motion::BeliefPrmAttachment*>(*other)->module(), &a->module());
  EXPECT_FALSE(facade->attachment("no_such_mode").isOk());

  task::PlanRequest req;
  req.problem_path = kRoot + "/pddl/office/problems/office_c2.pddl";
  req.cost_mode = "mptp";
  ASSERT_TRUE(facade->plan(req).hasPlan());  // fills the shared memo first
  req.cost_mode = "petlon";
  const task::PlanResult shared = facade->plan(req);
  const task::PlanResult fresh = beliefPrmFacade()->plan(req);
  ASSERT_TRUE(shared.hasPlan()) << shared.message;
  ASSERT_TRUE(fresh.hasPlan()) << fresh.message;
  EXPECT_EQ(shared.status, fresh.status);
  EXPECT_DOUBLE_EQ(shared.cost, fresh.cost);
  EXPECT_EQ(task::formatPlan(shared, 0.01), task::formatPlan(fresh, 0.01));
}

namespace {
// A domain whose one action takes 6 objects of one type: 30 objects give
// 30^6 = 729 million bindings, none ruled out by a static fact.
std::string wideDomain() {
  return "(define (domain wide) (:requirements :strips :typing) (:types thing)\n"
         "  (:predicates (done ?a ?b ?c ?d ?e ?f - thing) (free))\n"
         "  (:action act :parameters (?a ?b ?c ?d ?e ?f - thing) :precondition (free)\n"
         "    :effect (done ?a ?b ?c ?d ?e ?f)))\n";
}
std::string wideProblem(int objects) {
  std::string objs;
  for (int i = 0; i < objects; ++i) objs += " o" + std::to_string(i);
  return "(define (problem wide-1) (:domain wide) (:objects" + objs + " - thing) (:init (free))\n"
         "  (:goal (done o0 o1 o0 o1 o0 o1)))\n";
}
}  // namespace

TEST(PlanningFacade, ARequestTooLargeToGroundIsAMemoryLimitWithTheEstimate) {
  auto facade = tableFacade();
  task::PlanRequest req;
  req.domain_text = wideDomain();
  req.problem_text = wideProblem(30);
  req.search.memory_limit_mb = 16;
  const task::PlanResult r = facade->plan(req);
  EXPECT_EQ(r.status, task::PlanStatus::kMemoryLimit) << r.message;
  EXPECT_EQ(r.exitCode(), 5);
  EXPECT_NE(r.message.find("memory limit of 16 MB"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("action 'act' has 729000000 parameter bindings"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("need at least"), std::string::npos) << r.message;
  // The same problem with 2 objects (64 bindings) grounds and plans under
  // the same limit, and the facade serves it after the refusal.
  req.problem_text = wideProblem(2);
  EXPECT_TRUE(facade->plan(req).hasPlan());
}

TEST(PlanningFacade, AttachmentCacheKeepsAtMostItsBound) {
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/corridor/domain.pddl";
  setup.attachment = {"belief_prm", kRoot + "/config/belief_prm.yaml",
                      {"world_file=" + kRoot + "/config/worlds/corridor.yaml", "density=0.5"}};
  setup.max_cached_attachments = 2;
  auto f = task::PlanningFacade::create(setup);
  ASSERT_TRUE(f.isOk()) << f.status().message();
  auto& facade = **f;
  task::PlanRequest req;
  req.goal_regions = {"r2"};
  std::vector<double> costs;
  for (int seed : {0, 1, 2, 0}) {
    req.seed = seed;
    const task::PlanResult r = facade.plan(req);
    ASSERT_TRUE(r.hasPlan()) << r.message;
    costs.push_back(r.cost);
    EXPECT_LE(facade.cachedAttachmentCount(), 2u);
  }
  // Seed 0's roadmap was evicted by seeds 1 and 2; made again, it plans as before.
  EXPECT_EQ(costs.front(), costs.back());
}

TEST(PlanningFacade, TheTimeLimitCoversTheRoadmapsConstructionAndNothingHalfMadeIsKept) {
  auto facade = beliefPrmFacade();
  ASSERT_NE(facade, nullptr);
  task::PlanRequest req;
  req.goal_regions = {"c2"};
  req.cost_mode = "mptp";
  req.search.time_limit = 1e-6;  // over before the roadmap is built
  const task::PlanResult r = facade->plan(req);
  EXPECT_EQ(r.status, task::PlanStatus::kTimeLimit) << r.message;
  EXPECT_EQ(r.exitCode(), 4);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(facade->cachedAttachmentCount(), 0u) << "a roadmap cut short is not cached";
  // The next call, with time, builds it and plans.
  req.search.time_limit = 60.0;
  const task::PlanResult ok = facade->plan(req);
  ASSERT_TRUE(ok.hasPlan()) << ok.message;
  EXPECT_EQ(facade->cachedAttachmentCount(), 1u);
}
