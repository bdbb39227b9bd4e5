// rostest: parallel motion evaluation over ROS (issue 14 item 6).
//  - launch/office_planning.launch with transport:=service workers:=3 starts
//    the extra workers (belief_prm_1, belief_prm_2) on the <machine> given,
//    and only the main belief_prm node publishes the map and markers;
//  - the task planner spreads its motion queries over the three workers and
//    returns the same plan as one worker, and as in-process planners with one
//    and two threads (office c4, MPTP cost);
//  - a task planner whose workers are not the same module (another roadmap
//    seed) refuses to start, and says which worker differs and why.
#include <gtest/gtest.h>
#include <mptp/PlanTask.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "mptp/ros/service_attachment.h"

namespace {

mptp::PlanTask::Response call(const std::string& service, const std::string& problem) {
  EXPECT_TRUE(ros::service::waitForService(service, ros::Duration(180.0))) << service;
  mptp::PlanTask srv;
  srv.request.problem_path = problem;
  EXPECT_TRUE(ros::service::call(service, srv)) << service;
  return srv.response;
}

void expectSamePlan(const mptp::TaskMotionPlan& a, const mptp::TaskMotionPlan& b, const std::string& what) {
  ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
  EXPECT_EQ(a.total_cost, b.total_cost) << what;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].action, b.steps[i].action) << what;
    EXPECT_EQ(a.steps[i].arguments, b.steps[i].arguments) << what;
    EXPECT_EQ(a.steps[i].start, b.steps[i].start) << what;
    EXPECT_EQ(a.steps[i].cost, b.steps[i].cost) << what << " step " << i;
    ASSERT_EQ(a.steps[i].path.size(), b.steps[i].path.size()) << what;
    for (size_t k = 0; k < a.steps[i].path.size(); ++k)
      EXPECT_EQ(a.steps[i].path[k].pose.position.x, b.steps[i].path[k].pose.position.x) << what;
  }
  EXPECT_EQ(a.statistics.expanded, b.statistics.expanded) << what;
}

}  // namespace

TEST(ParallelWorkers, TheLaunchFileStartsTheWorkersAndOnlyTheMainNodePublishes) {
  for (const std::string w : {"/belief_prm_1/motion_cost", "/belief_prm_2/motion_cost"})
    EXPECT_TRUE(ros::service::waitForService(w, ros::Duration(180.0))) << w;
  EXPECT_FALSE(ros::service::exists("/belief_prm_3/motion_cost", false));
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  bool main_roadmap = false;
  for (const auto& t : topics) {
    if (t.name == "/belief_prm/roadmap") main_roadmap = true;
    EXPECT_NE(t.name, "/belief_prm_1/roadmap");
    EXPECT_NE(t.name, "/belief_prm_2/roadmap");
  }
  EXPECT_TRUE(main_roadmap);
  EXPECT_EQ(mptp::ros_adapter::workerServices("/belief_prm/motion_cost", 3),
            (std::vector<std::string>{"/belief_prm/motion_cost", "/belief_prm_1/motion_cost",
                                      "/belief_prm_2/motion_cost"}));
}

TEST(ParallelWorkers, EveryTransportAndNumberOfWorkersGivesTheSamePlan) {
  const std::string problem = "pddl/office/problems/office_c4.pddl";
  const auto ref = call("/planner_one_thread/plan", problem);
  ASSERT_EQ(ref.status, 0) << ref.message;
  ASSERT_FALSE(ref.plan.steps.empty());
  for (const std::string planner : {"/planner_two_threads/plan", "/planner_one_worker/plan", "/task_planner/plan"}) {
    const auto res = call(planner, problem);
    ASSERT_EQ(res.status, 0) << planner << ": " << res.message;
    expectSamePlan(ref.plan, res.plan, planner);
  }
}

TEST(ParallelWorkers, WorkersOfDifferentModulesAreRefused) {
  ASSERT_TRUE(ros::service::waitForService("/odd_1/motion_cost", ros::Duration(180.0)));
  ros::NodeHandle nh;
  // "/belief_prm" and "/odd_1": workerServices("/odd/motion_cost", 2) would
  // name /odd_1; here the list is given directly.
  auto made = mptp::ros_adapter::makeServiceAttachment(nh, {"/belief_prm/motion_cost", "/odd_1/motion_cost"},
                                                       "mptp", 60.0);
  ASSERT_FALSE(made.isOk());
  const std::string m = made.status().message();
  EXPECT_NE(m.find("/odd_1/motion_cost"), std::string::npos) << m;
  EXPECT_NE(m.find("roadmap or configuration"), std::string::npos) << m;
  EXPECT_NE(m.find("same world, configuration, seed and density"), std::string::npos) << m;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "parallel_workers_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
