// rostest: the corridor mission end to end (corridor_mission.test): every
// room visited, no contact with anything, a consistent EKF (average NEES
// inside its 95 % bound, see mission_run.h).
#include <gtest/gtest.h>

#include <ros/ros.h>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_max_sim_time = 2000.0;
}  // namespace

TEST(CorridorMission, CompletesWithoutCollisionWithAConsistentFilter) {
  ASSERT_FALSE(g_goals.empty()) << "~goal_regions is empty";
  // Never destroyed: the spinner's threads may still deliver its callbacks.
  mptp_test::MissionRun& run = *new mptp_test::MissionRun;
  ASSERT_TRUE(run.run(g_goals, "", g_max_sim_time));
  run.printSummary("corridor");
  mptp_test::expectCompletedWithoutCollision(run, {}, {});
  mptp_test::expectRoomsVisited(run, g_goals, std::string(MPTP_SOURCE_DIR) + "/config/worlds/corridor.yaml");
  mptp_test::expectConsistentFilter(run);
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "corridor_mission_test", &g_goals, &g_max_sim_time);
}
