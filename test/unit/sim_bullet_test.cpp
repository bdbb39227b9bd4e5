// Tests of the simulator core: the Bullet world built from the occupancy map,
// contacts and no penetration, doors, ray tests, other robots, the Kobuki
// driver's odometry from the wheels and the gyro, and the simulation clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/sim/sim_clock.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {
namespace {

using mptp::kPi;

world::World loadWorld(const std::string& name) {
  auto w = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk()) << w.status().toString();
  return *w;
}

std::unique_ptr<BulletWorld> makeSim(const world::World& w, SimOptions o = SimOptions{}) {
  auto sim = BulletWorld::create(w, o);
  EXPECT_TRUE(sim.isOk()) << sim.status().toString();
  return std::move(sim.value());
}

/// Drives with a constant twist for `seconds`, re-sending it every step.
void drive(BulletWorld& sim, double v, double w, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim.options().time_step));
  for (int i = 0; i < n; ++i) {
    sim.setCommand(Twist{v, w});
    sim.step(sim.options().time_step);
  }
}

/// Smallest distance from p to any blocked cell of the map (cells as squares).
double distanceToBlocked(const world::OccupancyMap& m, const Eigen::Vector2d& p, double search) {
  const double res = m.resolution();
  const world::Cell c = m.worldToMap(p);
  const int k = static_cast<int>(std::ceil(search / res)) + 1;
  double best = search;
  for (int dr = -k; dr <= k; ++dr)
    for (int dc = -k; dc <= k; ++dc) {
      const world::Cell q{c.col + dc, c.row + dr};
      if (!m.inBounds(q) || !m.isBlocked(q)) continue;
      const double x0 = m.origin().x() + q.col * res, y0 = m.origin().y() + q.row * res;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + res)});
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + res)});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

TEST(SimBullet, WallsAreExactlyTheOccupancyMap) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w);
  EXPECT_GT(sim->wallBoxCount(), 0);
  const auto& m = w.map();
  int checked = 0;
  for (int r = 0; r < m.height(); r += 7)
    for (int c = 0; c < m.width(); c += 5) {
      const Eigen::Vector2d p = m.mapToWorld(world::Cell{c, r});
      // A vertical ray through the cell centre hits a wall iff the cell is blocked.
      const bool free = sim->rayFree(Vec3(p.x(), p.y(), 3.0), Vec3(p.x(), p.y(), 0.05));
      const bool robot_here = (p - w.robot().start.head<2>()).norm() < w.robot().radius + 0.05;
      const bool obstacle_near = [&] {
        for (const auto& o : sim->obstacleStates())
          if ((p - o.position).norm() < o.radius + 0.05) return true;
        return false;
      }();
      if (robot_here || obstacle_near) continue;
      ASSERT_EQ(free, !m.isBlocked(world::Cell{c, r})) << "cell " << c << "," << r;
      ++checked;
    }
  EXPECT_GT(checked, 5000);
}

TEST(SimBullet, DrivingIntoAWallStopsWithContactAndNoPenetration) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(2.0, 12.5, kPi)).isOk());  // facing the west border
  drive(*sim, 0.5, 0.0, 8.0);
  const auto contacts = sim->takeContacts();
  ASSERT_FALSE(contacts.empty());
  EXPECT_EQ(contacts.front().kind, BodyKind::kWall);
  EXPECT_EQ(contacts.front().other, "walls");
  EXPECT_TRUE(std::any_of(contacts.begin(), contacts.end(),
                          [](const ContactEvent& e) { return e.blocked; }));
  EXPECT_GT(contacts.back().normal.x(), 0.9);  // pushes the robot back east
  EXPECT_LT(contacts.back().point_on_robot.x(), sim->groundTruth().x());
  EXPECT_TRUE(sim->inContact());
  EXPECT_NEAR(sim->velocity().v, 0.0, 1e-3);  // the wall holds the body, the tyres slip
  EXPECT_TRUE(sim->wheels().left().slipping);
  const Eigen::Vector2d p = sim->groundTruth().head<2>();
  const double gap = distanceToBlocked(w.map(), p, 1.0) - w.robot().radius;
  EXPECT_GT(gap, -0.003) << "penetration";
  EXPECT_LT(gap, 0.01) << "stopped short of the wall";
  EXPECT_GT(sim->robotClearance(), -0.003);
  // It can still turn away and leave.
  drive(*sim, 0.0, 1.5, 2.1);
  sim->takeContacts();
  drive(*sim, 0.3, 0.0, 2.0);
  EXPECT_GT(distanceToBlocked(w.map(), sim->groundTruth().head<2>(), 1.0), w.robot().radius + 0.2);
}

