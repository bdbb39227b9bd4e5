// execution::matchScan on scans rendered by the Bullet simulator: the office
// case the executor recovers from (a 1 m / 0.15 rad error in front of cubicle
// c3's doorway, the robot facing the wall beside it), a well-localised scan
// (no gain: not accepted), too few points, and bad options.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/execution/scan_matcher.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {
namespace {

world::World office() {
  auto w = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/office.yaml");
  EXPECT_TRUE(w.isOk()) << w.status().message();
  return std::move(w).value();
}

// A planar scan at `pose` in the simulator (181 rays over pi, 4 m, 0.3 m
// high): its hit points and, as their endpoints at the range, the rays that
// hit nothing (robot frame).
struct Scan {
  std::vector<Eigen::Vector2d> points, free_rays;
};

Scan scanWithFreeRaysAt(const world::World& w, const Eigen::Vector3d& pose) {
  sim::SimOptions so;
  so.dynamic_obstacles = false;
  auto sim = sim::BulletWorld::create(w, so);
  EXPECT_TRUE(sim.isOk());
  EXPECT_TRUE((*sim)->setRobotPose(pose).isOk());
  Scan out;
  out.points = (*sim)->scan(181, mptp::kPi, 4.0, 0.3);
  for (int i = 0; i < 181; ++i) {
    const double a = -0.5 * mptp::kPi + mptp::kPi * i / 180.0;
    const sim::Vec3 from(pose.x(), pose.y(), 0.3);
    if (!(*sim)->castRay(from, from + 4.0 * sim::Vec3(std::cos(pose.z() + a), std::sin(pose.z() + a), 0.0)).hit)
      out.free_rays.emplace_back(4.0 * std::cos(a), 4.0 * std::sin(a));
  }
  return out;
}

std::vector<Eigen::Vector2d> scanAt(const world::World& w, const Eigen::Vector3d& pose) {
  return scanWithFreeRaysAt(w, pose).points;
}

TEST(ScanMatcher, RecoversTheMissedDoorwayPose) {
  const world::World w = office();
  const Eigen::Vector3d truth(20.56, 18.88, 1.32);
  const Eigen::Vector3d mean(19.55, 18.52, 1.47);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.67, 0.69, 0.0137).asDiagonal();
  const auto pts = scanAt(w, truth);
  auto m = matchScan(w.map(), pts, mean, cov);
  ASSERT_TRUE(m.isOk());
  EXPECT_TRUE(m->accepted) << m->hits << "/" << m->points << " hits, " << m->hits_at_mean << " at the mean";
  EXPECT_LT((m->pose.head<2>() - truth.head<2>()).norm(), 0.25);  // from 1.07 m
  EXPECT_LT(std::abs(mptp::wrapAngle(m->pose.z() - truth.z())), 0.05);
  // The covariance covers the remaining error (3 sigma) and is positive definite.
  const Eigen::Vector3d e(m->pose.x() - truth.x(), m->pose.y() - truth.y(), mptp::wrapAngle(m->pose.z() - truth.z()));
  EXPECT_LT(e.dot(m->covariance.ldlt().solve(e)), 14.16);  // chi^2(3), 99.7 %
  EXPECT_GT(m->covariance.determinant(), 0.0);
}

// A run (office, sim seed 2) where the robot stood south-east of the island,
// 1.05 m and 0.21 rad from its estimate, which explained none of the scan: the
// best wall overlap used to be at a pose inside the island, reached by rays
// through walls. Only free-space poses whose rays reach their points count;
// the match is ambiguous (0.5 m along the wall) but, the estimate being
// plainly wrong, accepted with that spread.
TEST(ScanMatcher, MatchesOnlyFreeSpacePosesWhoseRaysReachTheirPoints) {
  const world::World w = office();
  const Eigen::Vector3d truth(28.31, 14.24, 2.92);
  const Eigen::Vector3d mean(29.10, 14.92, 3.13);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.58, 0.58, 0.0166).asDiagonal();
  auto m = matchScan(w.map(), scanAt(w, truth), mean, cov);
  ASSERT_TRUE(m.isOk());
  EXPECT_GE(w.map().clearance(world::Vec2(m->pose.x(), m->pose.y())), ScanMatchOptions{}.min_pose_clearance);
  EXPECT_TRUE(m->accepted);
  EXPECT_LT((m->pose.head<2>() - truth.head<2>()).norm(), 0.3) << m->pose.transpose();
  const Eigen::Vector3d e(m->pose.x() - truth.x(), m->pose.y() - truth.y(), mptp::wrapAngle(m->pose.z() - truth.z()));
  EXPECT_LT(e.dot(m->covariance.ldlt().solve(e)), 14.16);  // chi^2(3), 99.7 %
  std::printf("match %s at (%.2f, %.2f, %.2f): %d/%d on walls less %d through, %d at the mean, %d near-best, "
              "sigma %.2f m\n",
              m->accepted ? "accepted" : "rejected", m->pose.x(), m->pose.y(), m->pose.z(), m->hits, m->points,
              m->through, m->hits_at_mean, m->near_best,
              std::sqrt(std::max(m->covariance(0, 0), m->covariance(1, 1))));
}

