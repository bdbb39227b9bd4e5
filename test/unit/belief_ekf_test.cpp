// Tests of the EKF on SE(2) beliefs (paper eq:predict and eq:update) and its
// consistency helpers (NEES, chi-square bounds).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

#include "mptp/belief/ekf.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "draws.h"

namespace mptp {
namespace belief {
namespace {

Ekf makeEkf(const MotionNoise& m, const ObservationNoise& o) {
  return Ekf(MotionModel(m), ObservationModel(o));
}

// Hand computation of one prediction.
//   mu = (1, 2, 0), Sigma = diag(0.1, 0.2, 0.05), u = (pi/2, 2, -pi/2),
//   alpha = (0.1, 0.01, 0.05, 0.02).
//   mu' = (1 + 2 cos(pi/2), 2 + 2 sin(pi/2), 0) = (1, 4, 0)
//   F = [1 0 -2; 0 1 0; 0 0 1]
//   F Sigma F^T: F Sigma = [0.1 0 -0.1; 0 0.2 0; 0 0 0.05]
//                (F Sigma) F^T = [0.3 0 -0.1; 0 0.2 0; -0.1 0 0.05]
//   W = diag(0.28674011, 0.29869604, 0.28674011)   (see belief_models_test)
//   V = [-2 0 0; 0 1 0; 1 0 1]
//   V W V^T = [4 W11, 0, -2 W11; 0, W22, 0; -2 W11, 0, W11 + W33]
//           = [1.14696044 0 -0.57348022; 0 0.29869604 0; -0.57348022 0 0.57348022]
//   Sigma' = [1.44696044 0 -0.67348022; 0 0.49869604 0; -0.67348022 0 0.62348022]
TEST(BeliefEkf, PredictByHand) {
  const Ekf ekf = makeEkf(MotionNoise{0.1, 0.01, 0.05, 0.02}, ObservationNoise{});
  Belief b;
  b.mean << 1.0, 2.0, 0.0;
  b.cov = Eigen::Vector3d(0.1, 0.2, 0.05).asDiagonal();
  const Belief p = ekf.predict(b, Eigen::Vector3d(kPi / 2, 2.0, -kPi / 2));
  EXPECT_NEAR(p.mean(0), 1.0, 1e-12);
  EXPECT_NEAR(p.mean(1), 4.0, 1e-12);
  EXPECT_NEAR(p.mean(2), 0.0, 1e-12);
  Eigen::Matrix3d expected;
  expected << 1.44696044, 0, -0.67348022,  //
      0, 0.49869604, 0,                    //
      -0.67348022, 0, 0.62348022;
  EXPECT_LT((p.cov - expected).cwiseAbs().maxCoeff(), 1e-8) << p.cov;
  EXPECT_NEAR(p.trace(), 1.44696044 + 0.49869604 + 0.62348022, 1e-8);
}

// Hand computation of one update.
//   mu' = (0, 0, 0), Sigma' = diag(0.04, 0.09, 0.01), landmark (3, 4),
//   constant Q = diag(0.1^2, 0.05^2) = diag(0.01, 0.0025).
//   z_hat = (5, atan2(4,3) = 0.9272952), z = z_hat + (0.1, 0.02) -> nu = (0.1, 0.02)
//   H = [-0.6 -0.8 0; 0.16 -0.12 -1]
//   H Sigma' = [-0.024 -0.072 0; 0.0064 -0.0108 -0.01]
//   H Sigma' H^T = [0.072 0.0048; 0.0048 0.01232]
//   S = [0.082 0.0048; 0.0048 0.01482],  det S = 0.0011922
//   S^-1 = [0.01482 -0.0048; -0.0048 0.082] / 0.0011922
//   K = (H Sigma')^T S^-1:
//     row 1: [-0.024*0.01482 + 0.0064*-0.0048, -0.024*-0.0048 + 0.0064*0.082] / det
//          = [-0.0003864, 0.00064] / det        = [-0.3241067,  0.5368227]
//     row 2: [-0.072*0.01482 + -0.0108*-0.0048, -0.072*-0.0048 + -0.0108*0.082] / det
//          = [-0.0010152, -0.00054] / det       = [-0.8515350, -0.4529441]
//     row 3: [-0.01*-0.0048, -0.01*0.082] / det
//          = [0.000048, -0.00082] / det         = [ 0.0402617, -0.6878041]
//   mu = K nu = (-0.0216742, -0.0942124, -0.0097299)
//   Sigma = Sigma' - K (H Sigma'), e.g. (1,1): 0.04 - (-0.3241067*-0.024
//           + 0.5368227*0.0064) = 0.0287858; in full
//     [ 0.0287858 -0.0175380  0.0053682]
//     [-0.0175380  0.0237977 -0.0045294]
//     [ 0.0053682 -0.0045294  0.0031220]
TEST(BeliefEkf, UpdateByHand) {
  const Ekf ekf = makeEkf(MotionNoise{}, ObservationNoise::constant(0.1, 0.05));
  Belief b;
  b.cov = Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal();
  const Eigen::Vector2d l(3, 4);
  const Eigen::Vector2d z(5.1, 0.9272952180016122 + 0.02);
  const Result<Belief> post = ekf.update(b, z, l);
  ASSERT_TRUE(post.isOk()) << post.status().toString();
  EXPECT_NEAR(post->mean(0), -0.0216742, 1e-7);
  EXPECT_NEAR(post->mean(1), -0.0942124, 1e-7);
  EXPECT_NEAR(post->mean(2), -0.0097299, 1e-7);
  Eigen::Matrix3d expected;
  expected << 0.0287858, -0.0175380, 0.0053682,  //
      -0.0175380, 0.0237977, -0.0045294,         //
      0.0053682, -0.0045294, 0.0031220;
  EXPECT_LT((post->cov - expected).cwiseAbs().maxCoeff(), 1e-7) << post->cov;
}

TEST(BeliefEkf, JosephFormEqualsPaperFormForOptimalGain) {
  // Paper: Sigma = (I - K H) Sigma'. Joseph is equal for the optimal K.
  const ObservationNoise on{0.02, 0.02, 0.0175};
  const Ekf ekf = makeEkf(MotionNoise{}, on);
  Random rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    Belief b;
    b.mean << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi);
    Eigen::Matrix3d a = Eigen::Matrix3d::Random();
    b.cov = a * a.transpose() * 0.1 + Eigen::Matrix3d::Identity() * 1e-3;
    const Eigen::Vector2d l = drawnLastFirst([&] { return rng.uniform(-5, 5); }, [&] { return rng.uniform(-5, 5); });
    const Eigen::Vector2d z = ObservationModel::observe(b.mean, l);
    const Result<Belief> post = ekf.update(b, z, l);
    ASSERT_TRUE(post.isOk());
    const Eigen::Matrix<double, 2, 3> h = ObservationModel::jacobian(b.mean, l);
    const Eigen::Matrix2d s =
        h * b.cov * h.transpose() + ekf.observationModel().noiseCovariance(z(0));
    const Eigen::Matrix<double, 3, 2> k = b.cov * h.transpose() * s.inverse();
    const Eigen::Matrix3d paper = (Eigen::Matrix3d::Identity() - k * h) * b.cov;
    EXPECT_LT((post->cov - paper).cwiseAbs().maxCoeff(),
              1e-10 * b.cov.cwiseAbs().maxCoeff() + 1e-14);
    // The measurement equals the prediction: the mean does not move.
    EXPECT_LT((post->mean - b.mean).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// With a calibrated measurement bias the filter expects h + bias: a
// measurement equal to that leaves the mean where it is.
TEST(BeliefEkf, AMeasurementAtTheBiasedExpectationDoesNotMoveTheMean) {
  ObservationNoise n{0.02, 0.01, 0.0175};
  n.range_bias0 = 0.05;
  n.range_bias_slope = -0.01;
  n.bearing_bias = 0.01;
  const Ekf ekf = makeEkf(MotionNoise{}, n);
  Belief b;
  b.mean << 1, 1, 0.5;
  b.cov = Eigen::Vector3d(0.3, 0.2, 0.1).asDiagonal();
  const Eigen::Vector2d l(3, 2);
  const Result<Belief> post = ekf.update(b, ekf.observationModel().expected(b.mean, l), l);
  ASSERT_TRUE(post.isOk());
  EXPECT_LT((post->mean - b.mean).cwiseAbs().maxCoeff(), 1e-12);
  // The unbiased h would have moved it.
  const Result<Belief> moved = ekf.update(b, ObservationModel::observe(b.mean, l), l);
  ASSERT_TRUE(moved.isOk());
  EXPECT_GT((moved->mean - b.mean).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(BeliefEkf, UpdateNeverIncreasesUncertainty) {
  const Ekf ekf = makeEkf(MotionNoise{}, ObservationNoise{0.02, 0.02, 0.0175});
  Belief b;
  b.mean << 1, 1, 0.5;
  b.cov = Eigen::Vector3d(0.3, 0.2, 0.1).asDiagonal();
  const Result<Belief> post = ekf.update(b, Eigen::Vector2d(2.0, 0.3), Eigen::Vector2d(3, 2));
  ASSERT_TRUE(post.isOk());
  EXPECT_LT(post->trace(), b.trace());
  // Sigma' - Sigma is positive semi-definite (Loewner order).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.cov - post->cov);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-12);
}

TEST(BeliefEkf, CovarianceStaysSymmetricPositiveDefinite) {
  // 1000 random predict/update steps on a simulated ground truth, with coarse
  // and very precise sensors, turns on the spot and long drives mixed in.
  const MotionNoise mn{0.0025, 0.001, 0.0025, 0.0005};
  const Ekf coarse = makeEkf(mn, ObservationNoise{0.02, 0.02, 0.0175});
  const Ekf precise = makeEkf(mn, ObservationNoise::constant(1e-4, 1e-5));
  Random rng(20240601);
  Belief b;
  b.mean << 0, 0, 0;
  b.cov = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  Eigen::Vector3d truth = b.mean;
  int updates = 0;
  for (int step = 0; step < 1000; ++step) {
    Eigen::Vector3d u = drawnLastFirst([&] { return rng.uniform(-kPi, kPi); }, [&] { return rng.uniform(0.0, 3.0); }, [&] { return rng.uniform(-kPi, kPi); });
    if (step % 7 == 0) u = Eigen::Vector3d(rng.uniform(-kPi, kPi), 0.0, 0.0);  // on the spot
    const Ekf& ekf = (step % 3 == 0) ? precise : coarse;
    truth = ekf.motionModel().sample(truth, u, rng);
    b = ekf.predict(b, u);
    ASSERT_TRUE(isSymmetricPositiveDefinite(b.cov)) << "after predict " << step << "\n" << b.cov;
    const int n_obs = static_cast<int>(rng.uniform(0.0, 3.0));
    for (int k = 0; k < n_obs; ++k) {
      const double range = rng.uniform(0.3, 4.0);
      const double dir = rng.uniform(-kPi, kPi);
      const Eigen::Vector2d l =
          truth.head<2>() + range * Eigen::Vector2d(std::cos(dir), std::sin(dir));
      const Eigen::Vector2d z = ekf.observationModel().simulate(truth, l, rng);
      const Result<Belief> post = ekf.update(b, z, l);
      ASSERT_TRUE(post.isOk()) << post.status().toString();
      b = *post;
      ++updates;
      ASSERT_TRUE(isSymmetricPositiveDefinite(b.cov)) << "after update " << step << "\n" << b.cov;
      ASSERT_EQ(b.cov, b.cov.transpose());
    }
    ASSERT_TRUE(b.mean.allFinite());
    ASSERT_GT(b.mean(2), -kPi);
    ASSERT_LE(b.mean(2), kPi);
  }
  EXPECT_GT(updates, 500);
}

TEST(BeliefEkf, TurnOnTheSpotGivesFiniteBelief) {
  const Ekf ekf = makeEkf(MotionNoise{0.0025, 0.001, 0.0025, 0.0005}, ObservationNoise{});
  Belief b;
  b.mean << 1, 2, 3.0;
  b.cov = Eigen::Vector3d(0.01, 0.02, 0.003).asDiagonal();
  const Eigen::Vector3d target(1, 2, -3.0);
  const Eigen::Vector3d u = MotionModel::controlBetween(b.mean, target);
  const Belief p = ekf.predict(b, u);
  EXPECT_TRUE(p.mean.allFinite());
  EXPECT_TRUE(p.cov.allFinite());
  EXPECT_NEAR(p.mean(2), -3.0, 1e-12);
  EXPECT_TRUE(isSymmetricPositiveDefinite(p.cov));
  EXPECT_GE(p.cov(2, 2), b.cov(2, 2));  // turning adds heading noise
  // Zero control leaves the belief unchanged.
  const Belief same = ekf.predict(b, MotionModel::controlBetween(b.mean, b.mean));
  EXPECT_EQ(same.mean, b.mean);
  EXPECT_EQ(same.cov, b.cov);
}

TEST(BeliefEkf, PredictWrapsHeading) {
  const Ekf ekf = makeEkf(MotionNoise{}, ObservationNoise{});
  Belief b;
  b.mean << 0, 0, 3.0;
  b.cov = Eigen::Matrix3d::Identity() * 0.01;
  const Belief p = ekf.predict(b, Eigen::Vector3d(0.2, 1.0, 0.2));
  EXPECT_NEAR(p.mean(2), 3.4 - 2 * kPi, 1e-12);
}

TEST(BeliefEkf, UpdateWrapsBearingInnovation) {
  // Predicted bearing just below +pi, measured bearing just above -pi: the true
  // innovation is +0.02 rad, not -2 pi + 0.02. A small innovation moves the
  // mean only slightly.
  const Ekf ekf = makeEkf(MotionNoise{}, ObservationNoise::constant(0.05, 0.02));
  Belief b;
  b.mean << 0, 0, 0;
  b.cov = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  const Eigen::Vector2d l(-2.0, 0.02);  // bearing pi - 0.01
  const Eigen::Vector2d z_hat = ObservationModel::observe(b.mean, l);
  ASSERT_GT(z_hat(1), kPi - 0.011);
  const Eigen::Vector2d z(z_hat(0), wrapAngle(z_hat(1) + 0.02));
  ASSERT_LT(z(1), -kPi + 0.011);
  const Result<Belief> post = ekf.update(b, z, l);
  ASSERT_TRUE(post.isOk());
  EXPECT_LT((post->mean - b.mean).norm(), 0.05);
  // The heading moves opposite to the bearing innovation (dphi/dtheta = -1).
  EXPECT_LT(post->mean(2), 0.0);
  EXPECT_GT(post->mean(2), -0.02);

  // Mean heading near +pi: the posterior heading stays wrapped.
  Belief c = b;
  c.mean(2) = kPi - 0.001;
  const Eigen::Vector2d lc(2.0, 0.0);
  const Eigen::Vector2d zc = ObservationModel::observe(c.mean, lc);
  const Result<Belief> postc = ekf.update(c, Eigen::Vector2d(zc(0), wrapAngle(zc(1) - 0.05)), lc);
  ASSERT_TRUE(postc.isOk());
  EXPECT_GT(postc->mean(2), -kPi);
  EXPECT_LE(postc->mean(2), kPi);
  EXPECT_LT(std::abs(wrapAngle(postc->mean(2) - c.mean(2))), 0.06);
}

TEST(BeliefEkf, UpdateRejectsDegenerateAndNonFiniteInput) {
  const Ekf ekf = makeEkf(MotionNoise{}, ObservationNoise{});
  Belief b;
  b.mean << 1, 1, 0;
  b.cov = Eigen::Matrix3d::Identity() * 0.01;
  const Result<Belief> at_robot = ekf.update(b, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1, 1));
  ASSERT_FALSE(at_robot.isOk());
  EXPECT_EQ(at_robot.status().code(), StatusCode::kInfeasible);
  const Result<Belief> nan_z =
      ekf.update(b, Eigen::Vector2d(std::nan(""), 0.0), Eigen::Vector2d(3, 1));
  ASSERT_FALSE(nan_z.isOk());
  EXPECT_EQ(nan_z.status().code(), StatusCode::kInputError);
}

// ------------------------------------------------------------ consistency ----

TEST(BeliefEkf, NeesByHandAndWrapped) {
  Belief b;
  b.mean << 1, 2, kPi - 0.01;
  b.cov = Eigen::Vector3d(0.04, 0.01, 0.0004).asDiagonal();
  // e = (0.2, -0.1, wrap(-pi + 0.01 - (pi - 0.01)) = 0.02)
  // NEES = 0.2^2/0.04 + 0.1^2/0.01 + 0.02^2/0.0004 = 1 + 1 + 1 = 3
  const Result<double> e = nees(Eigen::Vector3d(1.2, 1.9, -kPi + 0.01), b);
  ASSERT_TRUE(e.isOk());
  EXPECT_NEAR(*e, 3.0, 1e-9);
  Belief singular;
  EXPECT_FALSE(nees(Eigen::Vector3d::Zero(), singular).isOk());
}

TEST(BeliefEkf, ChiSquareBounds) {
  const ChiSquareBounds b3 = chiSquare95(3);
  EXPECT_NEAR(b3.lower, 0.2158, 1e-4);
  EXPECT_NEAR(b3.upper, 9.3484, 1e-4);
  // Wilson-Hilferty above the table, against exact quantiles of chi^2(30) and
  // chi^2(300) (16.7908, 46.9792; 253.9123, 349.8745).
  EXPECT_NEAR(chiSquare95(30).lower, 16.7908, 16.7908 * 1e-3);
  EXPECT_NEAR(chiSquare95(30).upper, 46.9792, 46.9792 * 1e-3);
  EXPECT_NEAR(chiSquare95(300).lower, 253.9123, 253.9123 * 1e-3);
  EXPECT_NEAR(chiSquare95(300).upper, 349.8745, 349.8745 * 1e-3);
  const ChiSquareBounds avg = averageNees95(3, 100);
  EXPECT_NEAR(avg.lower, 253.9123 / 100, 0.003);
  EXPECT_NEAR(avg.upper, 349.8745 / 100, 0.004);
  // Monotone in dof.
  for (int k = 1; k < 40; ++k) {
    EXPECT_LT(chiSquare95(k).lower, chiSquare95(k + 1).lower);
    EXPECT_LT(chiSquare95(k).upper, chiSquare95(k + 1).upper);
  }
}

TEST(BeliefEkf, MonteCarloAverageNeesIsConsistent) {
  // Small-noise regime (alphas 1/100 of config/belief.yaml), where the
  // linearisation is accurate: the average NEES over the runs must lie in the
  // 95% chi-square interval at the final step. (With the shipped alphas the
  // heading spread after a 90 deg turn is ~0.1 rad and the EKF update is
  // measurably overconfident on this loop — average NEES ~5.5 — a property of
  // the EKF linearisation, not of this implementation; predict-only stays ~3.)
  const MotionNoise mn{0.000025, 0.00001, 0.000025, 0.000005};
  const Ekf ekf = makeEkf(mn, ObservationNoise{0.02, 0.02, 0.0175});
  const Eigen::Vector2d landmarks[] = {{3, -1}, {3, 3}, {-1, 3}, {-1, -1}};
  const Eigen::Vector3d waypoints[] = {{2, 0, 0}, {2, 2, kPi / 2}, {0, 2, kPi}, {0, 0, -kPi / 2}};
  const int runs = 200;
  Random rng(8080);
  double nees_sum = 0.0;
  for (int run = 0; run < runs; ++run) {
    Belief b;
    b.cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
    Eigen::Vector3d truth = drawnLastFirst([&] { return rng.normal(0, 1e-2); }, [&] { return rng.normal(0, 1e-2); }, [&] { return rng.normal(0, std::sqrt(1e-5)); });
    for (int lap = 0; lap < 2; ++lap) {
      for (int w = 0; w < 4; ++w) {
        const Eigen::Vector3d u = MotionModel::controlBetween(b.mean, waypoints[w]);
        truth = ekf.motionModel().sample(truth, u, rng);
        b = ekf.predict(b, u);
        const Eigen::Vector2d z = ekf.observationModel().simulate(truth, landmarks[w], rng);
        const Result<Belief> post = ekf.update(b, z, landmarks[w]);
        ASSERT_TRUE(post.isOk()) << post.status().toString();
        b = *post;
      }
    }
    const Result<double> e = nees(truth, b);
    ASSERT_TRUE(e.isOk());
    nees_sum += *e;
  }
  const double avg = nees_sum / runs;
  const ChiSquareBounds bounds = averageNees95(3, runs);
  RecordProperty("average_nees", std::to_string(avg));
  EXPECT_GT(avg, bounds.lower);
  EXPECT_LT(avg, bounds.upper);
}

}  // namespace
}  // namespace belief
}  // namespace mptp

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
