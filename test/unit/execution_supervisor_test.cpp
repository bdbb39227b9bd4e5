// execution::Supervisor: one test per decision (continue, re-localise, widen,
// turn for a view, replan with blocks, replan without, done, abort), driven
// tick by tick with what the robot perceives; the scans are rendered by the
// Bullet simulator in the office world.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/execution/supervisor.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/task/roadmap_edit.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {
namespace {

const world::World& office() {
  static const world::World w = [] {
    auto l = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/office.yaml");
    EXPECT_TRUE(l.isOk()) << l.status().message();
    return std::move(l).value();
  }();
  return w;
}

// The simulator's scan at `pose` (181 rays over pi, 4 m) and its rays without a hit.
void renderScan(const Eigen::Vector3d& pose, Perception* p) {
  sim::SimOptions so;
  so.dynamic_obstacles = false;
  auto sim = sim::BulletWorld::create(office(), so);
  ASSERT_TRUE(sim.isOk());
  ASSERT_TRUE((*sim)->setRobotPose(pose).isOk());
  p->scan_points = (*sim)->scan(181, mptp::kPi, 4.0, 0.3);
  p->free_rays.clear();
  for (int i = 0; i < 181; ++i) {
    const double a = -0.5 * mptp::kPi + mptp::kPi * i / 180.0;
    const sim::Vec3 from(pose.x(), pose.y(), 0.3);
    if (!(*sim)->castRay(from, from + 4.0 * sim::Vec3(std::cos(pose.z() + a), std::sin(pose.z() + a), 0.0)).hit)
      p->free_rays.emplace_back(4.0 * std::cos(a), 4.0 * std::sin(a));
  }
}

ExecutionStep move(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  ExecutionStep s;
  s.action = "goto_region";
  s.args = {"r", "a", "b"};
  s.duration = 100;
  s.path = {from, to};
  return s;
}

// A row of obstacle points across the way 0.25 m ahead (robot frame): the
// follower stops and waits for them to clear.
std::vector<Eigen::Vector2d> wallOfObstacles() {
  std::vector<Eigen::Vector2d> pts;
  for (double y = -1.0; y <= 1.0; y += 0.05) pts.emplace_back(0.25, y);
  return pts;
}

Perception at(const Eigen::Vector3d& estimate, double sigma_xy, double sigma_th) {
  Perception p;
  p.estimate = estimate;
  p.covariance = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_th * sigma_th).asDiagonal();
  return p;
}

// Ticks at 10 Hz from `t0` until a tick's last decision is not kContinue (or `until`).
SupervisorTick runUntilDecision(Supervisor& sup, Perception p, double t0, double until) {
  SupervisorTick t;
  for (double now = t0; now <= until; now += 0.1) {
    p.now = now;
    t = sup.tick(p);
    if (t.actions.back().decision != Decision::kContinue) return t;
  }
  return t;
}

// The c3 doorway case of the scan matcher's test: the robot stands 1.07 m and
// 0.15 rad from its estimate, facing the wall beside the doorway.
const Eigen::Vector3d kTruth(20.56, 18.88, 1.32);
const Eigen::Vector3d kMean(19.55, 18.52, 1.47);

}  // namespace

TEST(Supervisor, ContinuesOnTheExecutorsCommandAndEndsDone) {
  Supervisor sup(&office(), SupervisorOptions{}, PlanExecutorOptions{});
  ExecutionStep wait;
  wait.action = "collect_document";
  wait.args = {"r", "c3"};
  wait.duration = 4;  // waits duration x wait_scale = 1 s
  const Eigen::Vector3d here(17.0, 8.0, 0.0);
  ASSERT_TRUE(sup.start({move(here, Eigen::Vector3d(19.0, 8.0, 0.0)), wait}, here, 0.0).isOk());
  Perception p = at(here, 0.05, 0.02);
  SupervisorTick t;
  double moving = 0.0;  // the follower ramps the speed up from 0
  for (int i = 0; i < 10; ++i) {
    p.now = 0.1 * i;
    t = sup.tick(p);
    ASSERT_EQ(t.actions.size(), 1u);
    EXPECT_EQ(t.actions[0].decision, Decision::kContinue);
    moving = std::max(moving, t.actions[0].v);
  }
  EXPECT_GT(moving, 0.0);
  // At the goal: the motion step is done, then the wait.
  p.estimate = Eigen::Vector3d(19.0, 8.0, 0.0);
  t = runUntilDecision(sup, p, 1.0, 10.0);
  EXPECT_EQ(t.actions.back().decision, Decision::kDone) << decisionName(t.actions.back().decision);
  EXPECT_EQ(sup.executor().stepsExecuted(), 2);
}

