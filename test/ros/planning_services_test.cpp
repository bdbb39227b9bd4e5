// rostest: the plan service and the motion service.
//  - the paper's office and corridor scenarios give valid, validator-checked plans;
//  - the service transport gives the same plan as the in-process one (office,
//    and the corridor with doors);
//  - a plan requested from a given belief and set of achieved facts starts from them;
//  - roadmap_edits in force from the start ("blocked:X,Y,R") keep every motion
//    of the plan clear of the blocked area, over both transports;
//  - the PETLON loop (strategy petlon_loop) plans what the attachment search
//    does, with PETLON cost, over both transports;
//  - every class of bad input (issue 16 item 3) gets status 3 (5 for a
//    request too large to ground) and a message saying what, where and why,
//    over both transports, and the node then answers a good request correctly.
#include <gtest/gtest.h>
#include <mptp/DescribeMotion.h>
#include <mptp/MotionCost.h>
#include <mptp/PlanTask.h>
#include <ros/ros.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_validator.h"
#include "plan_checks.h"

using namespace mptp_test;

TEST(PlanningServices, OfficePaperScenarioIsValid) {
  const std::string problem = "pddl/office/problems/office_c3_c4_c6_c9.pddl";
  auto res = call("/task_planner/plan", problemRequest(problem));
  ASSERT_EQ(res.status, 0) << res.message;
  EXPECT_FALSE(res.plan.steps.empty());
  expectValid("office", "pddl/office/domain.pddl", problem, res.plan);
  for (const auto& s : res.plan.steps)
    if (s.action == "goto_region" || s.action == "goto_lift") {
      EXPECT_FALSE(s.path.empty()) << s.action;
    }
}

TEST(PlanningServices, CorridorPaperScenarioIsValid) {
  const std::string problem = "pddl/corridor/problems/corridor_r2_r3.pddl";
  auto res = call("/corridor_planner/plan", problemRequest(problem));
  ASSERT_EQ(res.status, 0) << res.message;
  expectValid("corridor", "pddl/corridor/domain.pddl", problem, res.plan);
}

TEST(PlanningServices, ServiceTransportGivesTheSamePlan) {
  const std::string office = "pddl/office/problems/office_c2.pddl";
  auto local = call("/task_planner/plan", problemRequest(office));
  auto remote = call("/task_planner_remote/plan", problemRequest(office));
  ASSERT_EQ(local.status, 0) << local.message;
  ASSERT_EQ(remote.status, 0) << remote.message;
  expectSamePlan(local.plan, remote.plan);
  const std::string corridor = "pddl/corridor/problems/corridor_r2_r3.pddl";
  auto clocal = call("/corridor_planner/plan", problemRequest(corridor));
  auto cremote = call("/corridor_planner_remote/plan", problemRequest(corridor));
  ASSERT_EQ(clocal.status, 0) << clocal.message;
  ASSERT_EQ(cremote.status, 0) << cremote.message;
  expectSamePlan(clocal.plan, cremote.plan);
}

TEST(PlanningServices, PlanStartsFromTheGivenBeliefAndFacts) {
  mptp::PlanTask::Request req;
  req.goal_regions = {"c3", "c6"};
  req.achieved_facts = {"(collected c3)"};
  req.use_start_belief = true;
  req.start_belief.pose.position.x = 19.0;  // inside c3
  req.start_belief.pose.position.y = 22.0;
  req.start_belief.pose.orientation.w = 1.0;
  req.start_belief.covariance[0] = 0.05;
  req.start_belief.covariance[7] = 0.05;
  req.start_belief.covariance[35] = 0.01;
  auto res = call("/task_planner/plan", req);
  ASSERT_EQ(res.status, 0) << res.message;
  ASSERT_FALSE(res.plan.steps.empty());
  const auto& first = res.plan.steps.front();
  EXPECT_EQ(first.action, "goto_region");
  ASSERT_GE(first.arguments.size(), 3u);
  EXPECT_EQ(first.arguments[1], "c3");
  ASSERT_FALSE(first.path.empty());
  EXPECT_LT(std::hypot(first.path.front().pose.position.x - 19.0, first.path.front().pose.position.y - 22.0), 1.5);
  for (const auto& s : res.plan.steps)
    if (s.action == "collect_document") {
      EXPECT_NE(s.arguments.back(), "c3") << "c3 was already collected";
    }
}

