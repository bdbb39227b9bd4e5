// Tests of the belief module's motion and observation models (paper, Sec.
// "Motion and Sensor Model"), the angle helpers and the seeded RNG.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <vector>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "draws.h"

namespace mptp {
namespace belief {
namespace {

constexpr double kEps = 1e-12;

MotionNoise testNoise() { return MotionNoise{0.1, 0.01, 0.05, 0.02}; }

Eigen::Vector3d randomPose(Random& rng) {
  return drawnLastFirst([&] { return rng.uniform(-10, 10); }, [&] { return rng.uniform(-10, 10); }, [&] { return rng.uniform(-kPi, kPi); });
}

Eigen::Vector3d randomControl(Random& rng) {
  return drawnLastFirst([&] { return rng.uniform(-kPi, kPi); }, [&] { return rng.uniform(0.0, 5.0); }, [&] { return rng.uniform(-kPi, kPi); });
}

/// Difference of two poses/measurements with the angle component wrapped.
Eigen::Vector3d poseDiff(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Vector3d d = a - b;
  d(2) = wrapAngle(d(2));
  return d;
}

// ---------------------------------------------------------------- angles ----

TEST(BeliefAngles, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);  // (-pi, pi]: -pi maps to +pi
  EXPECT_NEAR(wrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2.0 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-6.0), -6.0 + 2.0 * kPi, 1e-12);
  const double big = wrapAngle(1e10);
  EXPECT_GT(big, -kPi);
  EXPECT_LE(big, kPi);
}

// ---------------------------------------------------------------- random ----

TEST(BeliefRandom, SameSeedSameSequence) {
  Random a(7);
  Random b(7);
  Random c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs = differs || x != c.normal();
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.seed(), 7u);
}

TEST(BeliefRandom, NormalMoments) {
  Random rng(123);
  const int n = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(2.0, 3.0);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 5.0 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(var, 9.0, 9.0 * 0.02);
  EXPECT_EQ(rng.normal(1.5, 0.0), 1.5);
}

TEST(BeliefRandom, UniformInRange) {
  Random rng(5);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
  }
}

// ---------------------------------------------------------- motion model ----

// Hand computation: x = (1, 2, 0), u = (pi/2, 2, -pi/2):
//   heading theta + drot1 = pi/2, cos = 0, sin = 1
//   x' = 1 + 2*0 = 1, y' = 2 + 2*1 = 4, theta' = 0 + pi/2 - pi/2 = 0.
//   F = [1 0 -2*sin = -2; 0 1 2*cos = 0; 0 0 1]
//   V = [-2*sin = -2, cos = 0, 0; 2*cos = 0, sin = 1, 0; 1 0 1]
TEST(BeliefMotionModel, TransitionAndJacobiansByHand) {
  const Eigen::Vector3d x(1.0, 2.0, 0.0);
  const Eigen::Vector3d u(kPi / 2, 2.0, -kPi / 2);
  const Eigen::Vector3d xn = MotionModel::transition(x, u);
  EXPECT_NEAR(xn(0), 1.0, kEps);
  EXPECT_NEAR(xn(1), 4.0, kEps);
  EXPECT_NEAR(xn(2), 0.0, kEps);

  Eigen::Matrix3d f_expected;
  f_expected << 1, 0, -2, 0, 1, 0, 0, 0, 1;
  EXPECT_TRUE(MotionModel::stateJacobian(x, u).isApprox(f_expected, 1e-12));
  Eigen::Matrix3d v_expected;
  v_expected << -2, 0, 0, 0, 1, 0, 1, 0, 1;
  EXPECT_LT((MotionModel::controlJacobian(x, u) - v_expected).cwiseAbs().maxCoeff(), kEps);
}