/// Options whose wheels are exactly the nominal ones (no calibration error).
SimOptions exactWheels() {
  SimOptions o;
  o.base.left_radius_error = o.base.right_radius_error = o.base.separation_error = 0.0;
  return o;
}

TEST(SimBullet, FreeCorridorHasNoContact) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w, exactWheels());
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(5.0, 16.0, 0.0)).isOk());
  drive(*sim, 0.5, 0.0, 40.0);
  EXPECT_EQ(sim->contactCount(), 0);
  // The setpoint ramps at 1 m/s^2; the wheel loops' integral makes the body
  // catch up with it (no rolling resistance): the ramp's distance, to the
  // float precision of Bullet's integration.
  EXPECT_NEAR(sim->groundTruth().x(), 5.0 + 0.5 * 40.0 - 0.5 * 0.5 * 0.5 / 1.0, 0.01);
  EXPECT_NEAR(sim->groundTruth().y(), 16.0, 1e-4);
  EXPECT_NEAR(sim->groundTruth().z(), 0.0, 1e-5);
}

TEST(SimBullet, MismatchedWheelsCurveAnOpenLoopDrive) {
  // The physical left wheel is 0.2 % larger and the right 0.2 % smaller than
  // the nominal ones the firmware uses (the shipped calibration error): equal
  // wheel rates veer right at v·(r_R − r_L)/(r_nominal·separation).
  const world::World w = loadWorld("office");
  SimOptions o;
  auto sim = makeSim(w, o);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(5.0, 16.0, 0.0)).isOk());
  drive(*sim, 0.3, 0.0, 5.0);
  const WheelBase& b = sim->wheels();
  const double rate = 0.3 / o.base.wheel_radius;
  EXPECT_NEAR(sim->velocity().w, rate * (b.rightRadius() - b.leftRadius()) / b.separation(), 1e-4);
  EXPECT_LT(sim->velocity().w, 0.0);
  EXPECT_LT(sim->groundTruth().y(), 16.0);
}

TEST(SimBullet, ScriptedRunsAreDeterministic) {
  const world::World w = loadWorld("office");
  auto a = makeSim(w), b = makeSim(w);
  for (auto* sim : {a.get(), b.get()}) {
    ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(5.0, 16.0, 0.0)).isOk());
    drive(*sim, 0.4, 0.3, 6.0);
    drive(*sim, 0.5, -0.8, 4.0);
    drive(*sim, 0.0, 1.5, 2.0);
  }
  EXPECT_EQ(a->groundTruth(), b->groundTruth());
  EXPECT_EQ(a->odometry(), b->odometry());
  EXPECT_EQ(a->wheels().left().angle, b->wheels().left().angle);
  EXPECT_EQ(a->obstacleStates().front().position, b->obstacleStates().front().position);
}

TEST(SimBullet, VelocityAndAccelerationLimits) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(5.0, 16.0, 0.0)).isOk());
  sim->setCommand(Twist{2.0, 9.0});
  EXPECT_DOUBLE_EQ(sim->command().v, 0.5);
  EXPECT_DOUBLE_EQ(sim->command().w, 1.9);
  sim->step(0.1);
  // The firmware's setpoint ramps at the acceleration limits; the body follows it.
  EXPECT_NEAR(sim->setpoint().v, 0.1, 1e-12);  // 1 m/s^2
  EXPECT_NEAR(sim->setpoint().w, 0.3, 1e-12);  // 3 rad/s^2
  EXPECT_GT(sim->velocity().v, 0.0);
  EXPECT_LT(sim->velocity().v, 0.1);
  // Command timeout: without new commands the base stops.
  sim->run(200);
  EXPECT_DOUBLE_EQ(sim->setpoint().v, 0.0);
  EXPECT_DOUBLE_EQ(sim->setpoint().w, 0.0);
  EXPECT_NEAR(sim->velocity().v, 0.0, 1e-6);
  EXPECT_NEAR(sim->velocity().w, 0.0, 1e-6);
}