namespace {
bool usesDoor(const mptp::TaskMotionPlan& plan, const std::string& door) {
  for (const auto& s : plan.steps)
    for (const auto& a : s.arguments)
      if (a == door) return true;
  return false;
}
}  // namespace

TEST(PlanningServices, BlockedAreaFromTheStartIsKeptClearOverBothTransports) {
  // The corridor mission r2, r3 from r1 goes through the automatic door a1;
  // with a1 blocked (a robot parked in its centre (1.5, 5)) it goes round.
  mptp::PlanTask::Request req;
  req.goal_regions = {"r2", "r3"};
  auto open = call("/corridor_planner/plan", req);
  ASSERT_EQ(open.status, 0) << open.message;
  ASSERT_TRUE(usesDoor(open.plan, "a1")) << "premise: the unblocked plan uses a1\n" << planText(open.plan);
  req.roadmap_edits = {"blocked:1.5,5,0.3"};
  const double kept_clear = 0.3 + 0.18;  // radius + robot radius (edges keep the clearance margin too)
  std::vector<mptp::TaskMotionPlan> plans;
  for (const std::string srv : {"/corridor_planner/plan", "/corridor_planner_remote/plan"}) {
    auto res = call(srv, req);
    ASSERT_EQ(res.status, 0) << srv << ": " << res.message;
    EXPECT_FALSE(usesDoor(res.plan, "a1")) << srv << "\n" << planText(res.plan);
    bool r2 = false, r3 = false;
    for (const auto& s : res.plan.steps) {
      if (s.action.rfind("goto_room", 0) == 0 && s.arguments.size() >= 2) {
        r2 |= s.arguments[1] == "r2";
        r3 |= s.arguments[1] == "r3";
      }
      for (const auto& p : s.path)
        EXPECT_GT(std::hypot(p.pose.position.x - 1.5, p.pose.position.y - 5.0), kept_clear)
            << srv << ": " << s.action << " has a waypoint in the blocked area";
    }
    EXPECT_TRUE(r2 && r3) << planText(res.plan);
    plans.push_back(res.plan);
  }
  expectSamePlan(plans[0], plans[1]);
  // Malformed or unknown edits are input errors naming the edit.
  for (const std::string bad : {"blocked:1.5,5", "blocked:1.5,5,-1", "no_such_door"}) {
    req.roadmap_edits = {bad};
    auto res = call("/corridor_planner/plan", req);
    EXPECT_EQ(res.status, 3) << bad;
    EXPECT_NE(res.message.find(bad), std::string::npos) << res.message;
  }
}

