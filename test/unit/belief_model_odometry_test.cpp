// Tests of belief::ModelOdometry, the odometry drawn from the planner's own
// motion model W (the data generator of the segment EKF's and the
// calibration's tests): one edge is exactly MotionModel::sample, and the
// error statistics do not depend on how often it is read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mptp/belief/model_odometry.h"
#include "mptp/belief/motion_model.h"
#include "mptp/belief/params.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {
namespace {

/// Exact unicycle integration of (v, w) over dt.
Eigen::Vector3d integrate(const Eigen::Vector3d& x, double v, double w, double dt) {
  if (std::abs(w) < 1e-12)
    return Eigen::Vector3d(x(0) + v * dt * std::cos(x(2)), x(1) + v * dt * std::sin(x(2)), x(2));
  const double th = x(2) + w * dt;
  return Eigen::Vector3d(x(0) + v / w * (std::sin(th) - std::sin(x(2))),
                         x(1) - v / w * (std::cos(th) - std::cos(x(2))), mptp::wrapAngle(th));
}

/// True poses of a rotate-translate-rotate edge, sampled every dt.
std::vector<Eigen::Vector3d> edgePoses(const Eigen::Vector3d& x0, const Eigen::Vector3d& u,
                                       double dt) {
  std::vector<Eigen::Vector3d> out{x0};
  Eigen::Vector3d x = x0;
  auto go = [&](double v, double w, double dur) {
    const int n = std::max(1, static_cast<int>(std::ceil(dur / dt)));
    for (int i = 0; i < n; ++i) {
      x = integrate(x, v, w, dur / n);
      out.push_back(x);
    }
  };
  if (u(0) != 0) go(0, u(0) > 0 ? 1.0 : -1.0, std::abs(u(0)));
  if (u(1) != 0) go(0.5, 0, u(1) / 0.5);
  if (u(2) != 0) go(0, u(2) > 0 ? 1.0 : -1.0, std::abs(u(2)));
  return out;
}

MotionNoise shippedNoise() {
  auto p = loadBeliefParams(std::string(MPTP_SOURCE_DIR) + "/config/belief.yaml");
  EXPECT_TRUE(p.isOk()) << p.status().toString();
  return p->motion;
}

TEST(ModelOdometry, OneEdgeIsExactlyTheMotionModelSampleAtAnyReadRate) {
  const MotionNoise noise = shippedNoise();
  const Eigen::Vector3d x0(3.0, -1.0, 0.4);
  const Eigen::Vector3d u(0.9, 2.5, -0.6);
  const auto poses = edgePoses(x0, u, 0.01);
  const MotionModel model(noise);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    mptp::Random rng(seed);
    const Eigen::Vector3d expected = model.sample(x0, MotionModel::controlBetween(x0, poses.back()), rng);
    for (int every : {1, 50}) {
      ModelOdometry odo(noise, ModelOdometryOptions{}, seed);
      odo.reset(x0, x0);
      for (size_t i = 1; i < poses.size(); ++i)
        if (i % every == 0 || i + 1 == poses.size()) odo.update(poses[i]);
      EXPECT_EQ(odo.segmentCount(), 1);
      EXPECT_NEAR(odo.pose()(0), expected(0), 1e-9);
      EXPECT_NEAR(odo.pose()(1), expected(1), 1e-9);
      EXPECT_NEAR(mptp::wrapAngle(odo.pose()(2) - expected(2)), 0.0, 1e-9);
    }
  }
}

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d sd = Eigen::Vector3d::Zero();
};

/// Final odometry error statistics over `runs` seeds, feeding every `every` samples.
Stats odometryErrorStats(const std::vector<Eigen::Vector3d>& poses,
                         const std::vector<size_t>& segment_starts, int every, int runs,
                         std::uint64_t first_seed) {
  const MotionNoise noise = shippedNoise();
  std::vector<Eigen::Vector3d> errors;
  for (int r = 0; r < runs; ++r) {
    ModelOdometry odo(noise, ModelOdometryOptions{}, first_seed + r);
    odo.reset(poses.front(), poses.front());
    for (size_t i = 1; i < poses.size(); ++i) {
      const bool boundary = std::find(segment_starts.begin(), segment_starts.end(), i) != segment_starts.end();
      if (boundary) {
        odo.beginSegment(poses[i]);
      } else if (i % every == 0 || i + 1 == poses.size()) {
        odo.update(poses[i]);
      }
    }
    Eigen::Vector3d e = odo.pose() - poses.back();
    e(2) = mptp::wrapAngle(e(2));
    errors.push_back(e);
  }
  Stats s;
  for (const auto& e : errors) s.mean += e / runs;
  for (const auto& e : errors) s.sd += (e - s.mean).cwiseAbs2() / (runs - 1);
  s.sd = s.sd.cwiseSqrt();
  return s;
}

TEST(ModelOdometry, ErrorStatisticsDoNotDependOnTheReadRate) {
  // Four edges (turn in place, straight) and a curved stretch, 0.01 s samples.
  Eigen::Vector3d x(1.0, 1.0, 0.0);
  std::vector<Eigen::Vector3d> poses{x};
  std::vector<size_t> starts;
  auto go = [&](double v, double w, double dur) {
    const int n = static_cast<int>(std::lround(dur / 0.01));
    for (int i = 0; i < n; ++i) poses.push_back(x = integrate(x, v, w, 0.01));
  };
  for (int k = 0; k < 4; ++k) {
    starts.push_back(poses.size());
    go(0.0, 1.0, 0.8 + 0.3 * k);
    go(0.5, 0.0, 4.0 + k);
  }
  go(0.4, 0.3, 10.0);  // curve: cut into segments automatically
  const int runs = 1500;
  const Stats fine = odometryErrorStats(poses, starts, 1, runs, 1);
  const Stats coarse = odometryErrorStats(poses, starts, 50, runs, 100001);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(fine.sd(i), 1e-3);
    // sd of an sd estimate ~ sd / sqrt(2 runs) = 1.8 %; ratio ~ 2.6 %.
    EXPECT_NEAR(coarse.sd(i) / fine.sd(i), 1.0, 0.12) << "component " << i;
    // sd of a mean estimate ~ sd / sqrt(runs); difference of two ~ 0.037 sd.
    EXPECT_NEAR(coarse.mean(i) - fine.mean(i), 0.0, 0.15 * fine.sd(i)) << "component " << i;
  }
}

}  // namespace
}  // namespace belief
}  // namespace mptp