TEST(Supervisor, HeldUpInFrontOfWhatTheEstimateCallsOpenItReLocalisesByTheScanThenReplans) {
  SupervisorOptions o;
  o.map_check = false;
  Supervisor sup(&office(), o, PlanExecutorOptions{});
  ASSERT_TRUE(sup.start({move(kMean, Eigen::Vector3d(19.3, 21.5, 1.57))}, kMean, 0.0).isOk());
  Perception p = at(kMean, 0.0, 0.0);
  p.covariance = Eigen::Vector3d(0.67, 0.69, 0.0137).asDiagonal();
  p.near_points = wallOfObstacles();
  renderScan(kTruth, &p);
  const SupervisorTick t = runUntilDecision(sup, p, 0.0, 30.0);
  ASSERT_EQ(t.actions.size(), 2u);
  EXPECT_TRUE(t.stop_first);
  EXPECT_EQ(t.actions[0].decision, Decision::kRelocalise);
  EXPECT_LT((t.actions[0].pose.head<2>() - kTruth.head<2>()).norm(), 0.25);
  EXPECT_LT(std::abs(mptp::wrapAngle(t.actions[0].pose.z() - kTruth.z())), 0.05);
  EXPECT_EQ(t.actions[1].decision, Decision::kReplanWithBlocks);
  EXPECT_TRUE(t.actions[1].edits.empty());  // a wrong estimate, not an obstacle
  EXPECT_EQ(sup.executor().lastFailureKind(), FailureKind::kAborted);
  EXPECT_GE(p.now, 0.0);
}

TEST(Supervisor, AnAmbiguousMatchTurnsOnTheSpotForAnotherView) {
  SupervisorOptions o;
  o.map_check = false;
  Supervisor sup(&office(), o, PlanExecutorOptions{});
  ASSERT_TRUE(sup.start({move(kTruth, Eigen::Vector3d(19.3, 21.5, 1.57))}, kTruth, 0.0).isOk());
  Perception p = at(kTruth, 0.1, 0.02);
  p.near_points = wallOfObstacles();
  renderScan(kTruth, &p);  // the estimate is right: the match gains nothing and is not accepted
  const SupervisorTick t = runUntilDecision(sup, p, 0.0, 30.0);
  EXPECT_EQ(t.actions.back().decision, Decision::kTurnForView) << decisionName(t.actions.back().decision);
  EXPECT_EQ(t.actions.back().v, 0.0);
  EXPECT_NEAR(std::abs(t.actions.back().w), o.look_around_speed, 1e-12);
  ASSERT_FALSE(t.log.empty());
  EXPECT_NE(t.log[0].find("scan match rejected"), std::string::npos) << t.log[0];
}

TEST(Supervisor, AScanThatMissesTheMapsWallsWidensTheBeliefAndReplans) {
  SupervisorOptions o;
  Supervisor sup(&office(), o, PlanExecutorOptions{});
  const Eigen::Vector3d here(17.0, 8.0, 0.0);  // open floor, > 1.5 m from any wall
  ASSERT_TRUE(sup.start({move(here, Eigen::Vector3d(22.0, 8.0, 0.0))}, here, 0.0).isOk());
  Perception p = at(here, 0.05, 0.02);
  for (int i = 0; i < 60; ++i)  // 60 points on a 0.6 m circle: none on a wall
    p.scan_points.emplace_back(0.6 * std::cos(0.1 * i), 0.6 * std::sin(0.1 * i));
  const SupervisorTick t = runUntilDecision(sup, p, 0.0, 10.0);
  ASSERT_EQ(t.actions.size(), 2u);
  EXPECT_EQ(t.actions[0].decision, Decision::kWiden);
  EXPECT_EQ(t.actions[0].pose, here);
  EXPECT_DOUBLE_EQ(t.actions[0].covariance(0, 0), o.lost_position_sigma * o.lost_position_sigma);
  EXPECT_DOUBLE_EQ(t.actions[0].covariance(2, 2), o.lost_heading_sigma * o.lost_heading_sigma);
  EXPECT_NE(t.actions[0].why.find("disagrees with the map"), std::string::npos) << t.actions[0].why;
  EXPECT_EQ(t.actions[1].decision, Decision::kReplanWithBlocks);
  EXPECT_GE(p.now, 0.0);
}