// A drifted estimate can put the mean inside a wall (here the wall x = 16
// between c2 and c3): the robot is in free space, so the planner starts from
// the nearest free pose if the belief admits it (3 sigma), and refuses the
// request, saying why, if it does not.
TEST(PlanningServices, AStartBeliefInAWallStartsFromTheNearestFreePoseWithinThreeSigma) {
  mptp::PlanTask::Request req;
  req.goal_regions = {"c6"};
  req.use_start_belief = true;
  req.start_belief.pose.position.x = 16.0;
  req.start_belief.pose.position.y = 22.0;
  req.start_belief.pose.orientation.w = 1.0;
  req.start_belief.covariance[0] = 0.05;  // sigma 0.22 m
  req.start_belief.covariance[7] = 0.05;
  req.start_belief.covariance[35] = 0.01;
  auto res = call("/task_planner/plan", req);
  ASSERT_EQ(res.status, 0) << res.message;
  ASSERT_FALSE(res.plan.steps.empty());
  ASSERT_FALSE(res.plan.steps.front().path.empty());
  // The response says what the planner did with the mean, and how far it moved it.
  std::string moved;
  for (const auto& n : res.notes)
    if (n.find("nearest free pose") != std::string::npos) moved = n;
  ASSERT_FALSE(moved.empty()) << "no note on the moved start among " << res.notes.size() << " notes";
  const size_t away = moved.find(" m away");
  ASSERT_NE(away, std::string::npos) << moved;
  const double distance = std::stod(moved.substr(moved.rfind(' ', away - 1) + 1));
  EXPECT_GT(distance, 0.075) << moved;  // out of the wall's half thickness ...
  EXPECT_LE(distance, 3.0 * std::sqrt(0.05) + 0.01) << moved;  // ... within 3 sigma (0.01: the note's rounding)
  // The motion starts on the roadmap, outside the wall.
  const auto& p0 = res.plan.steps.front().path.front().pose.position;
  EXPECT_GT(std::abs(p0.x - 16.0), 0.075) << "the path starts in the wall";

  req.start_belief.covariance[0] = 1e-4;  // sigma 0.01 m: the wall is 0.15 m thick
  req.start_belief.covariance[7] = 1e-4;
  res = call("/task_planner/plan", req);
  EXPECT_EQ(res.status, 3);
  EXPECT_NE(res.message.find("not in free space"), std::string::npos) << res.message;
}

TEST(PlanningServices, ThePetlonLoopPlansTheSearchsOptimumOverBothTransports) {
  const std::string office = "pddl/office/problems/office_c2.pddl";
  mptp::PlanTask::Request req = problemRequest(office);
  req.cost_mode = "petlon";
  auto search = call("/task_planner/plan", req);
  ASSERT_EQ(search.status, 0) << search.message;
  EXPECT_EQ(search.plan.statistics.loop_iterations, 0);
  req.strategy = "petlon_loop";
  for (const std::string service : {"/task_planner/plan", "/task_planner_remote/plan"}) {
    auto loop = call(service, req);
    ASSERT_EQ(loop.status, 0) << service << ": " << loop.message;
    EXPECT_NEAR(loop.plan.total_cost, search.plan.total_cost, 1e-6 * search.plan.total_cost) << service;
    EXPECT_GE(loop.plan.statistics.loop_iterations, 1) << service;
    EXPECT_GE(loop.plan.statistics.motion_queries, 1) << service;
    EXPECT_NE(loop.message.find("petlon_loop"), std::string::npos) << loop.message;
    expectValid("office", "pddl/office/domain.pddl", office, loop.plan, "petlon");
  }
}

