// rostest: both of r1's ways out blocked by parked robots (parked_both_ways.test,
// world test/ros/corridor_parked_both.yaml: a1 for 250 s, d1 for 600 s).
// Asserted: the first time-out replans around the obstacle ("replanned:
// time-out ..., around obstacle at"); the second finds no plan around both
// blocked areas, and the executor says so and replans around the newest one
// only, forgetting the one it recorded first ("no plan around the blocked
// areas ... forgetting the oldest"), which has cleared by then (a1 after
// 250 s); the mission completes with every room visited and no contact with
// anything. (With one block left and no plan, it replans without any and
// waits: execution_supervisor_test.)
#include <gtest/gtest.h>

#include <ros/ros.h>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_max_sim_time = 2000.0;

int countEvents(const mptp_test::MissionRun& run, const std::string& prefix) {
  int n = 0;
  for (const auto& e : run.result().events) n += e.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

bool hasEventContaining(const mptp_test::MissionRun& run, const std::string& part) {
  for (const auto& e : run.result().events)
    if (e.find(part) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(ParkedBothWays, NoWayRoundForgetsTheOldestBlockAndCompletes) {
  ASSERT_FALSE(g_goals.empty());
  // Never destroyed: the spinner's threads may still deliver its callbacks.
  mptp_test::MissionRun& run = *new mptp_test::MissionRun;
  ASSERT_TRUE(run.run(g_goals, "", g_max_sim_time));
  run.printSummary("parked_both_ways");
  EXPECT_GE(countEvents(run, "failure: time-out"), 2) << "expected a time-out at each blocked way";
  EXPECT_TRUE(hasEventContaining(run, "around obstacle at")) << "the first replan did not go round";
  EXPECT_GT(countEvents(run, "no plan around the blocked area"), 0) << "no fallback when no way round is left";
  EXPECT_TRUE(hasEventContaining(run, "forgetting the oldest")) << "the fallback event does not say what it does";
  mptp_test::expectCompletedWithoutCollision(run, {}, {});
  mptp_test::expectRoomsVisited(run, g_goals, std::string(MPTP_SOURCE_DIR) + "/test/ros/corridor_parked_both.yaml");
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "parked_both_ways_test", &g_goals, &g_max_sim_time);
}
