// rostest: another robot parked on the mission's way for longer than the
// step's time-out (parked_obstacle.test, world test/ros/corridor_parked.yaml).
// Asserted: the executor's step times out (a "failure: time-out" event), it
// asks for a new plan (replans > 0, a "replanned: time-out" event), and the
// mission completes with every room visited and no contact with anything,
// the parked robot included.
#include <gtest/gtest.h>

#include <ros/ros.h>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_max_sim_time = 2000.0;
}  // namespace

TEST(ParkedObstacle, ExecutorTimesOutReplansAndCompletes) {
  ASSERT_FALSE(g_goals.empty());
  // Never destroyed: the spinner's threads may still deliver its callbacks.
  mptp_test::MissionRun& run = *new mptp_test::MissionRun;
  ASSERT_TRUE(run.run(g_goals, "", g_max_sim_time));
  run.printSummary("parked_obstacle");
  EXPECT_TRUE(run.hasEvent("failure: time-out")) << "the step never timed out";
  EXPECT_GT(run.result().replans, 0);
  EXPECT_TRUE(run.hasEvent("replanned: time-out")) << "no replan after the time-out";
  mptp_test::expectCompletedWithoutCollision(run, {}, {});
  mptp_test::expectRoomsVisited(run, g_goals, std::string(MPTP_SOURCE_DIR) + "/test/ros/corridor_parked.yaml");
  mptp_test::expectConsistentFilter(run);
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "parked_obstacle_test", &g_goals, &g_max_sim_time);
}