namespace {

/// One class of bad input (issue 16 item 3): the request, the status it
/// must get, and what its message must say.
struct BadInput {
  std::string what;
  mptp::PlanTask::Request request;
  int status;
  std::string says;
};

mptp::PlanTask::Request withBelief(double x, double y, double var_xy, double qw) {
  mptp::PlanTask::Request r;
  r.goal_regions = {"c2"};
  r.use_start_belief = true;
  r.start_belief.pose.position.x = x;
  r.start_belief.pose.position.y = y;
  r.start_belief.pose.orientation.w = qw;
  r.start_belief.covariance[0] = r.start_belief.covariance[7] = var_xy;
  r.start_belief.covariance[35] = 0.005;
  return r;
}

mptp::PlanTask::Request withEdit(const std::string& edit) {
  mptp::PlanTask::Request r = problemRequest("pddl/office/problems/office_c2.pddl");
  r.roadmap_edits = {edit};
  return r;
}

std::vector<BadInput> badInputs() {
  std::vector<BadInput> t;
  auto add = [&t](std::string what, mptp::PlanTask::Request r, int status, std::string says) {
    t.push_back({std::move(what), std::move(r), status, std::move(says)});
  };
  // Beliefs that are none.
  auto r = withBelief(2.0, 12.5, 0.02, 1.0);
  r.start_belief.covariance[0] = std::nan("");
  add("covariance: non-finite", r, 3, "non-finite entry");
  add("covariance: negative variance", withBelief(2.0, 12.5, -0.02, 1.0), 3, "not positive semi-definite");
  r = withBelief(2.0, 12.5, 0.02, 1.0);
  r.start_belief.covariance[1] = 0.01;  // (x, y) without (y, x)
  add("covariance: not symmetric", r, 3, "not symmetric");
  r = withBelief(2.0, 12.5, 0.02, 1.0);
  r.start_belief.covariance[1] = r.start_belief.covariance[6] = 0.05;  // |rho| = 2.5
  add("covariance: correlation above 1", r, 3, "not positive semi-definite");
  add("quaternion: zero", withBelief(2.0, 12.5, 0.02, 0.0), 3, "is not a rotation");
  add("quaternion: NaN", withBelief(2.0, 12.5, 0.02, std::nan("")), 3, "is not a rotation");
  add("belief: outside the map", withBelief(80.0, 12.5, 0.02, 1.0), 3, "lies outside the map of world 'office'");
  // A mean inside the office's central block with sigma = 1 mm: no pose
  // where the robot fits lies within 3 sigma.
  add("belief: in an obstacle, no free pose within 3 sigma", withBelief(18.0, 12.5, 1e-6, 1.0), 3,
      "no free pose lies within 3 sigma");
  // Names the planner does not know.
  r = problemRequest("pddl/office/problems/office_c2.pddl");
  r.cost_mode = "fastest";
  add("unknown cost mode", r, 3, "'fastest'");
  r = problemRequest("pddl/office/problems/office_c2.pddl");
  r.strategy = "petlon";
  add("unknown strategy", r, 3, "unknown strategy 'petlon'");
  // Edits.
  add("edit: malformed", withEdit("blocked:1,2"), 3, "roadmap_edits");
  add("edit: non-finite", withEdit("blocked:nan,2,0.3"), 3, "roadmap_edits");
  add("edit: absurd (off the map)", withEdit("blocked:500,2,0.3"), 3, "does not fit world 'office'");
  add("edit: absurd (wider than the map)", withEdit("blocked:10,10,1000"), 3, "does not fit world 'office'");
  add("edit: unknown door", withEdit("no_such_door"), 3, "'no_such_door' is neither a blocked area");
  // Goals.
  add("goal: empty", mptp::PlanTask::Request(), 3, "no problem");
  r = mptp::PlanTask::Request();
  r.goal_regions = {"c42"};
  add("goal: unknown region", r, 3, "c42");
  // Domain and problem.
  r = mptp::PlanTask::Request();
  r.problem_text =
      "(define (problem other) (:domain corridor) (:objects r - robot) (:init) (:goal (and)))";
  add("domain/problem mismatch", r, 3, "corridor");
  r = mptp::PlanTask::Request();
  r.domain_text = "(define (domain broken)\n  (:requirements :strips)\n  (:predicates (p)\n";
  r.problem_text = "(define (problem p) (:domain broken) (:init) (:goal (p)))";
  add("domain: malformed", r, 3, "<request domain_text>:");
  add("problem: missing file", problemRequest("/nonexistent/problem.pddl"), 3, "/nonexistent/problem.pddl");
  r = problemRequest("pddl/office/problems/office_c2.pddl");
  r.time_limit = -1.0;
  add("time limit: negative", r, 3, "time_limit");
  // Too large to ground within the node's memory limit: one action over 6
  // objects of 40 (4.1e9 bindings, none ruled out by a static fact).
  r = mptp::PlanTask::Request();
  std::string objs;
  for (int i = 0; i < 40; ++i) objs += " o" + std::to_string(i);
  r.domain_text =
      "(define (domain wide) (:requirements :strips :typing) (:types thing)\n"
      "  (:predicates (done ?a ?b ?c ?d ?e ?f - thing) (free))\n"
      "  (:action act :parameters (?a ?b ?c ?d ?e ?f - thing) :precondition (free)\n"
      "    :effect (done ?a ?b ?c ?d ?e ?f)))\n";
  r.problem_text = "(define (problem w) (:domain wide) (:objects" + objs +
                   " - thing) (:init (free)) (:goal (done o0 o1 o2 o3 o4 o5)))";
  add("request too large to ground", r, 5, "action 'act' has 4096000000 parameter bindings");
  return t;
}

}  // namespace