// Hand computation with alpha = (0.1, 0.01, 0.05, 0.02), u = (pi/2, 2, -pi/2),
// (pi/2)^2 = 2.4674011:
//   W11 = 0.1*2.4674011 + 0.01*4          = 0.28674011
//   W22 = 0.05*4 + 0.02*(2.4674011*2)      = 0.29869604
//   W33 = 0.01*4 + 0.1*2.4674011          = 0.28674011
TEST(BeliefMotionModel, ControlNoiseAsPrintedInPaper) {
  const MotionModel model(testNoise());
  const Eigen::Matrix3d w = model.controlNoise(Eigen::Vector3d(kPi / 2, 2.0, -kPi / 2));
  EXPECT_NEAR(w(0, 0), 0.28674011, 1e-8);
  EXPECT_NEAR(w(1, 1), 0.29869604, 1e-8);
  EXPECT_NEAR(w(2, 2), 0.28674011, 1e-8);
  EXPECT_EQ(w(0, 1), 0.0);
  EXPECT_EQ(w(0, 2), 0.0);
  EXPECT_EQ(w(1, 2), 0.0);

  // Each alpha lands where the paper prints it (unit alphas, one at a time),
  // with u = (1, 2, 3): drot1^2 = 1, dtrans^2 = 4, drot2^2 = 9.
  const Eigen::Vector3d u(1.0, 2.0, 3.0);
  EXPECT_TRUE(MotionModel(MotionNoise{1, 0, 0, 0})
                  .controlNoise(u)
                  .diagonal()
                  .isApprox(Eigen::Vector3d(1, 0, 9)));
  EXPECT_TRUE(MotionModel(MotionNoise{0, 1, 0, 0})
                  .controlNoise(u)
                  .diagonal()
                  .isApprox(Eigen::Vector3d(4, 0, 4)));
  EXPECT_TRUE(MotionModel(MotionNoise{0, 0, 1, 0})
                  .controlNoise(u)
                  .diagonal()
                  .isApprox(Eigen::Vector3d(0, 4, 0)));
  EXPECT_TRUE(MotionModel(MotionNoise{0, 0, 0, 1})
                  .controlNoise(u)
                  .diagonal()
                  .isApprox(Eigen::Vector3d(0, 10, 0)));
}

