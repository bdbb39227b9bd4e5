// rostest: the office mission end to end (office_mission.test; by default the
// demo's, c3, c4, c6 and c9, then the lift). Every goal is achieved (each
// cubicle's document collected, the lift reached) and the robot never touches
// anything (no message on `collisions`). The localisation statistics (errors,
// run-average NEES against its 95 % bound, mission_run.h) are printed as one
// line for bench/office_execution_bench.sh, not asserted: on the office, one
// unlucky odometry draw early in a run stays uncorrected through the
// landmark-free north and can hold a single run's average above the bound
// (runs of the same seed differ with ROS timing: 1.6 to 4.8 against an upper
// end of about 4.7); the corridor tests assert it.
#include <gtest/gtest.h>

#include <ros/ros.h>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_max_sim_time = 3000.0;
}  // namespace

TEST(OfficeMission, CompletesWithoutCollision) {
  ASSERT_FALSE(g_goals.empty()) << "~goal_regions is empty";
  // Never destroyed: the spinner's threads may still deliver its callbacks.
  mptp_test::MissionRun& run = *new mptp_test::MissionRun;
  ASSERT_TRUE(run.run(g_goals, "", g_max_sim_time));
  run.printSummary("office");
  mptp_test::expectCompletedWithoutCollision(run, g_goals, {"(reached l)"});
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "office_mission_test", &g_goals, &g_max_sim_time);
}
