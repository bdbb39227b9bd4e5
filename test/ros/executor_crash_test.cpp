// rostest: a mission survives its executor and its EKF crashing
// (executor_crash.test). The executor is killed with kill -9 once
// `kill_after_steps` steps are done; it respawns, the client sends the
// mission again (MissionClient, as mission_node does), and the mission
// completes: every goal fact achieved exactly once (no completed step is
// redone), the executor's events say it resumed, and the mission record
// counts one restart. Once the resumed mission runs, the EKF is killed too:
// the respawned filter resumes from its predecessor's belief (its state
// file), not from the world's start.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <geometry_msgs/PoseWithCovarianceStamped.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "mptp/execution/mission_record.h"
#include "mptp/ros/mission_client.h"
#include "node_kill.h"

using namespace mptp_test;

TEST(ExecutorCrash, AMissionSurvivesItsExecutorDying) {
  ros::NodeHandle pnh("~");
  mptp::ExecutePlanGoal goal;
  ASSERT_TRUE(pnh.getParam("goal_regions", goal.goal_regions) && !goal.goal_regions.empty());
  std::string state_dir;
  ASSERT_TRUE(pnh.getParam("state_dir", state_dir));
  int kill_after_steps = 2;
  pnh.getParam("kill_after_steps", kill_after_steps);

  // Beliefs as received (wall time), to see where the respawned EKF starts.
  struct Seen {
    ros::WallTime at;
    Eigen::Vector2d xy;
  };
  std::mutex m;
  std::optional<Seen> first_belief, last_belief, after_ekf_kill;
  ros::WallTime ekf_killed_at;
  std::atomic<bool> ekf_killed{false};
  ros::NodeHandle nh;
  ros::Subscriber belief_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/belief", 100, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& b) {
        const Seen s{ros::WallTime::now(), Eigen::Vector2d(b->pose.pose.position.x, b->pose.pose.position.y)};
        std::lock_guard<std::mutex> lock(m);
        if (!first_belief) first_belief = s;
        // The first belief well after the kill is the new node's.
        if (ekf_killed && !after_ekf_kill && (s.at - ekf_killed_at).toSec() > 0.3) after_ekf_kill = s;
        if (!ekf_killed) last_belief = s;
      });

  std::atomic<int> steps_done{0};
  std::atomic<int> feedback_after_resume{0};
  std::atomic<bool> killed{false};
  std::atomic<int> killed_pid{-1};
  std::atomic<bool> stop{false};
  mptp::ros_adapter::MissionClient client("execute_plan");
  // Kills the executor once, then the EKF once the resumed mission runs,
  // off the action client's callback thread.
  std::thread killer([&] {
    while (!stop && ros::ok() && !ekf_killed) {
      if (!killed && steps_done >= kill_after_steps) {
        const int pid = nodePid("/executor");
        if (pid > 0 && killNode(pid)) {
          killed_pid = pid;
          killed = true;
          ROS_WARN("executor_crash_test: killed the executor (pid %d) after %d steps", pid, steps_done.load());
        }
      }
      if (killed && feedback_after_resume >= 40) {
        const int pid = nodePid("/ekf_localization");
        std::lock_guard<std::mutex> lock(m);
        if (pid > 0 && killNode(pid)) {
          ekf_killed_at = ros::WallTime::now();
          ekf_killed = true;
          ROS_WARN("executor_crash_test: killed the EKF (pid %d) during the resumed mission", pid);
        }
      }
      ros::WallDuration(0.05).sleep();
    }
  });
  auto result = client.run(goal, 120.0, 1200.0, [&](const mptp::ExecutePlanFeedback& fb) {
    if (!killed) steps_done = std::max(steps_done.load(), fb.step_index);
    else if (client.resends() > 0) ++feedback_after_resume;
  });
  stop = true;
  killer.join();
  ASSERT_TRUE(killed) << "the executor was never killed (the mission ended after " << steps_done << " steps)";
  ASSERT_TRUE(ekf_killed) << "the EKF was never killed (" << feedback_after_resume << " feedback after the resend)";
  {
    std::lock_guard<std::mutex> lock(m);
    ASSERT_TRUE(first_belief && last_belief && after_ekf_kill) << "no belief from the respawned EKF";
    const double moved = (last_belief->xy - first_belief->xy).norm();
    const double jump = (after_ekf_kill->xy - last_belief->xy).norm();
    ROS_INFO("executor_crash_test: the respawned EKF starts %.3f m from the last belief before the kill, which was "
             "%.2f m from the start",
             jump, moved);
    ASSERT_GT(moved, 2.0) << "the robot should be well away from its start when the EKF dies";
    EXPECT_LT(jump, 0.25 * moved) << "the respawned EKF should resume near where the old one was, not at the start";
  }
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->status, mptp::ExecutePlanResult::COMPLETED) << result->message;
  EXPECT_GE(client.resends(), 1);
  EXPECT_GT(waitForNewPid("/executor", killed_pid, 10.0), 0) << "the executor was not respawned";
  // Every goal fact once: the collected documents were not collected again.
  std::vector<std::string> want;
  for (const auto& g : goal.goal_regions) want.push_back("(collected " + g + ")");
  want.push_back("(reached l)");
  for (const auto& f : want)
    EXPECT_EQ(std::count(result->achieved_facts.begin(), result->achieved_facts.end(), f), 1) << f;
  bool resumed = false;
  for (const auto& e : result->events) resumed |= e.rfind("resumed after", 0) == 0;
  EXPECT_TRUE(resumed) << "the new executor's events should say it resumed";
  EXPECT_GE(result->steps_executed, kill_after_steps);
  // The record: finished, completed, one restart.
  auto path = mptp::execution::missionRecordPath(state_dir, client.missionId());
  ASSERT_TRUE(path.isOk());
  auto record = mptp::execution::loadMissionRecord(*path);
  ASSERT_TRUE(record.isOk()) << record.status().message();
  EXPECT_TRUE(record->finished);
  EXPECT_EQ(record->status, mptp::ExecutePlanResult::COMPLETED);
  EXPECT_EQ(record->restarts, 1);
  EXPECT_EQ(record->achieved_facts, result->achieved_facts);
  // A goal sent again after the end is answered from the record, not run twice.
  mptp::ros_adapter::MissionClient late("execute_plan");
  goal.mission_id = client.missionId();
  auto again = late.run(goal, 30.0, 60.0);
  ASSERT_TRUE(again.isOk()) << again.status().message();
  EXPECT_EQ(again->status, mptp::ExecutePlanResult::COMPLETED);
  EXPECT_NE(again->message.find("already finished"), std::string::npos) << again->message;
  EXPECT_EQ(again->steps_executed, result->steps_executed);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_crash_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