TEST(BeliefMotionModel, ProcessNoiseIsVWVt) {
  const MotionModel model(testNoise());
  Random rng(11);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d x = randomPose(rng);
    const Eigen::Vector3d u = randomControl(rng);
    const Eigen::Matrix3d v = MotionModel::controlJacobian(x, u);
    const Eigen::Matrix3d r = v * model.controlNoise(u) * v.transpose();
    EXPECT_LT((model.processNoise(x, u) - r).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// The heading-rate bias as per-control noise (what the planner's Ekf adds):
// duration at the nominal speeds, sigma_b^2 T^2 w w^T with w = (1/2, 0, 1/2)
// for a straight control and (1, 0, 0) on the spot; none without a bias.
TEST(BeliefMotionModel, BiasNoiseGrowsWithTheControlsDuration) {
  MotionNoise n{0.01, 0.001, 0.002, 0.001};
  EXPECT_EQ(MotionModel(n).biasNoise(Eigen::Vector3d(0.5, 2.0, -0.3)), Eigen::Matrix3d::Zero());
  n.heading_bias_stddev = 0.002;
  n.nominal_linear_speed = 0.4;
  n.nominal_angular_speed = 1.2;
  const MotionModel m(n);
  const Eigen::Vector3d u(0.6, 2.0, -0.6);
  const double t = 1.2 / 1.2 + 2.0 / 0.4;  // 6 s
  EXPECT_DOUBLE_EQ(m.controlDuration(u), t);
  const Eigen::Matrix3d b = m.biasNoise(u);
  const double v = 0.002 * 0.002 * t * t;
  EXPECT_NEAR(b(0, 0), 0.25 * v, 1e-15);
  EXPECT_NEAR(b(0, 2), 0.25 * v, 1e-15);
  EXPECT_NEAR(b(2, 2), 0.25 * v, 1e-15);
  EXPECT_DOUBLE_EQ(b(1, 1), 0.0);
  // The heading's variance over the control: (1 1) of b on (rot1, rot2) = sigma_b^2 T^2.
  EXPECT_NEAR(b(0, 0) + 2 * b(0, 2) + b(2, 2), v, 1e-15);
  const Eigen::Matrix3d spot = m.biasNoise(Eigen::Vector3d(1.2, 0.0, 0.0));
  EXPECT_NEAR(spot(0, 0), 0.002 * 0.002 * 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(spot(2, 2), 0.0);
  // processNoise includes it.
  const Eigen::Vector3d x(1.0, 2.0, 0.3);
  const Eigen::Matrix3d vj = MotionModel::controlJacobian(x, u);
  EXPECT_LT((m.processNoise(x, u) - vj * (m.controlNoise(u) + b) * vj.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

// A calibrated measurement bias: expected = h + bias(r), its Jacobian scaled
// by (1 + slope) in range; simulate draws around it.
TEST(BeliefObservationModel, ExpectedMeasurementCarriesTheCalibratedBias) {
  ObservationNoise n{0.01, 0.0, 0.001};
  n.range_bias0 = 0.01;
  n.range_bias_slope = -0.005;
  n.bearing_bias = 0.002;
  const ObservationModel m(n);
  const Eigen::Vector3d x(0.0, 0.0, 0.0);
  const Eigen::Vector2d l(3.0, 4.0);
  const Eigen::Vector2d h = ObservationModel::observe(x, l);
  const Eigen::Vector2d e = m.expected(x, l);
  EXPECT_NEAR(e(0), 5.0 + 0.01 - 0.005 * 5.0, 1e-12);
  EXPECT_NEAR(e(1), h(1) + 0.002, 1e-12);
  const Eigen::Matrix<double, 2, 3> j = m.expectedJacobian(x, l);
  const Eigen::Matrix<double, 2, 3> h0 = ObservationModel::jacobian(x, l);
  EXPECT_TRUE(j.row(0).isApprox((1.0 - 0.005) * h0.row(0)));
  EXPECT_TRUE(j.row(1).isApprox(h0.row(1)));
  Random rng(3);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i = 0; i < 4000; ++i) mean += m.simulate(x, l, rng) / 4000.0;
  EXPECT_NEAR(mean(0), e(0), 4.0 * 0.01 / std::sqrt(4000.0));
  EXPECT_NEAR(mean(1), e(1), 4.0 * 0.001 / std::sqrt(4000.0));
}

// The viewing-angle term: sigma_r(r) times the table at |psi| (interpolated,
// the last value beyond), only where the tag's facing is given.
TEST(BeliefObservationModel, RangeBiasByViewingAngle) {
  ObservationNoise n{0.01, 0.002, 0.001};
  n.range_bias_by_viewing = {-1.0, -0.4, 0.2};
  n.range_bias_viewing_step = 0.1;
  EXPECT_DOUBLE_EQ(n.viewingBias(0.0), -1.0);
  EXPECT_NEAR(n.viewingBias(-0.05), -0.7, 1e-12);
  EXPECT_NEAR(n.viewingBias(0.15), -0.1, 1e-12);
  EXPECT_DOUBLE_EQ(n.viewingBias(1.0), 0.2);
  const ObservationModel m(n);
  const Eigen::Vector3d x(0.0, 0.0, 0.0);
  const Eigen::Vector2d l(3.0, 0.0);
  // The tag faces the robot (yaw pi): psi = 0.
  EXPECT_NEAR(m.expected(x, l, kPi)(0), 3.0 - (0.01 + 0.002 * 3.0), 1e-12);
  EXPECT_NEAR(m.expected(x, l)(0), 3.0, 1e-12);
  EXPECT_NEAR(m.expected(x, l, std::numeric_limits<double>::quiet_NaN())(0), 3.0, 1e-12);
}

// A bias cubic and a sigma quadratic in range: expected's Jacobian is its
// central difference, and Q grows like r^2.
TEST(BeliefObservationModel, QuadraticRangeBiasAndNoise) {
  ObservationNoise n{0.01, 0.002, 0.001};
  n.k_r2 = 0.003;
  n.range_bias0 = 0.004;
  n.range_bias_slope = -0.005;
  n.range_bias_quadratic = -0.004;
  n.range_bias_cubic = -0.0005;
  const ObservationModel m(n);
  EXPECT_NEAR(std::sqrt(m.noiseCovariance(4.0)(0, 0)), 0.01 + 0.002 * 4.0 + 0.003 * 16.0, 1e-12);
  Random rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x = randomPose(rng);
    const Eigen::Vector2d l = drawnLastFirst([&] { return rng.uniform(-6.0, 6.0); }, [&] { return rng.uniform(-6.0, 6.0); });
    const double r = (l - x.head<2>()).norm();
    EXPECT_NEAR(m.expected(x, l)(0), r + 0.004 - 0.005 * r - 0.004 * r * r - 0.0005 * r * r * r, 1e-12);
    const Eigen::Matrix<double, 2, 3> j = m.expectedJacobian(x, l);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * 1e-6;
      Eigen::Vector2d diff = m.expected(x + d, l) - m.expected(x - d, l);
      diff(1) = wrapAngle(diff(1));
      EXPECT_NEAR(j(0, k), diff(0) / 2e-6, 1e-6) << trial << " " << k;
      EXPECT_NEAR(j(1, k), diff(1) / 2e-6, 1e-6) << trial << " " << k;
    }
  }
}

TEST(BeliefMotionModel, JacobiansMatchCentralDifferences) {
  Random rng(2024);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x = randomPose(rng);
    const Eigen::Vector3d u = randomControl(rng);
    Eigen::Matrix3d f_num;
    Eigen::Matrix3d v_num;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(j) * h;
      f_num.col(j) =
          poseDiff(MotionModel::transition(x + e, u), MotionModel::transition(x - e, u)) / (2 * h);
      v_num.col(j) =
          poseDiff(MotionModel::transition(x, u + e), MotionModel::transition(x, u - e)) / (2 * h);
    }
    EXPECT_LT((MotionModel::stateJacobian(x, u) - f_num).cwiseAbs().maxCoeff(), 1e-6)
        << "trial " << trial;
    EXPECT_LT((MotionModel::controlJacobian(x, u) - v_num).cwiseAbs().maxCoeff(), 1e-6)
        << "trial " << trial;
  }
}

TEST(BeliefMotionModel, TransitionWrapsHeading) {
  const Eigen::Vector3d xn =
      MotionModel::transition(Eigen::Vector3d(0, 0, 3.0), Eigen::Vector3d(0.2, 1.0, 0.2));
  EXPECT_NEAR(xn(2), 3.4 - 2 * kPi, kEps);
  EXPECT_NEAR(xn(0), std::cos(3.2), kEps);
  EXPECT_NEAR(xn(1), std::sin(3.2), kEps);
}

TEST(BeliefMotionModel, ControlBetweenReachesTarget) {
  Random rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = randomPose(rng);
    const Eigen::Vector3d b = randomPose(rng);
    const Eigen::Vector3d u = MotionModel::controlBetween(a, b);
    EXPECT_GE(u(1), 0.0);
    EXPECT_GT(u(0), -kPi);
    EXPECT_LE(u(0), kPi);
    EXPECT_GT(u(2), -kPi);
    EXPECT_LE(u(2), kPi);
    EXPECT_NEAR(u(1), (b - a).head<2>().norm(), 1e-12);
    EXPECT_LT(poseDiff(MotionModel::transition(a, u), b).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(BeliefMotionModel, ControlBetweenByHand) {
  // a = (0,0,0) to b = (0,1,0): turn left pi/2, drive 1, turn right pi/2.
  const Eigen::Vector3d u =
      MotionModel::controlBetween(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0));
  EXPECT_NEAR(u(0), kPi / 2, kEps);
  EXPECT_NEAR(u(1), 1.0, kEps);
  EXPECT_NEAR(u(2), -kPi / 2, kEps);
  // Target straight behind: turn by pi (not -pi), drive, turn back.
  const Eigen::Vector3d back =
      MotionModel::controlBetween(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-2, 0, 0));
  EXPECT_NEAR(std::abs(back(0)), kPi, kEps);
  EXPECT_NEAR(back(1), 2.0, kEps);
  EXPECT_NEAR(std::abs(back(2)), kPi, kEps);
}

TEST(BeliefMotionModel, TurnOnTheSpotIsFinite) {
  const Eigen::Vector3d a(1.0, 2.0, 3.0);
  const Eigen::Vector3d b(1.0, 2.0, -3.0);  // +0.283 rad across the +-pi cut
  const Eigen::Vector3d u = MotionModel::controlBetween(a, b);
  EXPECT_NEAR(u(0), 2 * kPi - 6.0, kEps);
  EXPECT_EQ(u(1), 0.0);
  EXPECT_EQ(u(2), 0.0);
  EXPECT_LT(poseDiff(MotionModel::transition(a, u), b).cwiseAbs().maxCoeff(), 1e-12);

  // Sub-threshold translation counts as a turn on the spot as well.
  const Eigen::Vector3d tiny = MotionModel::controlBetween(a, a + Eigen::Vector3d(1e-12, 0, 0.5));
  EXPECT_NEAR(tiny(0), 0.5, kEps);
  EXPECT_EQ(tiny(1), 0.0);
  EXPECT_EQ(tiny(2), 0.0);

  // Identical poses: zero control, zero noise.
  const MotionModel model(testNoise());
  const Eigen::Vector3d zero = MotionModel::controlBetween(a, a);
  EXPECT_EQ(zero, Eigen::Vector3d::Zero());
  EXPECT_EQ(model.processNoise(a, zero), Eigen::Matrix3d::Zero());

  EXPECT_TRUE(model.processNoise(a, u).allFinite());
  EXPECT_TRUE(MotionModel::stateJacobian(a, u).isIdentity());
  Random rng(3);
  EXPECT_TRUE(model.sample(a, u, rng).allFinite());
}

TEST(BeliefMotionModel, SampleWithoutNoiseIsTransition) {
  const MotionModel model(MotionNoise{});
  Random rng(1);
  const Eigen::Vector3d x(1, -1, 0.3);
  const Eigen::Vector3d u(0.4, 2.0, -0.2);
  EXPECT_EQ(model.sample(x, u, rng), MotionModel::transition(x, u));
}

TEST(BeliefMotionModel, SampleSpreadMatchesLinearisedNoise) {
  // Small-noise regime (the shipped alphas), so V W V^T is accurate to first order.
  const MotionModel model(MotionNoise{0.0025, 0.001, 0.0025, 0.0005});
  Random rng(4242);
  const Eigen::Vector3d x(1.0, 2.0, 0.3);
  const Eigen::Vector3d u(0.4, 2.0, -0.2);
  const Eigen::Vector3d nominal = MotionModel::transition(x, u);
  const int n = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = poseDiff(model.sample(x, u, rng), nominal);
    sum += d;
    sum_sq += d * d.transpose();
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = sum_sq / n - mean * mean.transpose();
  const Eigen::Matrix3d r = model.processNoise(x, u);
  for (int i = 0; i < 3; ++i) {
    // Mean offset within a few standard errors (plus second-order bias).
    EXPECT_LT(std::abs(mean(i)), 5.0 * std::sqrt(r(i, i) / n) + 0.01 * std::sqrt(r(i, i)));
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(cov(i, j), r(i, j), 0.05 * std::sqrt(r(i, i) * r(j, j)))
          << "entry " << i << "," << j;
    }
  }
}

