// rostest: the office mission end to end (office_mission.test). Every goal is
// achieved (each cubicle's document collected, the lift reached) and the robot
// never touches anything (no message on `collisions`). The run's localisation
// statistics (errors, average NEES against its 95 % bound, mission_run.h) are
// printed, not asserted: on the office's long landmark-free stretches the EKF
// is at times overconfident (average NEES 3-6.4 against an upper end of ~5 in
// repeated runs); the corridor tests assert the bound.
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
