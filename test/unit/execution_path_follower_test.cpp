// Tests of execution::PathFollower, open loop on hand-made poses and closed
// loop (ROS-free) with sim::BulletWorld, steering on ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/execution/path_follower.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {
namespace {

using mptp::kPi;

world::World loadWorld(const std::string& name) {
  auto w = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk()) << w.status().toString();
  return *w;
}

PathFollowerOptions shippedOptions() {
  auto o = loadPathFollowerOptions(std::string(MPTP_SOURCE_DIR) + "/config/path_follower.yaml");
  EXPECT_TRUE(o.isOk()) << o.status().toString();
  return *o;
}

struct RunResult {
  FollowStatus status = FollowStatus::kRunning;
  double time = 0.0;
  std::vector<double> closest;  ///< closest approach to each waypoint [m]
  int steer_flips = 0;          ///< sign changes of significant w commands while driving
};

/// Closed loop at 20 Hz control, 100 Hz physics, up to `max_time` s.
RunResult runClosedLoop(sim::BulletWorld& sim, PathFollower& f,
                        const std::vector<Eigen::Vector3d>& wps, double max_time,
                        bool avoid = false) {
  RunResult r;
  r.closest.assign(wps.size(), 1e9);
  EXPECT_TRUE(f.setPath(wps, sim.groundTruth(), sim.time()).isOk());
  int last_sign = 0;
  while (sim.time() < max_time) {
    std::vector<Eigen::Vector2d> scan;
    if (avoid) scan = sim.scan(61, 2.0, 1.5, 0.1);
    const FollowCommand c = f.update(sim.groundTruth(), sim.time(), avoid ? &scan : nullptr);
    if (std::abs(c.w) > 0.1 && c.v > 0.05) {
      const int sign = c.w > 0 ? 1 : -1;
      if (last_sign != 0 && sign != last_sign) ++r.steer_flips;
      last_sign = sign;
    }
    for (size_t i = 0; i < wps.size(); ++i)
      r.closest[i] = std::min(r.closest[i], (sim.groundTruth().head<2>() - wps[i].head<2>()).norm());
    r.status = c.status;
    if (c.status != FollowStatus::kRunning) break;
    for (int k = 0; k < 5; ++k) {
      sim.setCommand(sim::Twist{c.v, c.w});
      sim.step(0.01);
    }
  }
  r.time = sim.time();
  return r;
}

TEST(PathFollower, ReachesWaypointsInTheOfficeWithoutCollisionAndStops) {
  const world::World w = loadWorld("office");
  auto sim = sim::BulletWorld::create(w, sim::SimOptions{});
  ASSERT_TRUE(sim.isOk()) << sim.status().toString();
  PathFollower f(shippedOptions());
  // From S, north of the island, west along the north corridor, into cubicle c1.
  const std::vector<Eigen::Vector3d> wps = {
      {4.5, 15.8, 0}, {7.0, 15.8, 0}, {7.0, 22.0, kPi / 2}, {8.5, 22.5, kPi}};
  const RunResult r = runClosedLoop(**sim, f, wps, 300.0);
  ASSERT_EQ(r.status, FollowStatus::kReached) << f.statusMessage();
  EXPECT_EQ((*sim)->contactCount(), 0);
  for (size_t i = 0; i + 1 < wps.size(); ++i)
    EXPECT_LE(r.closest[i], f.options().waypoint_tolerance + 1e-9) << "waypoint " << i;
  const Eigen::Vector3d end = (*sim)->groundTruth();
  EXPECT_LE((end.head<2>() - wps.back().head<2>()).norm(), f.options().goal_tolerance + 1e-9);
  EXPECT_LE(std::abs(mptp::wrapAngle(end(2) - kPi)), f.options().yaw_tolerance + 1e-9);
  EXPECT_EQ(f.currentWaypoint(), wps.size());
  // It stays stopped: commands are zero and the base comes to rest.
  for (int i = 0; i < 200; ++i) {
    const FollowCommand c = f.update((*sim)->groundTruth(), (*sim)->time());
    EXPECT_EQ(c.status, FollowStatus::kReached);
    EXPECT_EQ(c.v, 0.0);
    EXPECT_EQ(c.w, 0.0);
    (*sim)->setCommand(sim::Twist{c.v, c.w});
    (*sim)->step(0.01);
  }
  EXPECT_NEAR((*sim)->velocity().v, 0.0, 1e-6);
  EXPECT_NEAR((*sim)->velocity().w, 0.0, 1e-6);
  EXPECT_LE(((*sim)->groundTruth().head<2>() - end.head<2>()).norm(), 0.01);
}