// ----------------------------------------------------- observation model ----

// Hand computation: x = (0, 0, 0), l = (3, 4): r = 5, phi = atan2(4, 3) = 0.9272952.
//   H = [-3/5 -4/5 0; 4/25 -3/25 -1] = [-0.6 -0.8 0; 0.16 -0.12 -1]
TEST(BeliefObservationModel, ObserveAndJacobianByHand) {
  const Eigen::Vector3d x(0, 0, 0);
  const Eigen::Vector2d l(3, 4);
  const Eigen::Vector2d z = ObservationModel::observe(x, l);
  EXPECT_NEAR(z(0), 5.0, kEps);
  EXPECT_NEAR(z(1), 0.9272952180016122, kEps);
  Eigen::Matrix<double, 2, 3> h_expected;
  h_expected << -0.6, -0.8, 0, 0.16, -0.12, -1;
  EXPECT_LT((ObservationModel::jacobian(x, l) - h_expected).cwiseAbs().maxCoeff(), kEps);

  // Robot at (1, 1) facing +y; landmark at (1, 3) is straight ahead, 2 m.
  const Eigen::Vector2d ahead =
      ObservationModel::observe(Eigen::Vector3d(1, 1, kPi / 2), Eigen::Vector2d(1, 3));
  EXPECT_NEAR(ahead(0), 2.0, kEps);
  EXPECT_NEAR(ahead(1), 0.0, kEps);
}

