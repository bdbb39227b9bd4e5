// Every conversion of ros/msg_conversions.h, round-tripped (as cartographer_ros
// tests its msg_conversion). ROS messages only: no master is needed.
#include <gtest/gtest.h>
#include <mptp/PlanTask.h>
#include <ros/time.h>

#include <cmath>

#include "mptp/common/angles.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/task/temporal_planner.h"

using namespace mptp;
using namespace mptp::ros_adapter;

namespace {
task::Waypoint waypoint(double x, double y, double theta) {
  task::Waypoint w;
  w.x = x;
  w.y = y;
  w.theta = theta;
  w.covariance = {0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.0025};
  return w;
}

task::GeometricContext context() {
  task::GeometricContext c;
  c.location = "c3";
  c.roadmap_node = 42;
  c.mean = {1.5, -2.25, 0.75};
  c.covariance = {0.1, 0.02, 0, 0.02, 0.2, 0.01, 0, 0.01, 0.05};
  c.roadmap_edits = {task::RoadmapEdit::openDoor("a2"), task::RoadmapEdit::blocked({1.5, 4.9, 0.35})};
  c.extension_key = "k";
  c.extension = {1.0, 2.0};
  return c;
}
}  // namespace

TEST(MsgConversions, PoseWithCovarianceRoundTripsAndPutsThetaInTheYawRow) {
  for (double theta : {0.0, 0.5, -2.0, 3.0, -mptp::kPi + 1e-3}) {
    const task::Waypoint w = waypoint(3.0, -1.0, theta);
    const auto msg = toPoseWithCovariance(w);
    EXPECT_DOUBLE_EQ(msg.covariance[5 * 6 + 5], w.covariance[8]);  // yaw, yaw
    EXPECT_DOUBLE_EQ(msg.covariance[0 * 6 + 5], w.covariance[2]);  // x, yaw
    EXPECT_DOUBLE_EQ(msg.covariance[2 * 6 + 2], 0.0);              // z, z
    const task::Waypoint back = fromPoseWithCovariance(msg);
    EXPECT_DOUBLE_EQ(back.x, w.x);
    EXPECT_DOUBLE_EQ(back.y, w.y);
    EXPECT_NEAR(back.theta, theta, 1e-12);
    EXPECT_EQ(back.covariance, w.covariance);
  }
}

TEST(MsgConversions, BeliefRoundTripsWrapped) {
  belief::Belief b;
  b.mean = Eigen::Vector3d(2.0, 3.0, 3.0);
  b.cov << 0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.0025;
  const belief::Belief back = beliefFromPoseWithCovariance(beliefToPoseWithCovariance(b));
  EXPECT_NEAR((back.mean - b.mean).norm(), 0.0, 1e-12);
  EXPECT_NEAR((back.cov - b.cov).norm(), 0.0, 1e-15);
  b.mean(2) = 2.0 * mptp::kPi + 0.25;  // arrives wrapped
  EXPECT_NEAR(beliefFromPoseWithCovariance(beliefToPoseWithCovariance(b)).mean(2), 0.25, 1e-12);
}

TEST(MsgConversions, GeometricContextRoundTripsExactly) {
  const task::GeometricContext c = context();
  const Result<task::GeometricContext> back = fromMessage(toMessage(c));
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(*back, c);
  EXPECT_EQ(back->hash(), c.hash());
  mptp::GeometricContext bad = toMessage(c);
  bad.roadmap_edits.push_back("blocked:1.5,4.9");
  const Result<task::GeometricContext> refused = fromMessage(bad);
  ASSERT_FALSE(refused.isOk());
  EXPECT_NE(refused.status().message().find("blocked:1.5,4.9"), std::string::npos) << refused.status().message();
}

TEST(MsgConversions, MotionQueryRoundTrips) {
  task::AttachmentQuery q;
  q.action = "goto_region";
  q.args = {"r", "s", "c3"};
  q.triggers = {{"triggered", {"s", "c3"}, 1.0}, {"expanded", {"c3"}, 0.0}};
  const auto msg = toMessage(q, context());
  const task::AttachmentQuery back = fromMessage(msg);
  EXPECT_EQ(back.action, q.action);
  EXPECT_EQ(back.args, q.args);
  ASSERT_EQ(back.triggers.size(), q.triggers.size());
  for (size_t i = 0; i < q.triggers.size(); ++i) {
    EXPECT_EQ(back.triggers[i].function, q.triggers[i].function);
    EXPECT_EQ(back.triggers[i].args, q.triggers[i].args);
    EXPECT_EQ(back.triggers[i].value, q.triggers[i].value);
  }
  EXPECT_EQ(fromMessage(msg.context).value(), context());
}

TEST(MsgConversions, MotionAnswerRoundTripsAndErrorsKeepTheirMessage) {
  task::AttachmentAnswer a;
  a.values.external = 21.093;
  a.values.bound = 0.4;
  a.values.length = 15.56;
  a.values.extras["clearance"] = 0.3;
  a.feasible = false;
  a.reason = "tr(Sigma) 0.9 > eta 0.75";
  a.motion_plan = {waypoint(0, 0, 0), waypoint(1, 0.5, 0.3)};
  a.successor = context();
  const Result<task::AttachmentAnswer> back = fromMessage(toMessage(Result<task::AttachmentAnswer>(a)));
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->values, a.values);
  EXPECT_EQ(back->feasible, a.feasible);
  EXPECT_EQ(back->reason, a.reason);
  ASSERT_EQ(back->motion_plan.size(), a.motion_plan.size());
  EXPECT_DOUBLE_EQ(back->motion_plan[1].x, 1.0);
  EXPECT_NEAR(back->motion_plan[1].theta, 0.3, 1e-12);
  EXPECT_EQ(back->motion_plan[1].covariance, a.motion_plan[1].covariance);
  EXPECT_EQ(back->successor, a.successor);

  const Result<task::AttachmentAnswer> err = Status::notFound("belief_prm: unknown region 'c42'");
  const Result<task::AttachmentAnswer> err_back = fromMessage(toMessage(err));
  ASSERT_FALSE(err_back.isOk());
  EXPECT_EQ(err_back.status().message(), "belief_prm: unknown region 'c42'");
  EXPECT_EQ(err_back.status().code(), StatusCode::kNotFound);
}