TEST(SimBullet, AutomaticDoorOpensWhenApproachedAndBlocksWhenClosed) {
  const world::World w = loadWorld("corridor");
  auto sim = makeSim(w);
  const Vec3 below(1.5, 4.3, 0.4), above(1.5, 5.7, 0.4);  // through door a1 at (1.5, 5)
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(1.5, 3.3, kPi / 2)).isOk());
  sim->run(10);
  EXPECT_FALSE(*sim->doorOpen("a1"));
  const RayHit hit = sim->castRay(below, above);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.kind, BodyKind::kDoor);
  EXPECT_EQ(hit.other, "a1");
  // Approach: it opens, the ray passes, and the robot drives through untouched.
  bool opened = false;
  for (int i = 0; i < 1500 && sim->groundTruth().y() < 6.3; ++i) {
    sim->setCommand(Twist{0.3, 0.0});
    sim->step(0.01);
    if (*sim->doorOpen("a1") && !opened) {
      opened = true;
      EXPECT_LE((sim->groundTruth().head<2>() - Eigen::Vector2d(1.5, 5.0)).norm(),
                sim->options().doors.auto_trigger_distance);
      EXPECT_TRUE(sim->rayFree(below, above));
    }
  }
  EXPECT_TRUE(opened);
  EXPECT_GT(sim->groundTruth().y(), 6.25);
  EXPECT_EQ(sim->contactCount(), 0);
  // Leave it: it closes after the delay and blocks again.
  drive(*sim, 0.0, 0.0, 1.0);
  EXPECT_TRUE(*sim->doorOpen("a1"));
  drive(*sim, 0.0, 0.0, 2.0);
  EXPECT_FALSE(*sim->doorOpen("a1"));
  EXPECT_FALSE(sim->rayFree(below, above));
  EXPECT_FALSE(sim->doorState().open.count("a1"));
}

TEST(SimBullet, HumanDoorOpensOnlyAfterWaitingStopped) {
  const world::World w = loadWorld("corridor");
  auto sim = makeSim(w);
  const Vec3 in(3.9, 2.5, 0.4), out(5.1, 2.5, 0.4);  // through d1 at (4.5, 2.5)
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(3.7, 2.5, 0.0)).isOk());
  // Turning in front of it is not waiting.
  drive(*sim, 0.0, 1.0, 6.0);
  EXPECT_FALSE(*sim->doorOpen("d1"));
  EXPECT_FALSE(sim->rayFree(in, out));
  drive(*sim, 0.0, 0.0, 0.5);  // comes to a stop (|w| falls below 0.2 rad/s after ~0.27 s)
  EXPECT_FALSE(*sim->doorOpen("d1"));
  drive(*sim, 0.0, 0.0, 2.5);  // ~2.73 s stopped
  EXPECT_FALSE(*sim->doorOpen("d1"));
  drive(*sim, 0.0, 0.0, 0.4);  // ~3.13 s stopped
  EXPECT_TRUE(*sim->doorOpen("d1"));
  EXPECT_TRUE(sim->rayFree(in, out));
  // Far from the door, waiting does nothing.
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(2.0, 2.5, 0.0)).isOk());
  drive(*sim, 0.0, 0.0, 5.0);
  EXPECT_FALSE(*sim->doorOpen("d2"));
  EXPECT_FALSE(sim->doorOpen("nope").isOk());
}

TEST(SimBullet, DoorOverrides) {
  const world::World w = loadWorld("corridor");
  auto sim = makeSim(w);
  ASSERT_TRUE(sim->setDoorOverride("d3", DoorOverride::kForceOpen).isOk());
  EXPECT_TRUE(*sim->doorOpen("d3"));
  ASSERT_TRUE(sim->setDoorOverride("d3", DoorOverride::kForceClosed).isOk());
  EXPECT_FALSE(*sim->doorOpen("d3"));
  EXPECT_EQ(sim->setDoorOverride("zz", DoorOverride::kForceOpen).code(), StatusCode::kNotFound);
  const world::World office = loadWorld("office");
  auto sim2 = makeSim(office);
  EXPECT_TRUE(*sim2->doorOpen("c1_door"));  // a doorway without a leaf
  EXPECT_FALSE(sim2->setDoorOverride("c1_door", DoorOverride::kForceClosed).isOk());
}