TEST(ScanMatcher, AWellLocalisedScanGainsNothing) {
  const world::World w = office();
  const Eigen::Vector3d truth(20.56, 18.88, 1.32);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.04, 0.04, 0.003).asDiagonal();
  auto m = matchScan(w.map(), scanAt(w, truth), truth, cov);
  ASSERT_TRUE(m.isOk());
  EXPECT_FALSE(m->accepted);
  EXPECT_LT((m->pose.head<2>() - truth.head<2>()).norm(), 0.15);
}

TEST(ScanMatcher, TooFewPointsAndBadInput) {
  const world::World w = office();
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.1;
  auto m = matchScan(w.map(), {Eigen::Vector2d(1, 0)}, Eigen::Vector3d(5, 5, 0), cov);
  ASSERT_TRUE(m.isOk());
  EXPECT_FALSE(m->accepted);
  ScanMatchOptions bad;
  bad.xy_step = 0.0;
  EXPECT_FALSE(matchScan(w.map(), {}, Eigen::Vector3d(5, 5, 0), cov, bad).isOk());
  EXPECT_FALSE(matchScan(w.map(), {}, Eigen::Vector3d(NAN, 5, 0), cov).isOk());
}

// The CI run that got lost on the way from c3 to c4 (office, sim seed 1): the
// estimate in c4's doorway, the robot 1-2 m east or west of it, facing the
// cubicle wall. Its scan's points all lie on one straight wall: only the rays
// that saw nothing (into the doorways beside it) fix the position along the
// wall. With them every view below is matched to within 0.2 m, the
// covariance covers the error, and the near-best set is smaller than without
// them (the points alone left the match ambiguous by 1.7-2.3 m: rejected).
TEST(ScanMatcher, TheRaysThatSawNothingFixThePositionAlongAWall) {
  const world::World w = office();
  const Eigen::Vector3d mean(24.7, 19.2, 1.5708);
  const Eigen::Matrix3d cov = Eigen::Vector3d(1.0, 1.0, 0.04).asDiagonal();
  for (double dx : {-1.5, 1.6})
    for (double dth : {-0.2, 0.0, 0.2}) {
      const Eigen::Vector3d truth(mean.x() + dx, 19.15, 1.5708 + dth);
      const Scan scan = scanWithFreeRaysAt(w, truth);
      const auto& pts = scan.points;
      const auto& free = scan.free_rays;
      EXPECT_GT(free.size(), 10u);
      auto m = matchScan(w.map(), pts, mean, cov, ScanMatchOptions{}, free);
      auto without = matchScan(w.map(), pts, mean, cov);
      ASSERT_TRUE(m.isOk() && without.isOk());
      const Eigen::Vector3d e(m->pose.x() - truth.x(), m->pose.y() - truth.y(),
                              mptp::wrapAngle(m->pose.z() - truth.z()));
      std::printf("dx %+.1f dth %+.1f: %s, error %.2f m, sigma %.2f m, %d near-best (without the free rays: %s, "
                  "%d near-best, sigma %.2f m)\n",
                  dx, dth, m->accepted ? "accepted" : "rejected", e.head<2>().norm(),
                  std::sqrt(std::max(m->covariance(0, 0), m->covariance(1, 1))), m->near_best,
                  without->accepted ? "accepted" : "rejected", without->near_best,
                  std::sqrt(std::max(without->covariance(0, 0), without->covariance(1, 1))));
      EXPECT_TRUE(m->accepted) << "dx " << dx << " dth " << dth;
      EXPECT_LT(e.head<2>().norm(), 0.2) << "dx " << dx << " dth " << dth;
      EXPECT_LT(e.dot(m->covariance.ldlt().solve(e)), 14.16);  // chi^2(3), 99.7 %
      EXPECT_LT(m->near_best, without->near_best);
    }
}

}  // namespace
}  // namespace execution
}  // namespace mptp
