// The executor's record of parked obstacles (execution/obstacle_memory.h):
// the disc around the scan points of an obstacle ahead covers the whole
// obstacle in the map frame, ignores points of other things farther off, and
// discs expire after the memory time.
#include <gtest/gtest.h>

#include <cmath>

#include "mptp/execution/obstacle_memory.h"

using mptp::execution::ObstacleMemory;
using mptp::execution::obstacleDisc;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// The near side of a disc obstacle (centre `c`, radius `r`) seen from `robot`,
/// as scan points in the robot frame.
std::vector<Eigen::Vector2d> visibleArc(const Eigen::Vector3d& robot, const Eigen::Vector2d& c, double r) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d to_robot = (robot.head<2>() - c).normalized();
  const double base = std::atan2(to_robot.y(), to_robot.x());
  const double cs = std::cos(robot.z()), sn = std::sin(robot.z());
  for (double a = -kPi / 2 + 0.05; a < kPi / 2; a += 0.1) {
    const Eigen::Vector2d m = c + r * Eigen::Vector2d(std::cos(base + a), std::sin(base + a));
    const Eigen::Vector2d d = m - robot.head<2>();
    out.emplace_back(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y());
  }
  return out;
}
}  // namespace

TEST(ObstacleDisc, CoversTheWholeObstacleInTheMapFrame) {
  for (const Eigen::Vector3d& robot : {Eigen::Vector3d(1.5, 4.5, kPi / 2), Eigen::Vector3d(3.0, -1.0, 0.7)}) {
    const Eigen::Vector2d centre = robot.head<2>() + 0.5 * Eigen::Vector2d(std::cos(robot.z()), std::sin(robot.z()));
    const double r = 0.18;
    auto d = obstacleDisc(visibleArc(robot, centre, r), robot, 0.6, 0.15);
    ASSERT_TRUE(d.has_value());
    const Eigen::Vector2d dc(d->x, d->y);
    for (double a = 0; a < 2 * kPi; a += 0.05)
      EXPECT_LE((centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)) - dc).norm(), d->radius)
          << "a point of the obstacle lies outside the recorded disc";
    EXPECT_LT((dc - robot.head<2>()).norm(), (centre - robot.head<2>()).norm()) << "the centre is on the near side";
  }
}

TEST(ObstacleDisc, OnlyThePointsNearTheNearestOneCount) {
  const Eigen::Vector3d robot(0, 0, 0);
  auto pts = visibleArc(robot, Eigen::Vector2d(0.5, 0), 0.18);
  const auto near_only = obstacleDisc(pts, robot, 0.6, 0.15);
  pts.emplace_back(1.4, 0.9);  // something else, far from the obstacle
  const auto with_far = obstacleDisc(pts, robot, 0.6, 0.15);
  ASSERT_TRUE(near_only && with_far);
  EXPECT_EQ(*near_only, *with_far);
  EXPECT_FALSE(obstacleDisc({}, robot, 0.6, 0.15).has_value());
  EXPECT_FALSE(obstacleDisc({Eigen::Vector2d(0.4, 0)}, robot, 0.6, 0.15).has_value()) << "one point is no obstacle";
}

TEST(ObstacleMemory, DiscsExpireAfterTheMemoryTime) {
  ObstacleMemory m(300.0);
  mptp::motion::BlockedDisc a;
  a.x = 1.5;
  a.y = 4.9;
  a.radius = 0.3;
  m.add(a, 100.0);
  auto b = a;
  b.x = 6.0;
  m.add(b, 250.0);
  EXPECT_EQ(m.edits(399.0), (std::vector<std::string>{"blocked:1.5,4.9,0.3", "blocked:6,4.9,0.3"}));
  EXPECT_EQ(m.edits(401.0), std::vector<std::string>{"blocked:6,4.9,0.3"});
  EXPECT_TRUE(m.edits(551.0).empty());
  m.add(a, 600.0);
  m.clear();
  EXPECT_TRUE(m.edits(600.0).empty());
}

TEST(ObstacleDisc, ValuesAreWholeCentimetres) {
  const Eigen::Vector3d robot(1.2345, 4.321, 1.4);
  const Eigen::Vector2d centre = robot.head<2>() + 0.5 * Eigen::Vector2d(std::cos(1.4), std::sin(1.4));
  auto d = obstacleDisc(visibleArc(robot, centre, 0.18), robot, 0.6, 0.15);
  ASSERT_TRUE(d.has_value());
  for (double v : {d->x, d->y, d->radius}) EXPECT_NEAR(v * 100.0, std::round(v * 100.0), 1e-6) << v;
  auto back = mptp::motion::parseBlockedEdit(mptp::motion::formatBlockedEdit(*d));
  ASSERT_TRUE(back.isOk());
  EXPECT_LE(mptp::motion::formatBlockedEdit(*d).size(), std::string("blocked:-10.00,-10.00,10.00").size());
}
