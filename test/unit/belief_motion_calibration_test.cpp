// Tests of the odometry-noise calibration (belief::fitMotionNoise): on
// segments drawn from the paper's motion model with known alphas, the fit's
// 99.9 % intervals hold the true alphas on a fixed seed, no systematic error
// is reported where there is none, a scale error of the odometry is reported
// as a bias of its size, and segments that cannot determine an alpha are an
// input error that says which.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "mptp/belief/motion_calibration.h"
#include "mptp/belief/motion_model.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {
namespace {

/// The i-th control of a roadmap-like run: every fifth a turn on the spot,
/// the others a turn, a straight edge of 0.3-3 m and a turn.
Eigen::Vector3d drawControl(int i, mptp::Random& rng) {
  Eigen::Vector3d u;
  if (i % 5 == 4) {
    u << rng.uniform(-mptp::kPi, mptp::kPi), 0.0, 0.0;  // on the spot
  } else {
    u << rng.uniform(-1.5, 1.5), rng.uniform(0.3, 3.0), rng.uniform(-1.5, 1.5);
  }
  return u;
}

/// Segments as a roadmap run makes them: a turn towards the next node, a
/// straight edge of 0.3-3 m, a turn at its end; and turns on the spot.
/// Odometry is drawn from the model (MotionModel::sample from the odometry's
/// own start, which is where the error accumulates), optionally with its
/// translation scaled by (1 + scale) on top.
std::vector<OdometrySegment> drawSegments(const MotionNoise& noise, int n, std::uint64_t seed,
                                          double scale = 0.0) {
  const MotionModel model(noise);
  mptp::Random rng(seed);
  std::vector<OdometrySegment> out;
  Eigen::Vector3d truth(0, 0, 0), odom(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = drawControl(i, rng);
    OdometrySegment s;
    s.truth_start = truth;
    s.odom_start = odom;
    truth = MotionModel::transition(truth, u);
    Eigen::Vector3d o = model.sample(odom, u, rng);
    if (scale != 0.0) {
      const Eigen::Vector2d d = o.head<2>() - odom.head<2>();
      o.head<2>() = odom.head<2>() + (1.0 + scale) * d;
    }
    odom = o;
    s.truth_end = truth;
    s.odom_end = odom;
    out.push_back(s);
  }
  return out;
}

TEST(MotionCalibration, RecoversKnownAlphasWithinTheir999Intervals) {
  // Orders of the shipped and the paper's values, all four distinct.
  MotionNoise truth;
  truth.alpha1 = 0.02;
  truth.alpha2 = 0.0008;
  truth.alpha3 = 0.004;
  truth.alpha4 = 0.0015;
  const auto segments = drawSegments(truth, 3000, 7);
  auto fit = fitMotionNoise(segments);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  const double t[4] = {truth.alpha1, truth.alpha2, truth.alpha3, truth.alpha4};
  for (int k = 0; k < 4; ++k) {
    const Estimate& e = fit->alpha[k];
    std::printf("alpha%d: true %.6f, fitted %.6f +- %.6f, 99.9 %% [%.6f, %.6f]\n", k + 1, t[k], e.value,
                e.stddev, e.lower, e.upper);
    EXPECT_LE(e.lower, t[k]) << "alpha" << k + 1 << " = " << e.value << " +- " << e.stddev;
    EXPECT_GE(e.upper, t[k]) << "alpha" << k + 1 << " = " << e.value << " +- " << e.stddev;
    // And the data pin it down: the interval is narrower than the value.
    EXPECT_LT(e.upper - e.lower, t[k]) << "alpha" << k + 1;
  }
  EXPECT_EQ(fit->segments, 3000);
  EXPECT_EQ(fit->turns_on_spot, 600);
  EXPECT_FALSE(fit->translation_scale_bias.excludesZero()) << fit->translation_scale_bias.value;
  EXPECT_FALSE(fit->rotation_scale_bias.excludesZero()) << fit->rotation_scale_bias.value;
}

TEST(MotionCalibration, IntervalsCoverAtTheirLevelOverSeeds) {
  // Over 40 seeds with 400 segments each, a 99.9 % interval misses alpha3 in
  // 0.04 runs on average: more than two misses (P < 1e-3) is a broken interval.
  MotionNoise truth;
  truth.alpha1 = 0.01;
  truth.alpha2 = 0.0005;
  truth.alpha3 = 0.002;
  truth.alpha4 = 0.001;
  int misses = 0;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    auto fit = fitMotionNoise(drawSegments(truth, 400, seed));
    ASSERT_TRUE(fit.isOk()) << fit.status().toString();
    misses += (fit->alpha[2].lower > truth.alpha3 || fit->alpha[2].upper < truth.alpha3) ? 1 : 0;
  }
  EXPECT_LE(misses, 2);
}