TEST(SimBullet, ARobotParkedInAClosedDoorwayHoldsTheDoorOpenAndStaysPut) {
  const world::World w = loadWorld("corridor");
  SimOptions o;
  o.dynamic_obstacles = false;
  auto sim = makeSim(w, o);
  ASSERT_FALSE(*sim->doorOpen("a1"));
  world::DynamicObstacle parked;
  parked.name = "parked";
  parked.radius = 0.18;
  parked.speed = 0.2;
  parked.park_duration = 60.0;
  parked.path = {Eigen::Vector2d(1.5, 5.0), Eigen::Vector2d(1.5, 7.0)};  // in door a1
  ASSERT_TRUE(sim->addObstacle(parked).isOk());
  EXPECT_TRUE(*sim->doorOpen("a1"));
  // The robot is far away: the door would close after its delay, but not onto
  // the parked robot, which Bullet would otherwise have pushed out of the leaf.
  sim->run(1000);  // 10 s
  EXPECT_TRUE(*sim->doorOpen("a1"));
  const auto st = sim->obstacleStates().front();
  EXPECT_NEAR(st.position.x(), 1.5, 1e-3);
  EXPECT_NEAR(st.position.y(), 5.0, 1e-3);
  // A closed door elsewhere stays closed.
  EXPECT_FALSE(*sim->doorOpen("a2"));
}

TEST(SimBullet, OtherRobotsOpenDoorsAndWaitAtClosedOnes) {
  const world::World w = loadWorld("corridor");
  SimOptions o;
  o.dynamic_obstacles = false;
  auto sim = makeSim(w, o);  // our robot stays in r1, at (2.25, 2.5)
  world::DynamicObstacle rover;
  rover.name = "rover";
  rover.radius = 0.18;
  rover.speed = 0.2;
  rover.path = {Eigen::Vector2d(1.5, 7.0), Eigen::Vector2d(1.5, 12.0)};  // r2 -> r3 through a2 at (1.5, 10)
  ASSERT_TRUE(sim->addObstacle(rover).isOk());
  // Held closed: the rover stops at the leaf, and does not advance along its path.
  ASSERT_TRUE(sim->setDoorOverride("a2", DoorOverride::kForceClosed).isOk());
  sim->run(2500);  // 25 s: 5 m of path if it were dragged on
  auto st = sim->obstacleStates().front();
  EXPECT_LT(st.position.y(), 10.0 - 0.075 - 0.17);
  EXPECT_NEAR(st.position.x(), 1.5, 1e-3);
  EXPECT_LT(st.arc_length, 10.0 - 0.075 - 7.0);
  // Released: the automatic door opens for it, and it passes into r3.
  ASSERT_TRUE(sim->setDoorOverride("a2", DoorOverride::kNone).isOk());
  bool opened = false;
  for (int i = 0; i < 1000; ++i) {
    sim->run(1);
    opened = opened || *sim->doorOpen("a2");
  }
  EXPECT_TRUE(opened);
  st = sim->obstacleStates().front();
  EXPECT_GT(st.position.y(), 10.5);
  EXPECT_EQ(sim->contactCount(), 0);
}

