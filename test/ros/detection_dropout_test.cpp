// rostest: tag detections dropped for a while during a mission
// (detection_dropout.test). Once the first step whose action starts with
// drop_in_action has covered drop_at_progress of its path, the test tells
// sim_node to drop every detection for drop_duration s of sim time.
// Asserted: during the dropout the belief's trace grows past eta (the filter
// runs on odometry alone); the executor reacts with a replan (a "replanned:"
// event naming the uncertainty, and replans > 0 in the result); the mission
// still completes with every goal achieved and no contact.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <atomic>

#include "mission_run.h"

namespace {
std::vector<std::string> g_goals;
double g_eta = 0.089, g_drop = 20.0, g_at_progress = 0.1, g_max_sim_time = 2000.0;
std::string g_in_action = "(goto";
}  // namespace

TEST(DetectionDropout, TraceGrowsPastEtaExecutorReplansAndCompletes) {
  ASSERT_FALSE(g_goals.empty());
  ros::NodeHandle nh;
  // Static: the spinner's threads may still run these callbacks at the end.
  static ros::Publisher drop = nh.advertise<std_msgs::Float64>("/sim/drop_detections", 1, true);
  static std::atomic<bool> dropped{false};
  static std::mutex m;
  static ros::Time drop_start, drop_end;
  static double max_trace_in_window = 0.0;
  static double max_trace_outside = 0.0;  // with the detections (before the drop, and 5 s after it)
  static double trace_before_drop = 0.0;  // the latest before the drop: with the detections, at that place
  static ros::Subscriber fb = nh.subscribe<mptp::ExecutePlanActionFeedback>(
      "/execute_plan/feedback", 50, [&](const mptp::ExecutePlanActionFeedback::ConstPtr& f) {
        if (dropped || f->feedback.action.rfind(g_in_action, 0) != 0 || f->feedback.progress < g_at_progress) return;
        std_msgs::Float64 d;
        d.data = g_drop;
        drop.publish(d);
        std::lock_guard<std::mutex> lock(m);
        drop_start = f->header.stamp;
        drop_end = drop_start + ros::Duration(g_drop);
        dropped = true;
      });
  static ros::Subscriber belief = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/belief", 100, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& b) {
        std::lock_guard<std::mutex> lock(m);
        const double tr = b->pose.covariance[0] + b->pose.covariance[7] + b->pose.covariance[35];
        if (!dropped || b->header.stamp < drop_start || b->header.stamp > drop_end + ros::Duration(5.0)) {
          if (b->header.stamp.toSec() > 5.0) max_trace_outside = std::max(max_trace_outside, tr);  // after the start prior
          if (!dropped) trace_before_drop = tr;
          return;
        }
        max_trace_in_window = std::max(max_trace_in_window, tr);
      });
  // Never destroyed: the spinner's threads may still deliver its callbacks.
  mptp_test::MissionRun& run = *new mptp_test::MissionRun;
  ASSERT_TRUE(run.run(g_goals, "", g_max_sim_time));
  run.printSummary("detection_dropout");
  ASSERT_TRUE(dropped) << "the mission never got under way";
  {
    std::lock_guard<std::mutex> lock(m);
    std::printf("detection_dropout: dropped from t = %.1f s for %.1f s; max trace in the window %.4g m^2, "
                "just before it %.4g m^2, elsewhere (detections on, after the first 5 s) %.4g m^2 (eta %.4g)\n",
                drop_start.toSec(), g_drop, max_trace_in_window, trace_before_drop, max_trace_outside, g_eta);
    EXPECT_GT(max_trace_in_window, g_eta) << "the trace never grew past eta without detections";
    // With the detections on, at the place of the drop, it was below eta: the dropout made the difference.
    EXPECT_LT(trace_before_drop, g_eta) << "the trace was above eta before the detections were dropped";
  }
  EXPECT_GT(run.result().replans, 0);
  EXPECT_TRUE(run.hasEvent("replanned: uncertainty above eta")) << "no replan for the uncertainty";
  mptp_test::expectCompletedWithoutCollision(run, g_goals, {"(reached l)"});
}

int main(int argc, char** argv) {
  return mptp_test::runMissionTests(argc, argv, "detection_dropout_test", &g_goals, &g_max_sim_time,
                                    [](ros::NodeHandle& p) {
                                      p.param("eta", g_eta, g_eta);
                                      p.param("drop_duration", g_drop, g_drop);
                                      p.param("drop_at_progress", g_at_progress, g_at_progress);
                                      p.param("drop_in_action", g_in_action, g_in_action);
                                    });
}