TEST(PlanningServices, AMotionQueryPastTheCallersTimeLimitAnswersTimeLimitAndIsNotMemoised) {
  // The planner's deadline reaches the motion service (MotionCost time_limit):
  // a query still running at it answers code 4 (time limit), which the
  // planner treats as its own limit, and the cut answer is not memoised.
  mptp::DescribeMotion d;
  d.request.cost_mode = "mptp";
  ASSERT_TRUE(ros::service::call("/belief_prm/describe", d));
  ASSERT_TRUE(d.response.error.empty()) << d.response.error;
  mptp::MotionQuery q;
  q.action = "goto_region";
  q.arguments = {"r", "s", "c9"};
  q.trigger_functions = {"triggered"};
  q.trigger_arguments = {"s c9"};
  q.trigger_values = {1.0};
  q.context = d.response.initial_context;
  // A start covariance no other test plans from, so that no memoised answer exists.
  for (double& c : q.context.covariance) c *= 1.37;
  mptp::MotionCost srv;
  srv.request.cost_mode = "mptp";
  srv.request.queries.push_back(q);
  srv.request.time_limit = 1e-9;
  ASSERT_TRUE(ros::service::call("/belief_prm/motion_cost", srv));
  ASSERT_EQ(srv.response.answers.size(), 1u);
  EXPECT_FALSE(srv.response.answers[0].ok);
  EXPECT_EQ(srv.response.answers[0].code, 4) << srv.response.answers[0].error;
  // Without a limit the same query is searched again and answered.
  srv.request.time_limit = 0;
  srv.response.answers.clear();
  ASSERT_TRUE(ros::service::call("/belief_prm/motion_cost", srv));
  ASSERT_EQ(srv.response.answers.size(), 1u);
  EXPECT_TRUE(srv.response.answers[0].ok) << srv.response.answers[0].error;
  EXPECT_GT(srv.response.answers[0].values.size(), 0u);
}

TEST(PlanningServices, EveryClassOfBadInputIsRefusedWithWhatWhereAndWhyAndTheNodeKeepsServing) {
  for (const std::string& srv : {std::string("/task_planner/plan"), std::string("/task_planner_remote/plan")}) {
    for (const BadInput& bad : badInputs()) {
      const auto res = call(srv, bad.request);
      EXPECT_EQ(res.status, bad.status) << srv << ": " << bad.what << ": " << res.message;
      EXPECT_NE(res.message.find(bad.says), std::string::npos) << srv << ": " << bad.what << ": " << res.message;
      EXPECT_TRUE(res.plan.steps.empty()) << srv << ": " << bad.what;
    }
    // No plan at all is not bad input: a document is pending, but the lift
    // is never allowed, so none can be collected.
    mptp::PlanTask::Request r;
    r.problem_text =
        "(define (problem stuck) (:domain office)\n"
        " (:objects r - robot s - start c1 c2 c3 c4 c5 c6 c7 c8 c9 - cubicle l - lift)\n"
        " (:init (robot_in r s) (free r) (= (get c1) 0) (= (get c2) 0) (= (get c3) 0) (= (get c4) 0)\n"
        "  (= (get c5) 0) (= (get c6) 0) (= (get c7) 0) (= (get c8) 0) (= (get c9) 0)\n"
        "  (= (pending) 1) (= (act-cost) 0) (= (goal-trace) 0))\n"
        " (:goal (reached l)) (:metric minimize (act-cost)))\n";
    r.cost_mode = "euclidean";
    auto res = call(srv, r);
    EXPECT_EQ(res.status, 2) << res.message;
    EXPECT_FALSE(res.message.empty());
    // And a good request still works.
    auto good = call(srv, problemRequest("pddl/office/problems/office_c2.pddl"));
    ASSERT_EQ(good.status, 0) << srv << ": " << good.message;
    expectValid("office", "pddl/office/domain.pddl", "pddl/office/problems/office_c2.pddl", good.plan);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planning_services_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