TEST(MsgConversions, AnAnswerCutByTheDeadlineKeepsItsTimeLimitCode) {
  // The planner stops at a kTimeLimit answer as at its own limit; over the
  // motion service the code must survive, not become an input error.
  const Result<task::AttachmentAnswer> cut =
      Status(StatusCode::kTimeLimit, "motion query to 'c9' cut short by the deadline");
  const mptp::MotionAnswer m = toMessage(cut);
  EXPECT_FALSE(m.ok);
  EXPECT_EQ(m.code, static_cast<int>(StatusCode::kTimeLimit));
  const Result<task::AttachmentAnswer> back = fromMessage(m);
  ASSERT_FALSE(back.isOk());
  EXPECT_EQ(back.status().code(), StatusCode::kTimeLimit);
  // A message without a code (an older worker) or with an unknown one is an input error.
  mptp::MotionAnswer old;
  old.ok = false;
  old.error = "no code";
  EXPECT_EQ(fromMessage(old).status().code(), StatusCode::kInputError);
  old.code = 200;
  EXPECT_EQ(fromMessage(old).status().code(), StatusCode::kInputError);
}

TEST(MsgConversions, PlanAndPathCarryEveryStepAndWaypoint) {
  ros::Time::init();  // the plan is stamped with ros::Time::now(); no node here
  task::PlanResult r;
  r.status = task::PlanStatus::kOptimal;
  r.message = "optimal";
  r.cost = 25.093;
  r.makespan = 120.01;
  task::PlanStep s;
  s.action = "goto_region";
  s.args = {"r", "s", "c2"};
  s.start = 0;
  s.duration = 100;
  s.cost = 21.093;
  s.attachment_called = true;
  s.attachment_values.external = 21.093;
  s.motion_plan = {waypoint(1, 1, 0), waypoint(2, 1, 0.1), waypoint(3, 2, 0.2)};
  r.steps.push_back(s);
  task::PlanStep c;
  c.action = "collect_document";
  c.args = {"r", "c2"};
  c.start = 100.01;
  c.duration = 20;
  c.cost = 4;
  r.steps.push_back(c);
  const mptp::TaskMotionPlan m = toMessage(r, "map");
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.status, r.exitCode());
  EXPECT_DOUBLE_EQ(m.total_cost, r.cost);
  EXPECT_DOUBLE_EQ(m.makespan, r.makespan);
  ASSERT_EQ(m.steps.size(), 2u);
  EXPECT_EQ(m.steps[0].action, "goto_region");
  EXPECT_EQ(m.steps[0].arguments, s.args);
  EXPECT_DOUBLE_EQ(m.steps[1].start, 100.01);
  ASSERT_EQ(m.steps[0].path.size(), 3u);
  EXPECT_EQ(fromPoseWithCovariance(m.steps[0].path[2]).covariance, s.motion_plan[2].covariance);
  const nav_msgs::Path path = toPath(r, "map");
  ASSERT_EQ(path.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(path.poses[2].pose.position.x, 3.0);
}

TEST(MsgConversions, OccupancyGridKeepsCellOrderAndGeometry) {
  world::OccupancyMap map(4, 3, 0.05, world::Vec2(-1.0, 2.0));
  map.set(world::Cell{3, 0}, world::OccupancyMap::kOccupied);  // column 3, row 0
  map.set(world::Cell{0, 2}, world::OccupancyMap::kUnknown);
  const nav_msgs::OccupancyGrid g = toOccupancyGrid(map, "map");
  EXPECT_EQ(g.info.width, 4u);
  EXPECT_EQ(g.info.height, 3u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.05f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -1.0);
  EXPECT_DOUBLE_EQ(g.info.origin.position.y, 2.0);
  ASSERT_EQ(g.data.size(), 12u);
  EXPECT_EQ(g.data[3], world::OccupancyMap::kOccupied);
  EXPECT_EQ(g.data[8], world::OccupancyMap::kUnknown);
  EXPECT_EQ(g.data[0], world::OccupancyMap::kFree);
}

TEST(MsgConversions, ServiceStatusValuesAreTheStatusCodes) {
  EXPECT_EQ(mptp::PlanTask::Response::OK, static_cast<int>(StatusCode::kOk));
  EXPECT_EQ(mptp::PlanTask::Response::NO_PLAN, static_cast<int>(StatusCode::kUnsolvable));
  EXPECT_EQ(mptp::PlanTask::Response::INPUT_ERROR, static_cast<int>(StatusCode::kInputError));
  EXPECT_EQ(mptp::PlanTask::Response::TIME_LIMIT, static_cast<int>(StatusCode::kTimeLimit));
  EXPECT_EQ(mptp::PlanTask::Response::MEMORY_LIMIT, static_cast<int>(StatusCode::kMemoryLimit));
  task::PlanResult r;
  for (auto s : {task::PlanStatus::kOptimal, task::PlanStatus::kNoFeasiblePlan, task::PlanStatus::kTimeLimit,
                 task::PlanStatus::kInputError}) {
    r.status = s;
    EXPECT_EQ(r.exitCode(), static_cast<int>(r.statusCode()));
  }
}