TEST(SimBullet, DynamicObstacleLoopsAtItsSpeedAndBlocksRays) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w);
  const auto& spec = w.dynamicObstacles().front();  // bot1: (9,8) <-> (27,8) at 0.25 m/s
  ASSERT_EQ(spec.name, "bot1");
  sim->run(2000);  // 20 s
  auto st = sim->obstacleStates().front();
  EXPECT_NEAR(st.arc_length, 20.0 * spec.speed, 1e-9);
  // A dynamic body on a velocity servo: within a millimetre of its path point.
  EXPECT_NEAR(st.position.x(), 14.0, 1e-3);
  EXPECT_NEAR(st.position.y(), 8.0, 1e-3);
  // The Bullet body is there: a horizontal ray across its path hits it.
  RayHit h = sim->castRay(Vec3(14.0, 7.0, 0.2), Vec3(14.0, 9.0, 0.2));
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.kind, BodyKind::kObstacle);
  EXPECT_EQ(h.other, "bot1");
  EXPECT_NEAR(h.point.y(), 8.0 - spec.radius, 0.01);
  sim->run(6000);  // 80 s: 20 m along a 36 m loop = 18 m out, 2 m back
  st = sim->obstacleStates().front();
  EXPECT_NEAR(st.position.x(), 25.0, 1e-3);
  EXPECT_TRUE(sim->rayFree(Vec3(14.0, 7.0, 0.2), Vec3(14.0, 9.0, 0.2)));
  EXPECT_FALSE(sim->rayFree(Vec3(25.0, 7.0, 0.2), Vec3(25.0, 9.0, 0.2)));
}

TEST(SimBullet, ObstacleYieldsToTheRobotAndCountsForContacts) {
  const world::World w = loadWorld("office");
  SimOptions o;
  o.dynamic_obstacles = false;
  auto sim = makeSim(w, o);
  world::DynamicObstacle ob;
  ob.name = "rover";
  ob.radius = 0.18;
  ob.speed = 0.3;
  ob.path = {Eigen::Vector2d(8, 16), Eigen::Vector2d(14, 16)};
  ASSERT_TRUE(sim->addObstacle(ob).isOk());
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(11.0, 16.0, 0.0)).isOk());
  sim->run(1500);
  const auto st = sim->obstacleStates().front();
  EXPECT_TRUE(st.waiting);
  EXPECT_GE((st.position - Eigen::Vector2d(11, 16)).norm(), 0.36);
  EXPECT_EQ(sim->contactCount(), 0);
  // Driving into it: contact with the obstacle, no penetration.
  drive(*sim, -0.0, 0.0, 0.1);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(10.0, 16.0, 0.0)).isOk());
  drive(*sim, 0.4, 0.0, 5.0);
  const auto contacts = sim->takeContacts();
  ASSERT_FALSE(contacts.empty());
  EXPECT_EQ(contacts.back().kind, BodyKind::kObstacle);
  EXPECT_EQ(contacts.back().other, "rover");
  const double gap = (sim->obstacleStates().front().position - sim->groundTruth().head<2>()).norm() - 0.36;
  EXPECT_GT(gap, -0.003);
}

TEST(SimBullet, ScanSeesWallsInTheRobotFrame) {
  const world::World w = loadWorld("office");
  auto sim = makeSim(w);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(2.0, 12.5, kPi)).isOk());
  const auto pts = sim->scan(1, 0.0, 3.0, 0.1);
  ASSERT_EQ(pts.size(), 1u);
  // West border: occupied cells up to x = 0.1 (cell centres within 0.075 m).
  EXPECT_NEAR(pts[0].x(), 1.9, 0.06);
  EXPECT_NEAR(pts[0].y(), 0.0, 1e-6);
}

// --- Odometry: the Kobuki driver's (sim::BaseOdometry) -------------------

TEST(SimOdometry, WithoutErrorsTheOdometryFollowsTheTruth) {
  const world::World w = loadWorld("office");
  SimOptions o;
  o.base.left_radius_error = o.base.right_radius_error = o.base.separation_error = 0.0;
  o.encoders.gyro_noise = o.encoders.gyro_bias_stddev = 0.0;
  auto sim = makeSim(w, o);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(10.0, 15.2, -1.3)).isOk());
  const Eigen::Vector3d x0 = sim->groundTruth();
  drive(*sim, 0.0, 1.0, 1.3);
  drive(*sim, 0.4, 0.3, 3.0);
  drive(*sim, 0.3, 0.0, 4.0);
  drive(*sim, 0.0, 0.0, 1.0);
  const Eigen::Vector3d x = sim->groundTruth();
  const Eigen::Vector2d d = x.head<2>() - x0.head<2>();
  const double c = std::cos(x0(2)), s = std::sin(x0(2));
  // What is left: tick quantisation (0.085 mm of tread per tick, a few ticks
  // over the arcs), the 0.01 deg heading unit, and the tyres' slip under the
  // accelerations (WheelBase's creep).
  EXPECT_NEAR(sim->odometry()(0), c * d.x() + s * d.y(), 0.01);
  EXPECT_NEAR(sim->odometry()(1), -s * d.x() + c * d.y(), 0.01);
  EXPECT_NEAR(mptp::wrapAngle(sim->odometry()(2) - (x(2) - x0(2))), 0.0, 0.002);
  EXPECT_GT(d.norm(), 1.5);
  EXPECT_EQ(sim->contactCount(), 0);
}