TEST(BeliefObservationModel, BearingWrapsAcrossPi) {
  // Robot heading 3.0 rad, landmark in world direction -3.0 rad: the bearing is
  // wrap(-3.0 - 3.0) = 2 pi - 6 = +0.283 rad (to the left), not -6.0.
  const Eigen::Vector2d l(std::cos(-3.0), std::sin(-3.0));
  const Eigen::Vector2d z = ObservationModel::observe(Eigen::Vector3d(0, 0, 3.0), l);
  EXPECT_NEAR(z(1), 2 * kPi - 6.0, 1e-12);
  // And the mirror case: heading -3.0, landmark at +3.0 -> -0.283 rad.
  const Eigen::Vector2d l2(std::cos(3.0), std::sin(3.0));
  EXPECT_NEAR(ObservationModel::observe(Eigen::Vector3d(0, 0, -3.0), l2)(1), 6.0 - 2 * kPi, 1e-12);
  // Landmark straight behind: bearing is +pi (the (-pi, pi] convention).
  EXPECT_NEAR(ObservationModel::observe(Eigen::Vector3d(0, 0, 0), Eigen::Vector2d(-1, 0))(1), kPi,
              1e-12);
}

TEST(BeliefObservationModel, JacobianMatchesCentralDifferences) {
  Random rng(77);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x = randomPose(rng);
    Eigen::Vector2d l = drawnLastFirst([&] { return rng.uniform(-10, 10); }, [&] { return rng.uniform(-10, 10); });
    if ((l - x.head<2>()).norm() < 0.5) l(0) += 1.0;
    Eigen::Matrix<double, 2, 3> h_num;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(j) * h;
      Eigen::Vector2d d = ObservationModel::observe(x + e, l) - ObservationModel::observe(x - e, l);
      d(1) = wrapAngle(d(1));
      h_num.col(j) = d / (2 * h);
    }
    EXPECT_LT((ObservationModel::jacobian(x, l) - h_num).cwiseAbs().maxCoeff(), 1e-6)
        << "trial " << trial;
  }
}