TEST(PathFollower, ReportsBlockedAtAClosedDoor) {
  const world::World w = loadWorld("corridor");
  auto sim = sim::BulletWorld::create(w, sim::SimOptions{});
  ASSERT_TRUE(sim.isOk());
  ASSERT_TRUE((*sim)->setRobotPose(Eigen::Vector3d(3.0, 2.5, 0.0)).isOk());
  ASSERT_TRUE((*sim)->setDoorOverride("d1", sim::DoorOverride::kForceClosed).isOk());
  PathFollower f(shippedOptions());
  const RunResult r = runClosedLoop(**sim, f, {{6.0, 2.5, 0.0}}, 60.0);
  EXPECT_EQ(r.status, FollowStatus::kBlocked);
  EXPECT_EQ(f.status(), FollowStatus::kBlocked);
  EXPECT_NE(f.statusMessage().find("no progress"), std::string::npos);
  // Stopped at the leaf (touching it), never through it.
  const double face = 4.5 - 0.5 * w.walls().thickness - w.robot().radius;
  EXPECT_LE((*sim)->groundTruth().x(), face + 0.003);
  EXPECT_GT((*sim)->groundTruth().x(), face - 0.05);
  EXPECT_GT((*sim)->contactCount(), 0);
  const FollowCommand c = f.update((*sim)->groundTruth(), (*sim)->time() + 1.0);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.0);
}

TEST(PathFollower, WithAvoidanceStopsBeforeAClosedDoorWithoutTouchingIt) {
  const world::World w = loadWorld("corridor");
  auto sim = sim::BulletWorld::create(w, sim::SimOptions{});
  ASSERT_TRUE(sim.isOk());
  ASSERT_TRUE((*sim)->setRobotPose(Eigen::Vector3d(3.0, 2.5, 0.0)).isOk());
  ASSERT_TRUE((*sim)->setDoorOverride("d1", sim::DoorOverride::kForceClosed).isOk());
  // The shipped options wait for an obstacle (a door leaf is one) to clear:
  // still running after 60 s, standing still, untouched.
  PathFollower f(shippedOptions());
  const RunResult r = runClosedLoop(**sim, f, {{6.0, 2.5, 0.0}}, 60.0, /*avoid=*/true);
  EXPECT_EQ(r.status, FollowStatus::kRunning);
  EXPECT_EQ((*sim)->contactCount(), 0);
  // Without waiting it reports blocked after stuck_timeout, untouched.
  PathFollowerOptions o = shippedOptions();
  o.wait_for_obstacles = false;
  ASSERT_TRUE((*sim)->setRobotPose(Eigen::Vector3d(3.0, 2.5, 0.0)).isOk());
  PathFollower g(o);
  const RunResult r2 = runClosedLoop(**sim, g, {{6.0, 2.5, 0.0}}, (*sim)->time() + 60.0, /*avoid=*/true);
  EXPECT_EQ(r2.status, FollowStatus::kBlocked);
  EXPECT_EQ((*sim)->contactCount(), 0);
}

TEST(PathFollower, WaitsAtAHumanDoorUntilItIsOpenedThenPasses) {
  const world::World w = loadWorld("corridor");
  auto sim = sim::BulletWorld::create(w, sim::SimOptions{});
  ASSERT_TRUE(sim.isOk());
  ASSERT_TRUE((*sim)->setRobotPose(Eigen::Vector3d(3.0, 2.5, 0.0)).isOk());
  PathFollower f(shippedOptions());
  const RunResult r = runClosedLoop(**sim, f, {{6.0, 2.5, 0.0}}, 60.0, /*avoid=*/true);
  EXPECT_EQ(r.status, FollowStatus::kReached) << f.statusMessage();
  EXPECT_TRUE(*(*sim)->doorOpen("d1"));
  EXPECT_EQ((*sim)->contactCount(), 0);
  EXPECT_GT(r.time, (*sim)->options().doors.human_wait_time);
}