TEST(MotionCalibration, ReportsAScaleErrorAsASystematicBias) {
  MotionNoise truth;
  truth.alpha1 = 0.01;
  truth.alpha2 = 0.0005;
  truth.alpha3 = 0.0005;
  truth.alpha4 = 0.001;
  auto fit = fitMotionNoise(drawSegments(truth, 2000, 3, 0.02));
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->translation_scale_bias.excludesZero());
  EXPECT_NEAR(fit->translation_scale_bias.value, 0.02, 3.0 * fit->translation_scale_bias.stddev + 1e-3);
  EXPECT_FALSE(fit->rotation_scale_bias.excludesZero());
}

/// Runs of segments as a gyro-fused base records them: W's noise plus a
/// heading-rate bias b per run (one power-up), which turns the odometry by
/// b T over a segment of duration T (T from 0.3 m/s and 0.5 rad/s). For a
/// straight segment at constant speed the drifting heading bends the path:
/// its chord turns by b T / 2, the heading by b T.
std::vector<OdometrySegment> drawBiasedRuns(const MotionNoise& noise, int runs, int per_run, double sigma_b,
                                            std::uint64_t seed, std::vector<double>* biases) {
  const MotionModel model(noise);
  mptp::Random rng(seed);
  std::vector<OdometrySegment> out;
  for (int k = 0; k < runs; ++k) {
    const double b = sigma_b * rng.normal();
    biases->push_back(b);
    Eigen::Vector3d truth(0, 0, 0), odom(0, 0, 0);
    for (int i = 0; i < per_run; ++i) {
      const Eigen::Vector3d u = drawControl(i, rng);
      const bool on_spot = u(1) == 0.0;
      const double duration = (std::abs(u(0)) + std::abs(u(2))) / 0.5 + u(1) / 0.3;
      OdometrySegment s;
      s.truth_start = truth;
      s.odom_start = odom;
      s.duration = duration;
      s.run = 10 + k;
      truth = MotionModel::transition(truth, u);
      // W's noise on the control, then the bias's rotation of it.
      const Eigen::Vector3d noisy = model.sample(Eigen::Vector3d::Zero(), u, rng);
      Eigen::Vector3d u_odom = MotionModel::controlBetween(Eigen::Vector3d::Zero(), noisy);
      if (on_spot) u_odom = Eigen::Vector3d(mptp::wrapAngle(noisy(2)), 0.0, 0.0);
      const Eigen::Vector3d w = on_spot ? Eigen::Vector3d(1.0, 0.0, 0.0) : Eigen::Vector3d(0.5, 0.0, 0.5);
      odom = MotionModel::transition(odom, u_odom + b * duration * w);
      s.truth_end = truth;
      s.odom_end = odom;
      out.push_back(s);
    }
  }
  return out;
}