TEST(BeliefObservationModel, DegenerateGeometryIsGuarded) {
  const Eigen::Vector3d x(2.0, 3.0, 1.0);
  const Eigen::Vector2d l(2.0, 3.0);
  EXPECT_TRUE(ObservationModel::isDegenerate(x, l));
  EXPECT_FALSE(ObservationModel::isDegenerate(x, Eigen::Vector2d(2.1, 3.0)));
  EXPECT_TRUE(ObservationModel::observe(x, l).allFinite());
  EXPECT_TRUE(ObservationModel::jacobian(x, l).allFinite());
  Random rng(1);
  const ObservationModel model(ObservationNoise{0.02, 0.02, 0.0175});
  EXPECT_TRUE(model.simulate(x, l, rng).allFinite());
}

TEST(BeliefObservationModel, NoiseCovarianceGrowsWithRangeOrIsConstant) {
  const ObservationModel growing(ObservationNoise{0.02, 0.02, 0.0175});
  const Eigen::Matrix2d q = growing.noiseCovariance(3.0);  // sigma_r = 0.02 + 0.06 = 0.08
  EXPECT_NEAR(q(0, 0), 0.0064, 1e-15);
  EXPECT_NEAR(q(1, 1), 0.0175 * 0.0175, 1e-15);
  EXPECT_EQ(q(0, 1), 0.0);
  EXPECT_EQ(q(1, 0), 0.0);
  EXPECT_LT(growing.noiseCovariance(1.0)(0, 0), q(0, 0));

  const ObservationModel constant(ObservationNoise::constant(0.1, 0.05));
  EXPECT_EQ(constant.noiseCovariance(0.5), constant.noiseCovariance(50.0));
  EXPECT_NEAR(constant.noiseCovariance(7.0)(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(constant.noiseCovariance(7.0)(1, 1), 0.0025, 1e-15);
}

TEST(BeliefObservationModel, SimulateMatchesQ) {
  const ObservationModel model(ObservationNoise{0.05, 0.02, 0.03});
  Random rng(555);
  // Landmark nearly behind the robot so bearing samples straddle +-pi.
  const Eigen::Vector3d x(0.0, 0.0, 0.0);
  const Eigen::Vector2d l(-2.0, 0.01);
  const Eigen::Vector2d z0 = ObservationModel::observe(x, l);
  const Eigen::Matrix2d q = model.noiseCovariance(z0(0));
  const int n = 40000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum_sq = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d z = model.simulate(x, l, rng);
    EXPECT_GT(z(1), -kPi);
    EXPECT_LE(z(1), kPi);
    Eigen::Vector2d d = z - z0;
    d(1) = wrapAngle(d(1));
    sum += d;
    sum_sq += d.cwiseProduct(d);
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Vector2d var = sum_sq / n - mean.cwiseProduct(mean);
  EXPECT_LT(std::abs(mean(0)), 5.0 * std::sqrt(q(0, 0) / n));
  EXPECT_LT(std::abs(mean(1)), 5.0 * std::sqrt(q(1, 1) / n));
  EXPECT_NEAR(var(0), q(0, 0), 0.05 * q(0, 0));
  EXPECT_NEAR(var(1), q(1, 1), 0.05 * q(1, 1));
}

// ---------------------------------------------------------- detectability ----

TEST(BeliefObservationModel, ViewingAngle) {
  // Tag at the origin facing +x; robot on its normal, 45 deg off, and behind.
  EXPECT_NEAR(viewingAngle(Eigen::Vector2d(2, 0), Eigen::Vector2d(0, 0), 0.0), 0.0, kEps);
  EXPECT_NEAR(viewingAngle(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0), 0.0), kPi / 4, kEps);
  EXPECT_NEAR(viewingAngle(Eigen::Vector2d(1, -1), Eigen::Vector2d(0, 0), 0.0), kPi / 4, kEps);
  EXPECT_NEAR(viewingAngle(Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 0), 0.0), kPi, kEps);
  // Facing direction across the +-pi cut.
  EXPECT_NEAR(viewingAngle(Eigen::Vector2d(-1, 0.1), Eigen::Vector2d(0, 0), -3.1),
              std::abs(wrapAngle(std::atan2(0.1, -1) + 3.1)), kEps);
}

