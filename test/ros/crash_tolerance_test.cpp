// rostest: the planning graph survives its motion workers crashing
// (crash_tolerance.test, issue 16 item 4).
//  - kill -9 of a respawning motion worker: a request sent while it is down
//    waits for it to come back with the same roadmap and gets the plan it
//    gets without the crash (validator-checked, equal to a second request's);
//  - a motion service that does not come back: status 9 (TRANSPORT_FAILURE)
//    naming the service, and the node goes on serving;
//  - with ~fallback: in_process the same request gets the plan the service
//    gave before the crash, planned in the planner node.
#include <gtest/gtest.h>
#include <mptp/PlanTask.h>
#include <ros/ros.h>

#include "node_kill.h"
#include "plan_checks.h"

using namespace mptp_test;

namespace {

const std::string kDomain = "pddl/office/domain.pddl";

}  // namespace

TEST(CrashTolerance, APlanSurvivesItsMotionWorkerDying) {
  // The office paper mission plans in about 0.1 s over the service, too fast
  // to aim a kill into; instead the worker dies between two requests and the
  // second is sent while it is down (respawn_delay 1 s, then its roadmap):
  // the planner's persistent connection fails inside the search, at its first
  // motion call, as it does mid-plan.
  const std::string problem = "pddl/office/problems/office_c3_c4_c6_c9.pddl";
  auto warm = call("/task_planner/plan", problemRequest("pddl/office/problems/office_c2.pddl"));
  ASSERT_EQ(warm.status, 0) << warm.message;
  const int pid = nodePid("/belief_prm");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(killNode(pid)) << "kill -9 " << pid;
  ros::WallDuration(0.2).sleep();
  ASSERT_EQ(nodePid("/belief_prm"), -1) << "the worker should be down when the request is sent";
  auto res = call("/task_planner/plan", problemRequest(problem));
  ASSERT_EQ(res.status, 0) << res.message;
  EXPECT_GT(waitForNewPid("/belief_prm", pid, 60.0), 0) << "belief_prm was not respawned";
  expectValid("office", kDomain, problem, res.plan);
  // The same plan as a request that meets no crash.
  auto again = call("/task_planner/plan", problemRequest(problem));
  ASSERT_EQ(again.status, 0) << again.message;
  expectSamePlan(res.plan, again.plan);
}

TEST(CrashTolerance, ALostMotionServiceIsATransportFailureOrAnInProcessPlan) {
  const std::string problem = "pddl/office/problems/office_c4.pddl";
  auto before = call("/task_planner_lost/plan", problemRequest(problem));
  ASSERT_EQ(before.status, 0) << before.message;
  const int pid = nodePid("/belief_prm_solo");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(killNode(pid));
  ros::WallDuration(0.5).sleep();

  // No fallback: the typed status, naming the service, without a plan.
  auto lost = call("/task_planner_lost/plan", problemRequest(problem));
  EXPECT_EQ(lost.status, mptp::PlanTask::Response::TRANSPORT_FAILURE) << lost.message;
  EXPECT_NE(lost.message.find("/belief_prm_solo/motion_cost"), std::string::npos) << lost.message;
  EXPECT_NE(lost.message.find("did not come back"), std::string::npos) << lost.message;
  EXPECT_TRUE(lost.plan.steps.empty());
  // ... and the node still serves: bad input is still input error.
  mptp::PlanTask::Request bad;
  bad.goal_regions = {"c42"};
  auto refused = call("/task_planner_lost/plan", bad);
  EXPECT_EQ(refused.status, mptp::PlanTask::Response::INPUT_ERROR) << refused.message;

  // fallback: in_process: the plan the service gave before the crash.
  auto fb = call("/task_planner_fb/plan", problemRequest(problem));
  ASSERT_EQ(fb.status, 0) << fb.message;
  expectSamePlan(before.plan, fb.plan);
  bool noted = false;
  for (const auto& n : fb.notes) noted |= n.find("planned in-process") != std::string::npos;
  EXPECT_TRUE(noted) << "the answer should say it was planned in-process";
  expectValid("office", kDomain, problem, fb.plan);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "crash_tolerance_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