// No map check or scan matching; a step times out after 3 s.
Supervisor timingOutSupervisor() {
  SupervisorOptions o;
  o.map_check = false;
  o.scan_match_recovery = false;
  PlanExecutorOptions eo;
  eo.step_timeout_base = 3.0;
  eo.step_timeout_factor = 0.0;
  return Supervisor(&office(), o, eo);
}

TEST(Supervisor, AStepTimedOutBehindAnObstacleReplansAroundItThenWithoutItThenAborts) {
  Supervisor sup = timingOutSupervisor();
  const Eigen::Vector3d here(17.0, 8.0, 0.0);
  ASSERT_TRUE(sup.start({move(here, Eigen::Vector3d(22.0, 8.0, 0.0))}, here, 0.0).isOk());
  Perception p = at(here, 0.05, 0.02);
  p.near_points = wallOfObstacles();
  const SupervisorTick t = runUntilDecision(sup, p, 0.0, 10.0);
  ASSERT_EQ(t.actions.back().decision, Decision::kReplanWithBlocks) << decisionName(t.actions.back().decision);
  EXPECT_EQ(sup.executor().lastFailureKind(), FailureKind::kTimeOut);
  ASSERT_EQ(t.actions.back().edits.size(), 1u);
  auto disc = task::parseBlockedEdit(t.actions.back().edits[0]);
  ASSERT_TRUE(disc.isOk()) << disc.status().message();
  EXPECT_NEAR(disc->x, 17.0 + 0.25, 0.2);  // the row ahead, in the map frame
  EXPECT_NEAR(disc->y, 8.0, 0.2);
  EXPECT_NE(t.actions.back().why.find("around obstacle"), std::string::npos) << t.actions.back().why;

  const Action without = sup.onReplan(false, {}, "no feasible plan", here, 4.0);
  EXPECT_EQ(without.decision, Decision::kReplanWithout);
  EXPECT_EQ(sup.executor().events().back().rfind("no plan around the blocked area", 0), 0u)
      << sup.executor().events().back();
  const Action abort = sup.onReplan(false, {}, "no feasible plan", here, 4.1);
  EXPECT_EQ(abort.decision, Decision::kAbort);
  EXPECT_EQ(abort.why, "replanning failed: no feasible plan");
}