TEST(SimOdometry, CalibrationErrorsBiasTheOdometryAsTheirSizeSays) {
  // A straight 2 m drive with wheels 1 % larger than the driver's constant:
  // the encoders under-count the tread by 1 %, so the odometry is 1 % short.
  const world::World w = loadWorld("office");
  SimOptions o;
  o.base.left_radius_error = o.base.right_radius_error = 0.01;
  o.encoders.gyro_noise = o.encoders.gyro_bias_stddev = 0.0;
  auto sim = makeSim(w, o);
  ASSERT_TRUE(sim->setRobotPose(Eigen::Vector3d(10.0, 8.0, 0.0)).isOk());
  drive(*sim, 0.3, 0.0, 6.7);
  drive(*sim, 0.0, 0.0, 1.0);
  const double travelled = (sim->groundTruth().head<2>() - Eigen::Vector2d(10.0, 8.0)).norm();
  ASSERT_GT(travelled, 1.8);
  EXPECT_NEAR(sim->odometry().head<2>().norm() / travelled, 1.0 / 1.01, 0.002);
}

TEST(SimOdometry, BulletWorldReadsAreSideEffectFree) {
  const world::World w = loadWorld("office");
  SimOptions o;
  o.seed = 7;
  auto a = makeSim(w, o);
  auto b = makeSim(w, o);
  for (int i = 0; i < 800; ++i) {
    for (auto* s : {a.get(), b.get()}) {
      s->setCommand(i < 150 ? Twist{0.0, 1.0} : Twist{0.4, 0.0});
      s->step(0.01);
    }
    Eigen::Vector3d sink = a->odometry();  // read a every step, b every 50
    if (i % 50 == 0) sink += b->odometry();
    (void)sink;
  }
  EXPECT_EQ(a->odometry(), b->odometry());
  EXPECT_GT((a->odometry() - Eigen::Vector3d::Zero()).norm(), 0.5);
}

TEST(SimClock, StepsFollowTheRealTimeFactor) {
  SimClock fast(0.01, 2.0);
  fast.start(100.0);
  EXPECT_EQ(fast.stepsDue(100.5), 100);
  EXPECT_EQ(fast.stepsDue(100.5), 0);
  EXPECT_NEAR(fast.simTime(), 1.0, 1e-12);
  EXPECT_EQ(fast.stepsDue(100.505), 1);
  EXPECT_NEAR(fast.nextStepWallTime(), 100.51, 1e-9);
  SimClock slow(0.01, 0.5);
  slow.start(0.0);
  EXPECT_EQ(slow.stepsDue(1.0), 50);
  SimClock capped(0.01, 1.0, 10);
  capped.start(0.0);
  EXPECT_EQ(capped.stepsDue(1.0), 10);  // 90 dropped, not owed
  EXPECT_EQ(capped.stepsDue(1.05), 5);
  SimClock free_run(0.01, 0.0, 25);
  free_run.start(0.0);
  EXPECT_EQ(free_run.stepsDue(0.0), 25);
}

