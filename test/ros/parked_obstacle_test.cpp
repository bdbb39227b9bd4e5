// rostest: another robot parked on the mission's way for longer than the
// step's time-out (parked_obstacle.test, world test/ros/corridor_parked.yaml).
// Asserted: the executor's step times out (a "failure: time-out" event), it
// asks for a new plan around the parked robot (replans > 0, a "replanned:
// time-out ..., around obstacle at (x, y) r R m" event, and no step executed
// after the replan uses the automatic door a1 it stands in: the way round is
// d1, the corridor, d2), and the mission completes with every room visited
// and no contact with anything, the parked robot included.
#include <gtest/gtest.h>

#include <ros/ros.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_max_sim_time = 2000.0;

/// The words of an action string "(goto_room_via_door r1 r2 a1)".
std::vector<std::string> words(const std::string& action) {
  std::string s = action;
  for (char& c : s)
    if (c == '(' || c == ')') c = ' ';
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

bool hasEventContaining(const mptp_test::MissionRun& run, const std::string& part) {
  for (const auto& e : run.result().events)
    if (e.find(part) != std::string::npos) return true;
  return false;
}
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
  EXPECT_TRUE(hasEventContaining(run, "around obstacle at")) << "the replan did not plan around the parked robot";
  EXPECT_FALSE(hasEventContaining(run, "no plan around")) << "the replan fell back to waiting";
  // The steps after the (first) time-out: none uses door a1.
  const auto feedback = run.feedback();
  size_t timeout = feedback.size();
  for (size_t i = 0; i < feedback.size() && timeout == feedback.size(); ++i)
    if (feedback[i].event.rfind("time-out", 0) == 0) timeout = i;
  ASSERT_LT(timeout, feedback.size()) << "no time-out in the feedback";
  std::set<std::string> after;
  for (size_t i = timeout + 1; i < feedback.size(); ++i)
    if (!feedback[i].action.empty()) after.insert(feedback[i].action);
  EXPECT_FALSE(after.empty()) << "no step executed after the replan";
  for (const auto& a : after) {
    const auto w = words(a);
    EXPECT_EQ(std::find(w.begin(), w.end(), "a1"), w.end()) << "step " << a << " after the replan uses door a1";
    std::printf("  after the replan: %s\n", a.c_str());
  }
  mptp_test::expectCompletedWithoutCollision(run, {}, {});
  mptp_test::expectRoomsVisited(run, g_goals, std::string(MPTP_SOURCE_DIR) + "/test/ros/corridor_parked.yaml");
  mptp_test::expectConsistentFilter(run);
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "parked_obstacle_test", &g_goals, &g_max_sim_time);
}