TEST(BeliefObservationModel, IsDetectableRespectsEveryLimit) {
  SensingLimits s;
  s.range_min = 0.175;
  s.range_max = 3.5;
  s.fov = 2.0 * std::atan(320.0 / 525.0);
  s.max_viewing_angle = kPi / 3;
  s.tag_size = 0.16;
  const Eigen::Vector2d tag(0, 0);
  const double facing = 0.0;  // tag faces +x
  // Robot at (2, 0) facing the tag (-x): detectable.
  EXPECT_TRUE(isDetectable(s, Eigen::Vector3d(2, 0, kPi), tag, facing));
  // Too far, too close.
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(3.6, 0, kPi), tag, facing));
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(0.1, 0, kPi), tag, facing));
  // Looking away: tag outside the field of view.
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(2, 0, 0), tag, facing));
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(2, 0, kPi - 0.6), tag, facing));
  // Behind the tag.
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(-2, 0, 0), tag, facing));
  // 50 deg off-normal at 1.5 m: within 60 deg and within 3.5 cos(50) = 2.25 m.
  const double a = degToRad(50);
  const Eigen::Vector3d oblique(1.5 * std::cos(a), 1.5 * std::sin(a), a + kPi);
  EXPECT_TRUE(isDetectable(s, oblique, tag, facing));
  // Same direction at 2.5 m: foreshortened tag too small.
  const Eigen::Vector3d oblique_far(2.5 * std::cos(a), 2.5 * std::sin(a), a + kPi);
  EXPECT_FALSE(isDetectable(s, oblique_far, tag, facing));
  // 65 deg off-normal at 1 m: beyond max_viewing_angle.
  const double b = degToRad(65);
  EXPECT_FALSE(isDetectable(s, Eigen::Vector3d(std::cos(b), std::sin(b), b + kPi), tag, facing));
  // NaN never detectable.
  EXPECT_FALSE(s.canDetect(std::nan(""), 0.0, 0.0));
}

}  // namespace
}  // namespace belief
}  // namespace mptp

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