TEST(SimOptionsTest, ShippedYamlLoadsAndErrorsAreTyped) {
  auto o = loadSimOptions(std::string(MPTP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(o.isOk()) << o.status().toString();
  EXPECT_DOUBLE_EQ(o->drive.max_linear_speed, 0.5);
  EXPECT_DOUBLE_EQ(o->drive.max_angular_speed, 1.9);
  EXPECT_DOUBLE_EQ(o->doors.human_wait_time, 3.0);
  auto bad = parseSimOptions("drive: {max_linear_sped: 1}", "x.yaml");
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().code(), StatusCode::kInputError);
  EXPECT_NE(bad.status().message().find("drive.max_linear_sped"), std::string::npos);
  EXPECT_FALSE(parseSimOptions("time_step: -1", "x.yaml").isOk());
  EXPECT_FALSE(parseSimOptions("time_step: fast", "x.yaml").isOk());
  EXPECT_EQ(loadSimOptions("/nonexistent.yaml").status().code(), StatusCode::kNotFound);
}

TEST(SimOptionsTest, ShippedBaseAndEncoderValuesAreTheCitedDefaults) {
  // config/sim.yaml writes the cited defaults of wheel_base.h and
  // base_odometry.h out (rounded): the file and the headers must agree.
  auto o = loadSimOptions(std::string(MPTP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(o.isOk()) << o.status().toString();
  const WheelBaseParams b;
  const BaseOdometryParams e;
  auto same = [](double file, double header) { return std::fabs(file - header) <= 1e-6 * std::max(1.0, std::fabs(header)); };
  EXPECT_TRUE(same(o->base.wheel_radius, b.wheel_radius));
  EXPECT_TRUE(same(o->base.wheel_separation, b.wheel_separation));
  EXPECT_TRUE(same(o->base.left_radius_error, b.left_radius_error));
  EXPECT_TRUE(same(o->base.right_radius_error, b.right_radius_error));
  EXPECT_TRUE(same(o->base.separation_error, b.separation_error));
  EXPECT_NE(b.left_radius_error, 0.0);
  EXPECT_TRUE(same(o->base.mass, b.mass));
  EXPECT_TRUE(same(o->base.yaw_inertia, b.yaw_inertia));
  EXPECT_TRUE(same(o->base.wheel_inertia, b.wheel_inertia));
  EXPECT_TRUE(same(o->base.max_torque, b.max_torque));
  EXPECT_TRUE(same(o->base.friction, b.friction));
  EXPECT_TRUE(same(o->base.drive_load_fraction, b.drive_load_fraction));
  EXPECT_TRUE(same(o->base.gravity, b.gravity));
  EXPECT_TRUE(same(o->base.loop_frequency, b.loop_frequency));
  EXPECT_TRUE(same(o->base.loop_damping, b.loop_damping));
  EXPECT_TRUE(same(o->encoders.ticks_per_revolution, e.ticks_per_revolution));
  EXPECT_TRUE(same(o->encoders.nominal_wheel_radius, e.nominal_wheel_radius));
  EXPECT_TRUE(same(o->encoders.nominal_wheel_separation, e.nominal_wheel_separation));
  EXPECT_TRUE(same(o->encoders.gyro_rate, e.gyro_rate));
  EXPECT_TRUE(same(o->encoders.gyro_noise, e.gyro_noise));
  EXPECT_TRUE(same(o->encoders.gyro_bias_stddev, e.gyro_bias_stddev));
  EXPECT_TRUE(same(o->encoders.heading_resolution, e.heading_resolution));
  EXPECT_EQ(o->encoders.use_gyro, e.use_gyro);
  // The nominal dimensions the driver assumes are the published ones the physics starts from.
  EXPECT_DOUBLE_EQ(e.nominal_wheel_radius, b.wheel_radius);
  EXPECT_DOUBLE_EQ(e.nominal_wheel_separation, b.wheel_separation);
  EXPECT_FALSE(parseSimOptions("base: {drive_load_fraction: 1.5}", "x.yaml").isOk());
  EXPECT_FALSE(parseSimOptions("base: {left_radius_error: 0.7}", "x.yaml").isOk());
  EXPECT_FALSE(parseSimOptions("encoders: {ticks_per_revolution: 0}", "x.yaml").isOk());
  auto typo = parseSimOptions("encoders: {gyro_nosie: 0.1}", "x.yaml");
  ASSERT_FALSE(typo.isOk());
  EXPECT_NE(typo.status().message().find("encoders.gyro_nosie"), std::string::npos);
}

}  // namespace
}  // namespace sim
}  // namespace mptp