TEST(MotionCalibration, SeparatesAPerRunHeadingBiasFromW) {
  MotionNoise truth;
  truth.alpha1 = 0.0004;
  truth.alpha2 = 0.0002;
  truth.alpha3 = 0.001;
  truth.alpha4 = 0.0005;
  const double sigma_b = 0.003;  // [rad/s]: 0.5 rad of heading over a 3 min run
  std::vector<double> biases;
  const auto segments = drawBiasedRuns(truth, 8, 400, sigma_b, 21, &biases);
  auto fit = fitMotionNoise(segments);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  const double t[4] = {truth.alpha1, truth.alpha2, truth.alpha3, truth.alpha4};
  for (int k = 0; k < 4; ++k) {
    const Estimate& e = fit->alpha[k];
    std::printf("alpha%d: true %.6f, fitted %.6f, 99.9 %% [%.6f, %.6f]\n", k + 1, t[k], e.value, e.lower, e.upper);
    EXPECT_LE(e.lower, t[k]) << "alpha" << k + 1;
    EXPECT_GE(e.upper, t[k]) << "alpha" << k + 1;
  }
  ASSERT_EQ(fit->run_heading_bias.size(), 8u);
  for (size_t k = 0; k < biases.size(); ++k) {
    const RunHeadingBias& rb = fit->run_heading_bias[k];
    EXPECT_EQ(rb.run, 10 + static_cast<int>(k));
    EXPECT_EQ(rb.segments, 400);
    EXPECT_LE(rb.bias.lower, biases[k]) << "run " << k;
    EXPECT_GE(rb.bias.upper, biases[k]) << "run " << k;
  }
  const Estimate& sb = fit->heading_bias_stddev;
  std::printf("heading bias stddev: true %.5f, fitted %.5f, 99.9 %% [%.5f, %.5f]\n", sigma_b, sb.value, sb.lower,
              sb.upper);
  EXPECT_LE(sb.lower, sigma_b);
  EXPECT_GE(sb.upper, sigma_b);
  EXPECT_GT(sb.lower, 0.0);

  // A fit without the bias term pushes it into W: alpha2 (heading noise per
  // metre driven; the straight runs last longest) comes out with an interval
  // above the truth.
  MotionFitOptions plain;
  plain.fit_heading_bias = false;
  auto blind = fitMotionNoise(segments, plain);
  ASSERT_TRUE(blind.isOk());
  EXPECT_TRUE(blind->run_heading_bias.empty());
  for (int k = 0; k < 4; ++k)
    std::printf("without the bias term: alpha%d %.6f [%.6f, %.6f]\n", k + 1, blind->alpha[k].value,
                blind->alpha[k].lower, blind->alpha[k].upper);
  EXPECT_GT(blind->alpha[1].lower, truth.alpha2);
}

TEST(MotionCalibration, UndeterminedAlphasAreInputErrorsThatSayWhich) {
  MotionNoise truth;
  truth.alpha1 = 0.01;
  truth.alpha3 = 0.002;
  // Straight lines only: no rotation, so alpha1 and alpha4 are unobservable.
  std::vector<OdometrySegment> straight;
  for (int i = 0; i < 50; ++i) {
    OdometrySegment s;
    s.truth_end = Eigen::Vector3d(1.0 + 0.01 * i, 0, 0);
    s.odom_end = Eigen::Vector3d(1.0 + 0.011 * i, 0, 0);
    straight.push_back(s);
  }
  auto fit = fitMotionNoise(straight);
  ASSERT_FALSE(fit.isOk());
  EXPECT_EQ(fit.status().code(), StatusCode::kInputError);
  EXPECT_NE(fit.status().message().find("alpha1"), std::string::npos) << fit.status().message();
  EXPECT_FALSE(fitMotionNoise({}).isOk());
  std::vector<OdometrySegment> bad = drawSegments(truth, 20, 1);
  bad[3].odom_end(1) = std::nan("");
  auto nan = fitMotionNoise(bad);
  ASSERT_FALSE(nan.isOk());
  EXPECT_NE(nan.status().message().find("segment 3"), std::string::npos);
}

}  // namespace
}  // namespace belief
}  // namespace mptp