TEST(Supervisor, WithNoWayRoundSeveralBlocksTheOldestIsForgottenFirst) {
  Supervisor sup = timingOutSupervisor();
  // Two time-outs behind obstacles, 10 s apart, at different places.
  const Eigen::Vector3d first(17.0, 8.0, 0.0), second(19.0, 8.0, 0.0);
  ASSERT_TRUE(sup.start({move(first, Eigen::Vector3d(22.0, 8.0, 0.0))}, first, 0.0).isOk());
  Perception p = at(first, 0.05, 0.02);
  p.near_points = wallOfObstacles();
  const SupervisorTick t1 = runUntilDecision(sup, p, 0.0, 10.0);
  ASSERT_EQ(t1.actions.back().decision, Decision::kReplanWithBlocks);
  ASSERT_EQ(t1.actions.back().edits.size(), 1u);
  const std::string oldest = t1.actions.back().edits[0];
  ASSERT_EQ(sup.onReplan(true, {move(second, Eigen::Vector3d(22.0, 8.0, 0.0))}, "", second, 5.0).decision,
            Decision::kContinue);
  Perception q = at(second, 0.05, 0.02);
  q.near_points = wallOfObstacles();
  const SupervisorTick t2 = runUntilDecision(sup, q, 5.1, 15.0);
  ASSERT_EQ(t2.actions.back().decision, Decision::kReplanWithBlocks);
  ASSERT_EQ(t2.actions.back().edits.size(), 2u) << t2.actions.back().why << " / " << t2.actions.back().edits[0];
  std::string newest;
  for (const auto& e : t2.actions.back().edits)
    if (e != oldest) newest = e;
  ASSERT_FALSE(newest.empty());
  // No plan around both: around the newest only.
  const Action fewer = sup.onReplan(false, {}, "no feasible plan", second, 15.0);
  EXPECT_EQ(fewer.decision, Decision::kReplanWithout);
  EXPECT_EQ(fewer.edits, std::vector<std::string>{newest});
  EXPECT_NE(fewer.why.find("without the oldest, " + oldest), std::string::npos) << fewer.why;
  EXPECT_NE(sup.executor().events().back().find("forgetting the oldest"), std::string::npos)
      << sup.executor().events().back();
  // No plan around that one either: without any, to wait for the way to clear.
  const Action none = sup.onReplan(false, {}, "no feasible plan", second, 15.1);
  EXPECT_EQ(none.decision, Decision::kReplanWithout);
  EXPECT_TRUE(none.edits.empty());
  EXPECT_NE(sup.executor().events().back().find("replanning without it"), std::string::npos);
  EXPECT_EQ(sup.onReplan(false, {}, "no feasible plan", second, 15.2).decision, Decision::kAbort);
}

TEST(Supervisor, AReplanAnswerStartsTheNewPlan) {
  SupervisorOptions o;
  o.map_check = false;
  o.scan_match_recovery = false;
  Supervisor sup(&office(), o, PlanExecutorOptions{});
  const Eigen::Vector3d here(17.0, 8.0, 0.0);
  ASSERT_TRUE(sup.start({move(here, Eigen::Vector3d(22.0, 8.0, 0.0))}, here, 0.0).isOk());
  Perception p = at(here, 0.05, 0.02);
  p.collided = true;
  p.now = 0.0;
  const SupervisorTick t = sup.tick(p);
  ASSERT_EQ(t.actions.back().decision, Decision::kReplanWithBlocks);
  EXPECT_EQ(sup.executor().lastFailureKind(), FailureKind::kCollision);
  const Action next = sup.onReplan(true, {move(here, Eigen::Vector3d(17.0, 9.0, 1.57))}, "optimal", here, 0.1);
  EXPECT_EQ(next.decision, Decision::kContinue);
  EXPECT_EQ(sup.executor().replans(), 1);
  EXPECT_EQ(sup.executor().stepCount(), 1u);
}

TEST(Supervisor, AbortsWhenTheExecutorGivesUp) {
  PlanExecutorOptions eo;
  eo.max_replans = 0;
  Supervisor sup(&office(), SupervisorOptions{}, eo);
  const Eigen::Vector3d here(17.0, 8.0, 0.0);
  ASSERT_TRUE(sup.start({move(here, Eigen::Vector3d(22.0, 8.0, 0.0))}, here, 0.0).isOk());
  Perception p = at(here, 0.05, 0.02);
  p.collided = true;
  const SupervisorTick t = sup.tick(p);
  EXPECT_EQ(t.actions.back().decision, Decision::kAbort);
  EXPECT_EQ(t.actions.back().why.rfind("failed: collision during", 0), 0u) << t.actions.back().why;
}

TEST(Supervisor, OptionsAreChecked) {
  EXPECT_TRUE(validateSupervisorOptions(SupervisorOptions{}).isOk());
  SupervisorOptions o;
  o.map_match_min = 1.5;
  EXPECT_NE(validateSupervisorOptions(o).message().find("map_match_min"), std::string::npos);
  o = SupervisorOptions{};
  o.look_around_speed = 0.0;
  EXPECT_NE(validateSupervisorOptions(o).message().find("look_around_speed"), std::string::npos);
}

}  // namespace execution
}  // namespace mptp