TEST(PathFollower, AvoidsAParkedRobotWithoutOscillating) {
  const world::World w = loadWorld("office");
  sim::SimOptions so;
  so.dynamic_obstacles = false;
  auto sim = sim::BulletWorld::create(w, so);
  ASSERT_TRUE(sim.isOk());
  world::DynamicObstacle parked;
  parked.name = "parked";
  parked.radius = 0.18;
  parked.speed = 0.0;
  parked.path = {Eigen::Vector2d(11.0, 16.05)};
  ASSERT_TRUE((*sim)->addObstacle(parked).isOk());
  ASSERT_TRUE((*sim)->setRobotPose(Eigen::Vector3d(7.0, 16.0, 0.0)).isOk());
  PathFollower f(shippedOptions());
  const RunResult r = runClosedLoop(**sim, f, {{15.0, 16.0, 0.0}}, 120.0, /*avoid=*/true);
  EXPECT_EQ(r.status, FollowStatus::kReached) << f.statusMessage();
  EXPECT_EQ((*sim)->contactCount(), 0);
  EXPECT_LE(r.steer_flips, 4);
}

TEST(PathFollower, TurnsInPlaceWhenTheHeadingErrorIsLarge) {
  PathFollower f;
  ASSERT_TRUE(f.setPath({{0.0, 2.0, 0.0}}, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
  FollowCommand c = f.update(Eigen::Vector3d(0, 0, 0), 0.05);
  EXPECT_EQ(c.status, FollowStatus::kRunning);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_GT(c.w, 0.0);  // target is to the left
  // Facing it: drives, and ramps the speed.
  c = f.update(Eigen::Vector3d(0, 0, kPi / 2), 0.1);
  EXPECT_GT(c.v, 0.0);
  EXPECT_LE(c.v, f.options().max_linear_accel * 0.05 + 1e-12);
  EXPECT_NEAR(c.w, 0.0, 1e-9);
}

TEST(PathFollower, SlowsDownBeforeTheGoalAndAligns) {
  PathFollowerOptions o;
  PathFollower f(o);
  ASSERT_TRUE(f.setPath({{5.0, 0.0, kPi / 2}}, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
  double t = 0.0, v_far = 0.0, v_near = 0.0;
  for (int i = 0; i < 100; ++i) v_far = f.update(Eigen::Vector3d(1.0, 0, 0), t += 0.05).v;
  for (int i = 0; i < 100; ++i) v_near = f.update(Eigen::Vector3d(4.9, 0, 0), t += 0.05).v;
  EXPECT_DOUBLE_EQ(v_far, o.max_linear_speed);
  EXPECT_NEAR(v_near, std::sqrt(2.0 * o.decel * 0.1), 1e-9);  // braking curve
  // At the goal position with the wrong heading: turns in place, then reached.
  FollowCommand c = f.update(Eigen::Vector3d(5.0, 0.0, 0.0), t += 0.05);
  EXPECT_EQ(c.status, FollowStatus::kRunning);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_GT(c.w, 0.0);
  c = f.update(Eigen::Vector3d(5.0, 0.0, kPi / 2 - 0.01), t += 0.05);
  EXPECT_EQ(c.status, FollowStatus::kReached);
}

TEST(PathFollower, InvalidInputsAreTypedErrors) {
  PathFollower f;
  EXPECT_EQ(f.setPath({}, Eigen::Vector3d::Zero(), 0.0).code(), StatusCode::kInputError);
  EXPECT_FALSE(f.setPath({{NAN, 0, 0}}, Eigen::Vector3d::Zero(), 0.0).isOk());
  EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), 1.0).status, FollowStatus::kIdle);
  EXPECT_FALSE(parsePathFollowerOptions("lookahaed: 1", "x.yaml").isOk());
  EXPECT_FALSE(parsePathFollowerOptions("drive_threshold: 2.0", "x.yaml").isOk());
  EXPECT_EQ(loadPathFollowerOptions("/nonexistent.yaml").status().code(), StatusCode::kNotFound);
  EXPECT_STREQ(followStatusName(FollowStatus::kBlocked), "blocked");
}

}  // namespace
}  // namespace execution
}  // namespace mptp
