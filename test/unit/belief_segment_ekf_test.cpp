// Tests of belief::OdometrySegmentEkf (the localisation EKF of
// ekf_localization_node): exactness against eq:predict without measurements,
// late measurements, and consistency (NEES) against the simulator's wheel
// odometry (belief::ModelOdometry) with measurements inside long segments.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/belief/observation_calibration.h"
#include "mptp/belief/observation_model.h"
#include "mptp/belief/segment_ekf.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "mptp/belief/model_odometry.h"
#include "draws.h"

namespace mptp {
namespace belief {
namespace {

// config/belief.yaml's values.
const MotionNoise kMotion{0.0001, 0.0001, 0.0025, 0.0005};
const ObservationNoise kObservation{0.02, 0.02, 0.0175};

Belief startBelief() {
  Belief b;
  b.mean = Eigen::Vector3d(1.0, 1.0, 0.0);
  b.cov = Eigen::Vector3d(0.01, 0.01, 0.005).asDiagonal();
  return b;
}

TEST(OdometrySegmentEkf, WithoutMeasurementsASegmentIsOnePrediction) {
  const Ekf ekf{MotionModel(kMotion), ObservationModel(kObservation)};
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  const Belief b0 = startBelief();
  const Eigen::Vector3d o0(5.0, -2.0, 0.3);
  filter.reset(b0, 0.0, o0);
  // A straight drive of 3 m along the odometry heading, in 150 samples.
  for (int i = 1; i <= 150; ++i) {
    const double d = 0.02 * i;
    filter.addOdometry(0.1 * i, o0 + Eigen::Vector3d(d * std::cos(0.3), d * std::sin(0.3), 0.0), 0.2);
  }
  EXPECT_EQ(filter.segmentCount(), 1);
  const Belief expected = ekf.predict(b0, MotionModel::controlBetween(o0, filter.latestOdometry()));
  const Belief got = filter.current();
  EXPECT_TRUE(got.mean.isApprox(expected.mean, 1e-9)) << got.mean.transpose();
  EXPECT_TRUE(got.cov.isApprox(expected.cov, 1e-9)) << got.cov;
}

TEST(OdometrySegmentEkf, AMeasurementKeepsTheSegmentAndItsNoiseGrowing) {
  const Ekf ekf{MotionModel(kMotion), ObservationModel(kObservation)};
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  filter.reset(startBelief(), 0.0, Eigen::Vector3d::Zero());
  const Eigen::Vector2d landmark(3.0, 2.0);
  double trace_after_update = 0.0;
  for (int i = 1; i <= 300; ++i) {
    filter.addOdometry(0.1 * i, Eigen::Vector3d(0.02 * i, 0.0, 0.0), 0.2);
    if (i == 50) {
      const Eigen::Vector2d z = ObservationModel::observe(filter.current().mean, landmark);
      // Taken 0.5 s ago: applied at its own time.
      ASSERT_EQ(filter.update(4.5, z, landmark, 13.82), UpdateOutcome::kAccepted);
      trace_after_update = filter.current().trace();
    }
  }
  EXPECT_EQ(filter.segmentCount(), 1);
  // 5 m more of the same segment: the heading error drawn at its start keeps
  // growing the covariance (a restart at the update would not remember it).
  EXPECT_GT(filter.current().trace(), trace_after_update);
  // A measurement from before the segment's start (the last reset) is stale.
  filter.resetBelief(filter.current());
  EXPECT_EQ(filter.update(20.0, Eigen::Vector2d(1.0, 0.0), landmark, 0.0), UpdateOutcome::kStale);
}

// Monte Carlo consistency against the simulator's odometry model: a 6 m
// straight past five landmarks (measured every 0.2 s within 3.5 m and the
// field of view), a turn on the spot, and a landmark-free 4 m straight. The
// runs are independent, so the average NEES over them at a fixed time must lie
// in the two-sided 95 % chi^2 interval (Bar-Shalom et al. 2001, Sec. 5.4). A
// filter that restarted the odometry noise at each measurement (the earlier
// ekf_localization_node) averages 10.9 after the landmarks and 4.5 at the end
// here (interval [2.89, 3.11]).
TEST(OdometrySegmentEkf, AverageNeesOverMonteCarloRunsIsConsistent) {
  const Ekf ekf{MotionModel(kMotion), ObservationModel(kObservation)};
  const std::vector<Eigen::Vector2d> landmarks = {{2.5, 2.5}, {3.5, -0.5}, {5.0, 2.0}, {6.5, -0.5}, {8.0, 2.0}};
  const int kRuns = 2000;
  double nees_mid_sum = 0.0, nees_end_sum = 0.0;
  int accepted = 0;
  for (int run = 0; run < kRuns; ++run) {
    Random rng(1000 + run);
    Belief b0 = startBelief();
    // The true start is drawn from the start belief.
    Eigen::Vector3d truth = b0.mean + drawnLastFirst([&] { return 0.1 * rng.normal(); }, [&] { return 0.1 * rng.normal(); }, [&] { return std::sqrt(0.005) * rng.normal(); });
    belief::ModelOdometry odometry(kMotion, belief::ModelOdometryOptions{}, 7 + run);
    odometry.reset(truth);
    OdometrySegmentEkf filter(ekf, SegmentOptions{});
    filter.reset(b0, 0.0, odometry.pose());
    double t = 0.0;
    int step = 0;
    const double dt = 0.02;
    auto advance = [&](double v, double w) {
      t += dt;
      ++step;
      truth(0) += v * dt * std::cos(truth(2));
      truth(1) += v * dt * std::sin(truth(2));
      truth(2) = wrapAngle(truth(2) + w * dt);
      filter.addOdometry(t, odometry.update(truth), v);
      if (step % 10 != 0) return;  // 5 Hz camera
      for (const Eigen::Vector2d& l : landmarks) {
        const Eigen::Vector2d h = ObservationModel::observe(truth, l);
        if (h(0) > 3.5 || std::abs(h(1)) > 0.55) continue;
        const double sr = kObservation.sigmaRange(h(0));
        const Eigen::Vector2d z = drawnLastFirst([&] { return h(0) + sr * rng.normal(); }, [&] { return wrapAngle(h(1) + kObservation.sigma_phi * rng.normal()); });
        if (filter.update(t, z, l, 0.0) == UpdateOutcome::kAccepted) ++accepted;
      }
    };
    for (int i = 0; i < 334; ++i) advance(0.3, 0.0);  // 6 m
    const double nees_mid = nees(truth, filter.current()).value();
    for (int i = 0; i < 79; ++i) advance(0.0, 1.0);  // ~pi/2 on the spot
    for (int i = 0; i < 667; ++i) advance(0.3, 0.0);  // 4 m without landmarks
    const Belief end = filter.current();
    nees_mid_sum += nees_mid;
    nees_end_sum += nees(truth, end).value();
  }
  const ChiSquareBounds bound = averageNees95(3, kRuns);
  EXPECT_GT(accepted, kRuns * 20) << "the route must see the landmarks";
  EXPECT_GE(nees_mid_sum / kRuns, bound.lower);
  EXPECT_LE(nees_mid_sum / kRuns, bound.upper);
  EXPECT_GE(nees_end_sum / kRuns, bound.lower);
  EXPECT_LE(nees_end_sum / kRuns, bound.upper);
  std::printf("average NEES over %d runs: %.2f after the landmarks, %.2f at the end "
              "(95%% interval [%.2f, %.2f])\n",
              kRuns, nees_mid_sum / kRuns, nees_end_sum / kRuns, bound.lower, bound.upper);
}

// A gyro-fused base's odometry with a heading-rate bias b per run, drawn from
// the filter's prior N(0, sigma_b^2) and otherwise exact (W nearly 0): the
// odometry heading turns by b per second beyond the truth, and the position
// is integrated along that heading. The same route as above, 1000 runs. With
// the bias as a state the average NEES lies in its 95 % interval; a filter
// without it (sigma_b = 0) believes the odometry exact and is far outside.
TEST(OdometrySegmentEkf, AHeadingRateBiasStateKeepsTheFilterConsistent) {
  MotionNoise motion{1e-8, 1e-8, 1e-8, 1e-8};
  motion.heading_bias_stddev = 0.003;  // [rad/s]
  MotionNoise blind_motion = motion;
  blind_motion.heading_bias_stddev = 0.0;
  const Ekf ekf{MotionModel(motion), ObservationModel(kObservation)};
  const Ekf blind_ekf{MotionModel(blind_motion), ObservationModel(kObservation)};
  const std::vector<Eigen::Vector2d> landmarks = {{2.5, 2.5}, {3.5, -0.5}, {5.0, 2.0}, {6.5, -0.5}, {8.0, 2.0}};
  const int kRuns = 1000;
  double mid = 0.0, end = 0.0, blind_end = 0.0, bias_z2 = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    Random rng(5000 + run);
    const Belief b0 = startBelief();
    Eigen::Vector3d truth = b0.mean + drawnLastFirst([&] { return 0.1 * rng.normal(); }, [&] { return 0.1 * rng.normal(); }, [&] { return std::sqrt(0.005) * rng.normal(); });
    const double b = motion.heading_bias_stddev * rng.normal();
    Eigen::Vector3d odom(-3.0, 4.0, 1.0);  // its own frame
    OdometrySegmentEkf filter(ekf, SegmentOptions{});
    OdometrySegmentEkf blind(blind_ekf, SegmentOptions{});
    filter.reset(b0, 0.0, odom);
    blind.reset(b0, 0.0, odom);
    double t = 0.0;
    int step = 0;
    const double dt = 0.02;
    auto advance = [&](double v, double w) {
      t += dt;
      ++step;
      truth(0) += v * dt * std::cos(truth(2));
      truth(1) += v * dt * std::sin(truth(2));
      truth(2) = wrapAngle(truth(2) + w * dt);
      odom(0) += v * dt * std::cos(odom(2));
      odom(1) += v * dt * std::sin(odom(2));
      odom(2) = wrapAngle(odom(2) + (w + b) * dt);
      filter.addOdometry(t, odom, v);
      blind.addOdometry(t, odom, v);
      if (step % 10 != 0) return;  // 5 Hz camera
      for (const Eigen::Vector2d& l : landmarks) {
        const Eigen::Vector2d h = ObservationModel::observe(truth, l);
        if (h(0) > 3.5 || std::abs(h(1)) > 0.55) continue;
        const double sr = kObservation.sigmaRange(h(0));
        const Eigen::Vector2d z = drawnLastFirst([&] { return h(0) + sr * rng.normal(); }, [&] { return wrapAngle(h(1) + kObservation.sigma_phi * rng.normal()); });
        filter.update(t, z, l, 0.0);
        blind.update(t, z, l, 0.0);
      }
    };
    for (int i = 0; i < 334; ++i) advance(0.3, 0.0);  // 6 m past the landmarks
    mid += nees(truth, filter.current()).value();
    for (int i = 0; i < 79; ++i) advance(0.0, 1.0);   // ~pi/2 on the spot
    for (int i = 0; i < 667; ++i) advance(0.3, 0.0);  // 4 m without landmarks
    end += nees(truth, filter.current()).value();
    blind_end += nees(truth, blind.current()).value();
    const double zb = (filter.headingBias() - b) / filter.headingBiasStddev();
    bias_z2 += zb * zb;
  }
  const ChiSquareBounds pose = averageNees95(3, kRuns);
  const ChiSquareBounds bias = averageNees95(1, kRuns);
  std::printf("average NEES over %d runs: %.2f after the landmarks, %.2f at the end, %.1f without the bias "
              "state (95%% interval [%.2f, %.2f]); bias NEES %.2f ([%.2f, %.2f])\n",
              kRuns, mid / kRuns, end / kRuns, blind_end / kRuns, pose.lower, pose.upper, bias_z2 / kRuns,
              bias.lower, bias.upper);
  EXPECT_GE(mid / kRuns, pose.lower);
  EXPECT_LE(mid / kRuns, pose.upper);
  EXPECT_GE(end / kRuns, pose.lower);
  EXPECT_LE(end / kRuns, pose.upper);
  EXPECT_GE(bias_z2 / kRuns, bias.lower);
  EXPECT_LE(bias_z2 / kRuns, bias.upper);
  EXPECT_GT(blind_end / kRuns, 10.0 * pose.upper);
}

// Frames of one tag share most of their error (the calibration measures
// 83 % of the range and 97 % of the bearing variance from one view). The
// truth here draws it so: per tag, two Gauss-Markov components per quantity
// in the true view distance between the tag's consecutive frames, plus a
// white rest; the route drives past the landmarks with two stops of 10 s
// (50 frames from one view). With the shared errors as states the average
// NEES lies in its 95 % interval after the stop and at the end; the same
// filter taking frames as independent (shared_error = false, the whole Q
// per frame) is far outside it after the stop.
ObservationNoise sharedNoise() {
  ObservationNoise q = kObservation;
  q.range_shared[0] = SharedError{0.55, 0.02};
  q.range_shared[1] = SharedError{0.25, 0.6};
  q.bearing_shared[0] = SharedError{0.8, 0.001};
  q.bearing_shared[1] = SharedError{0.15, 0.04};
  return q;
}

struct SharedRun {
  double after_stop = 0.0, at_end = 0.0, independent_after_stop = 0.0;
  int max_tracked = 0;
};

SharedRun sharedErrorRun(int run) {
  const ObservationNoise q = sharedNoise();
  const Ekf ekf{MotionModel(kMotion), ObservationModel(q)};
  SegmentOptions independent_options;
  independent_options.shared_error = false;
  const std::vector<Eigen::Vector2d> landmarks = {{2.5, 2.5}, {3.5, -0.5}, {5.0, 2.0}, {6.5, -0.5}, {8.0, 2.0}};
  Random rng(7000 + run);
  const Belief b0 = startBelief();
  Eigen::Vector3d truth = b0.mean + drawnLastFirst([&] { return 0.1 * rng.normal(); }, [&] { return 0.1 * rng.normal(); }, [&] { return std::sqrt(0.005) * rng.normal(); });
  belief::ModelOdometry odometry(kMotion, belief::ModelOdometryOptions{}, 40 + run);
  odometry.reset(truth);
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  OdometrySegmentEkf independent(ekf, independent_options);
  filter.reset(b0, 0.0, odometry.pose());
  independent.reset(b0, 0.0, odometry.pose());
  // The truth's shared errors per landmark: (range fast, slow, bearing fast, slow) and the last true view.
  struct TrueTag {
    bool seen = false;
    Eigen::Vector4d s = Eigen::Vector4d::Zero();
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  };
  std::vector<TrueTag> tags(landmarks.size());
  const SharedError comp[4] = {q.range_shared[0], q.range_shared[1], q.bearing_shared[0], q.bearing_shared[1]};
  SharedRun out;
  double t = 0.0;
  int step = 0;
  const double dt = 0.02;
  auto advance = [&](double v, double w) {
    t += dt;
    ++step;
    truth(0) += v * dt * std::cos(truth(2));
    truth(1) += v * dt * std::sin(truth(2));
    truth(2) = wrapAngle(truth(2) + w * dt);
    const Eigen::Vector3d odom = odometry.update(truth);
    filter.addOdometry(t, odom, v);
    independent.addOdometry(t, odom, v);
    if (step % 10 != 0) return;  // 5 Hz camera
    for (size_t i = 0; i < landmarks.size(); ++i) {
      const Eigen::Vector2d& l = landmarks[i];
      const Eigen::Vector2d h = ObservationModel::observe(truth, l);
      if (h(0) > 3.5 || std::abs(h(1)) > 0.55) continue;
      TrueTag& tag = tags[i];
      const double d = tag.seen ? viewDistance(ObservationModel::observe(tag.pose, l)(0),
                                               ObservationModel::observe(tag.pose, l)(1),
                                               std::atan2(tag.pose.y() - l.y(), tag.pose.x() - l.x()), h(0), h(1),
                                               std::atan2(truth.y() - l.y(), truth.x() - l.x()))
                                : 0.0;
      for (int k = 0; k < 4; ++k) {
        const double f = tag.seen ? std::exp(-d / comp[k].length) : 0.0;
        tag.s(k) = f * tag.s(k) + std::sqrt(comp[k].fraction * (1.0 - f * f)) * rng.normal();
      }
      tag.seen = true;
      tag.pose = truth;
      const double sr = q.sigmaRange(h(0));
      const Eigen::Vector2d z = drawnLastFirst([&] { return h(0) + sr * (tag.s(0) + tag.s(1) + std::sqrt(1.0 - q.sharedFraction(0)) * rng.normal()); }, [&] { return wrapAngle(h(1) + q.sigma_phi * (tag.s(2) + tag.s(3) + std::sqrt(1.0 - q.sharedFraction(1)) * rng.normal())); });
      filter.update(t, z, l, 0.0);
      independent.update(t, z, l, 0.0);
      out.max_tracked = std::max(out.max_tracked, filter.trackedTags());
    }
  };
  for (int i = 0; i < 150; ++i) advance(0.3, 0.0);  // 0.9 m
  for (int i = 0; i < 500; ++i) advance(0.0, 0.0);  // 10 s standing
  for (int i = 0; i < 184; ++i) advance(0.3, 0.0);  // on to 2 m
  for (int i = 0; i < 500; ++i) advance(0.0, 0.0);  // 10 s standing
  out.after_stop = nees(truth, filter.current()).value();
  out.independent_after_stop = nees(truth, independent.current()).value();
  for (int i = 0; i < 667; ++i) advance(0.3, 0.0);  // past the rest, 6 m in all
  for (int i = 0; i < 79; ++i) advance(0.0, 1.0);   // ~pi/2 on the spot
  for (int i = 0; i < 667; ++i) advance(0.3, 0.0);  // 4 m without landmarks
  out.at_end = nees(truth, filter.current()).value();
  return out;
}

TEST(OdometrySegmentEkf, SharedErrorStatesKeepFramesFromOneViewFromCountingTwice) {
  const int kRuns = 1000;
  double stop = 0.0, end = 0.0, independent = 0.0;
  int tracked = 0;
  for (int run = 0; run < kRuns; ++run) {
    const SharedRun r = sharedErrorRun(run);
    stop += r.after_stop;
    end += r.at_end;
    independent += r.independent_after_stop;
    tracked = std::max(tracked, r.max_tracked);
  }
  const ChiSquareBounds bound = averageNees95(3, kRuns);
  std::printf("average NEES over %d runs with shared frame errors: %.2f after the stops, %.2f at the end; frames "
              "taken as independent: %.1f after the stops (95%% interval [%.2f, %.2f]); up to %d tags tracked\n",
              kRuns, stop / kRuns, end / kRuns, independent / kRuns, bound.lower, bound.upper, tracked);
  EXPECT_GE(stop / kRuns, bound.lower);
  EXPECT_LE(stop / kRuns, bound.upper);
  EXPECT_GE(end / kRuns, bound.lower);
  EXPECT_LE(end / kRuns, bound.upper);
  EXPECT_GT(independent / kRuns, 3.0 * bound.upper);
  EXPECT_GE(tracked, 2);
}

// Standing in front of one tag, the shared part of its error is never
// averaged away: the range variance levels off near the shared fraction of
// one frame's (it would fall like 1 / N with independent frames), and a tag
// the robot has left far behind is dropped from the state.
TEST(OdometrySegmentEkf, StandingStillTheSharedErrorIsNotAveragedAway) {
  ObservationNoise q = ObservationNoise::constant(0.05, 0.001);
  q.range_shared[1] = SharedError{0.8, 0.5};
  const Ekf ekf{MotionModel(MotionNoise{1e-8, 1e-8, 1e-8, 1e-8}), ObservationModel(q)};
  SegmentOptions independent_options;
  independent_options.shared_error = false;
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  OdometrySegmentEkf independent(ekf, independent_options);
  Belief b0;
  b0.mean = Eigen::Vector3d::Zero();
  b0.cov = Eigen::Vector3d(1.0, 1.0, 1e-6).asDiagonal();  // a wide position prior, a known heading
  filter.reset(b0, 0.0, Eigen::Vector3d::Zero());
  independent.reset(b0, 0.0, Eigen::Vector3d::Zero());
  const Eigen::Vector2d landmark(2.0, 0.0);
  for (int i = 1; i <= 100; ++i) {
    const double t = 0.2 * i;
    filter.addOdometry(t, Eigen::Vector3d::Zero(), 0.0);
    independent.addOdometry(t, Eigen::Vector3d::Zero(), 0.0);
    ASSERT_EQ(filter.update(t, Eigen::Vector2d(2.0, 0.0), landmark, 0.0), UpdateOutcome::kAccepted);
    ASSERT_EQ(independent.update(t, Eigen::Vector2d(2.0, 0.0), landmark, 0.0), UpdateOutcome::kAccepted);
  }
  // x is what the range measures: 100 frames with 80 % of the variance shared
  // leave 0.8 + 0.2 / 100 of one frame's, independent ones 1 / 100.
  const double frame = 0.05 * 0.05;
  EXPECT_NEAR(filter.current().cov(0, 0), (0.8 + 0.2 / 100.0) * frame, 0.02 * frame);
  EXPECT_NEAR(independent.current().cov(0, 0), frame / 100.0, 0.02 * frame / 100.0);
  EXPECT_EQ(filter.trackedTags(), 1);
  EXPECT_EQ(filter.stateSize(), 8);
  EXPECT_EQ(independent.stateSize(), 7);
  // 10 m away (beyond sqrt 2 6 L = 4.2 m): the next segment drops it.
  double t = 20.0;
  for (int i = 1; i <= 100; ++i) filter.addOdometry(t += 0.2, Eigen::Vector3d(-0.1 * i, 0.0, 0.0), 0.5);
  filter.addOdometry(t += 0.2, Eigen::Vector3d(-10.0, 0.5, 1.0), 0.0);  // a turn: a new segment
  EXPECT_EQ(filter.trackedTags(), 0);
  EXPECT_EQ(filter.stateSize(), 7);
}

// A gated detection leaves the state as it was (no tag appended, no
// Gauss-Markov step); more tags than max_tracked_tags drop the least recently
// measured; a belief reset drops the tracked tags (they were estimated with
// the pose it replaces) and keeps the bias; the tag's facing brings the
// bias's viewing-angle term into the expected range.
TEST(OdometrySegmentEkf, TrackedTagsAreKeptDroppedAndResetAsDocumented) {
  ObservationNoise q = ObservationNoise::constant(0.02, 0.005);
  q.range_shared[0] = SharedError{0.5, 0.05};
  q.bearing_shared[1] = SharedError{0.3, 0.5};
  const Ekf ekf{MotionModel(MotionNoise{1e-6, 1e-6, 1e-6, 1e-6}), ObservationModel(q)};
  SegmentOptions options;
  options.max_tracked_tags = 2;
  OdometrySegmentEkf filter(ekf, options);
  Belief b0;
  b0.mean = Eigen::Vector3d::Zero();
  b0.cov = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  filter.reset(b0, 0.0, Eigen::Vector3d::Zero());
  filter.addOdometry(0.1, Eigen::Vector3d::Zero(), 0.0);
  const Eigen::Vector2d a(3.0, 0.5), b(3.0, -0.5), c(4.0, 0.0);
  auto exact = [&](const Eigen::Vector2d& l) { return ObservationModel::observe(b0.mean, l); };
  ASSERT_EQ(filter.update(0.1, exact(a), a, 13.8), UpdateOutcome::kAccepted);
  EXPECT_EQ(filter.trackedTags(), 1);
  EXPECT_EQ(filter.stateSize(), 9);  // 7 + two components
  const Belief before = filter.current();
  // 2 m too far: gated, and nothing of it stays.
  EXPECT_EQ(filter.update(0.1, exact(b) + Eigen::Vector2d(2.0, 0.0), b, 13.8), UpdateOutcome::kGated);
  EXPECT_EQ(filter.trackedTags(), 1);
  EXPECT_EQ(filter.stateSize(), 9);
  EXPECT_TRUE(filter.current().cov.isApprox(before.cov, 1e-12));
  ASSERT_EQ(filter.update(0.1, exact(b), b, 13.8), UpdateOutcome::kAccepted);
  EXPECT_EQ(filter.trackedTags(), 2);
  filter.addOdometry(0.2, Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(filter.update(0.2, exact(c), c, 13.8), UpdateOutcome::kAccepted);  // a third: a (oldest) goes
  EXPECT_EQ(filter.trackedTags(), 2);
  EXPECT_EQ(filter.stateSize(), 11);
  // Measuring b again steps its own states (still two tags, same size).
  filter.addOdometry(0.3, Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(filter.update(0.3, exact(b), b, 13.8), UpdateOutcome::kAccepted);
  EXPECT_EQ(filter.trackedTags(), 2);
  const double bias = filter.headingBias();
  filter.resetBelief(filter.current());
  EXPECT_EQ(filter.trackedTags(), 0);
  EXPECT_EQ(filter.stateSize(), 7);
  EXPECT_DOUBLE_EQ(filter.headingBias(), bias);
  ASSERT_EQ(filter.update(0.3, exact(a), a, 13.8), UpdateOutcome::kAccepted);
  EXPECT_EQ(filter.trackedTags(), 1);

  // The viewing-angle term: a tag facing the robot (yaw pi) reads 1 sigma
  // short; given its facing, the filter expects that, and a measurement 1
  // sigma short leaves the mean where it was. Without the facing, the same
  // measurement pulls the robot 1 sigma-worth towards the tag.
  ObservationNoise v = ObservationNoise::constant(0.02, 0.005);
  v.range_bias_by_viewing = {-1.0, -1.0};
  const Ekf vekf{MotionModel(MotionNoise{1e-6, 1e-6, 1e-6, 1e-6}), ObservationModel(v)};
  OdometrySegmentEkf with_yaw(vekf, SegmentOptions{}), without(vekf, SegmentOptions{});
  for (OdometrySegmentEkf* f : {&with_yaw, &without}) {
    f->reset(b0, 0.0, Eigen::Vector3d::Zero());
    f->addOdometry(0.1, Eigen::Vector3d::Zero(), 0.0);
  }
  const Eigen::Vector2d l(3.0, 0.0);
  const Eigen::Vector2d short_by_sigma(3.0 - 0.02, 0.0);
  ASSERT_EQ(with_yaw.update(0.1, short_by_sigma, l, kPi, 13.8), UpdateOutcome::kAccepted);
  ASSERT_EQ(without.update(0.1, short_by_sigma, l, 13.8), UpdateOutcome::kAccepted);
  EXPECT_NEAR(with_yaw.current().mean.x(), 0.0, 1e-6);
  EXPECT_GT(without.current().mean.x(), 0.01);
}

// A reset of the pose keeps what the filter has learnt of the bias.
TEST(OdometrySegmentEkf, ABeliefResetKeepsTheBiasEstimate) {
  MotionNoise motion = kMotion;
  motion.heading_bias_stddev = 0.003;
  const Ekf ekf{MotionModel(motion), ObservationModel(kObservation)};
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  EXPECT_DOUBLE_EQ(filter.headingBiasStddev(), 0.003);
  filter.reset(startBelief(), 0.0, Eigen::Vector3d::Zero());
  const Eigen::Vector2d landmark(3.0, 0.5);
  Eigen::Vector3d truth = startBelief().mean;
  Eigen::Vector3d odom = Eigen::Vector3d::Zero();
  for (int i = 1; i <= 500; ++i) {  // on the spot, the odometry turning 0.002 rad/s too fast
    odom(2) = wrapAngle(odom(2) + 0.02 * (0.3 + 0.002));
    truth(2) = wrapAngle(truth(2) + 0.02 * 0.3);
    filter.addOdometry(0.02 * i, odom, 0.0);
    if (i % 10 == 0 && std::abs(ObservationModel::observe(truth, landmark)(1)) < 0.5)
      filter.update(0.02 * i, ObservationModel::observe(truth, landmark), landmark, 0.0);
  }
  const double learnt = filter.headingBias(), learnt_sd = filter.headingBiasStddev();
  EXPECT_LT(learnt_sd, 0.003);
  filter.resetBelief(startBelief());
  EXPECT_DOUBLE_EQ(filter.headingBias(), learnt);
  EXPECT_DOUBLE_EQ(filter.headingBiasStddev(), learnt_sd);
  EXPECT_TRUE(filter.current().mean.isApprox(startBelief().mean, 1e-12));
}

// The bias turns the heading in time, but bends only the part of the path
// driven after it: a base that drives 1 m and then stands for 10 s (one
// segment: it never turned) has the bias's position uncertainty of the drive
// alone, and its heading's grows with the whole time, (sigma_b T)^2.
TEST(OdometrySegmentEkf, TheBiasBendsThePathByWhenItWasDriven) {
  MotionNoise motion{0.0, 0.0, 0.0, 0.0};
  motion.heading_bias_stddev = 0.003;
  const Ekf ekf{MotionModel(motion), ObservationModel(kObservation)};
  OdometrySegmentEkf filter(ekf, SegmentOptions{});
  Belief start;
  start.mean = Eigen::Vector3d::Zero();
  start.cov = Eigen::Vector3d(1e-8, 1e-8, 1e-8).asDiagonal();
  filter.reset(start, 0.0, Eigen::Vector3d::Zero());
  int i = 0;
  for (; i < 100; ++i) filter.addOdometry(0.02 * (i + 1), Eigen::Vector3d(0.01 * (i + 1), 0.0, 0.0), 0.5);
  const Belief moved = filter.current();
  for (; i < 600; ++i) filter.addOdometry(0.02 * (i + 1), Eigen::Vector3d(1.0, 0.0, 0.0), 0.0);
  const Belief stood = filter.current();
  EXPECT_EQ(filter.segmentCount(), 1);
  // Lateral: the heading was b s off at time s of the drive, y = b * int s ds
  // = b * 1 m * 1 s, variance sigma_b^2 (m s)^2; plus the start's y and its
  // heading over the 1 m.
  EXPECT_NEAR(moved.cov(1, 1), 2e-8 + 0.003 * 0.003 * 1.0 * 1.0, 1e-10);
  EXPECT_NEAR(stood.cov(1, 1), moved.cov(1, 1), 1e-12);
  EXPECT_NEAR(stood.cov(2, 2), 1e-8 + 0.003 * 0.003 * 12.0 * 12.0, 1e-10);
}

// After a long landmark-poor stretch the prior is wide (0.7 m, 0.15 rad) and
// its mean far off; a tag then comes into view 3-4 m ahead and is measured 20
// times while the robot drives 1.2 m towards it. 1000 independent runs.
// Driving straight at a single landmark leaves one direction unobservable (the
// whole trajectory turned about the landmark gives the same measurements);
// linearised at a different estimate each time, the EKF gains information in
// it that the measurements do not hold, and ends overconfident (the known
// EKF-SLAM inconsistency; plain EKF average NEES 8.6 against [2.85, 3.15]).
// The second-order term and the iterated update take it down to about 5.8;
// the update in polar coordinates about the landmark (no information about
// the turn about it, the circle it pins the robot to followed exactly) to
// about 4.5: what remains is the curvature of h along the 1.2 m driven with
// a 0.15 rad heading prior, relinearised at each new estimate. Asserted:
// each step's improvement, and that with a tight prior the same scenario is
// consistent.
double averageNeesAfterAWidePrior(double sigma_xy, double sigma_theta, int iterations, bool second_order,
                                  int runs, bool polar = false) {
  const Ekf ekf{MotionModel(kMotion), ObservationModel(kObservation)};
  SegmentOptions options;
  options.update_iterations = iterations;
  options.second_order = second_order;
  options.polar_update = polar;
  const Eigen::Vector2d landmark(4.0, 0.6);
  double sum = 0.0;
  for (int run = 0; run < runs; ++run) {
    Random rng(500 + run);
    Belief b0;
    b0.mean = Eigen::Vector3d(0.0, 0.0, 0.0);
    b0.cov = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_theta * sigma_theta).asDiagonal();
    const Eigen::Vector3d truth0 =
        b0.mean + drawnLastFirst([&] { return sigma_xy * rng.normal(); }, [&] { return sigma_xy * rng.normal(); }, [&] { return sigma_theta * rng.normal(); });
    Eigen::Vector3d truth = truth0;
    belief::ModelOdometry odometry(kMotion, belief::ModelOdometryOptions{}, 90 + run);
    odometry.reset(truth);
    OdometrySegmentEkf filter(ekf, options);
    filter.reset(b0, 0.0, odometry.pose());
    double t = 0.0;
    for (int step = 1; step <= 200; ++step) {  // 1.2 m ahead in 4 s, a detection every 0.2 s
      t += 0.02;
      truth(0) += 0.3 * 0.02 * std::cos(truth(2));
      truth(1) += 0.3 * 0.02 * std::sin(truth(2));
      filter.addOdometry(t, odometry.update(truth), 0.3);
      if (step % 10 != 0) continue;
      const Eigen::Vector2d h = ObservationModel::observe(truth, landmark);
      const Eigen::Vector2d z = drawnLastFirst([&] { return h(0) + kObservation.sigmaRange(h(0)) * rng.normal(); }, [&] { return wrapAngle(h(1) + kObservation.sigma_phi * rng.normal()); });
      filter.update(t, z, landmark, 0.0);
    }
    sum += nees(truth, filter.current()).value();
  }
  return sum / runs;
}

TEST(OdometrySegmentEkf, SecondOrderIteratedUpdatesAreLessOverconfidentAfterAWidePrior) {
  const int kRuns = 1000;
  const ChiSquareBounds bound = averageNees95(3, kRuns);
  const double plain = averageNeesAfterAWidePrior(0.7, 0.15, 1, false, kRuns);
  const double improved = averageNeesAfterAWidePrior(0.7, 0.15, 5, true, kRuns);
  const double polar = averageNeesAfterAWidePrior(0.7, 0.15, 5, true, kRuns, true);
  const double tight = averageNeesAfterAWidePrior(0.2, 0.05, 5, true, kRuns, true);
  std::printf("average NEES after a wide prior: plain EKF %.2f, second-order iterated %.2f, polar %.2f; after a "
              "tight prior %.2f (95%% interval [%.2f, %.2f])\n",
              plain, improved, polar, tight, bound.lower, bound.upper);
  EXPECT_LT(improved, 0.75 * plain);
  EXPECT_LT(polar, improved);
  EXPECT_GE(polar, bound.lower);  // better by being right, not by being wide
  EXPECT_GE(tight, bound.lower);
  EXPECT_LE(tight, bound.upper);
}

// An overconfident belief (1.2 m and 0.15 rad off, sigmas 0.1 m and 0.03
// rad, as after a long landmark-free stretch) driving past tags: the gate
// rejects every detection and the filter stays lost. With GatedRunWatch the
// third gated detection in a row widens the covariance, the next ones are
// accepted, and the estimate ends within 3 sigma (chi^2(3) 99.7 %) and 0.3 m
// of the truth.
TEST(GatedRunWatch, AnOverconfidentFilterIsWidenedAndRecovers) {
  const Ekf ekf{MotionModel(kMotion), ObservationModel(kObservation)};
  const std::vector<Eigen::Vector2d> tags = {{3.0, 2.0}, {5.0, -2.0}, {7.0, 2.0}, {9.0, -2.0}};
  auto run = [&](bool watch, int* inflations) {
    OdometrySegmentEkf filter(ekf, SegmentOptions{});
    GatedRunWatch w(watch ? 3 : 0, 25.0);
    Belief b0;
    b0.mean = Eigen::Vector3d(1.2, 0.3, 0.15);  // the truth starts at (0, 0, 0)
    b0.cov = Eigen::Vector3d(0.01, 0.01, 0.0009).asDiagonal();
    filter.reset(b0, 0.0, Eigen::Vector3d::Zero());
    Random rng(7);
    *inflations = 0;
    Eigen::Vector3d truth = Eigen::Vector3d::Zero();
    for (int i = 1; i <= 400; ++i) {  // 8 m at 0.2 m/s, exact odometry
      truth.x() = 0.02 * i;
      filter.addOdometry(0.1 * i, truth, 0.2);
      if (i % 2 != 0) continue;  // detections at 5 Hz
      for (const auto& tag : tags) {
        const Eigen::Vector2d zt = ObservationModel::observe(truth, tag);
        if (zt.x() > 3.5 || std::abs(zt.y()) > 0.8) continue;
        const Eigen::Vector2d z = drawnLastFirst([&] { return zt.x() + 0.02 * rng.normal(); }, [&] { return wrapAngle(zt.y() + 0.0175 * rng.normal()); });
        double d2 = 0.0;
        const UpdateOutcome o = filter.update(0.1 * i, z, tag, 13.82, &d2);
        if (o == UpdateOutcome::kAccepted) {
          w.accepted();
        } else if (o == UpdateOutcome::kGated) {
          if (const double k = w.gated(d2); k > 1.0) {
            Belief b = filter.current();
            b.cov *= k;
            filter.resetBelief(b);
            ++*inflations;
          }
        }
      }
    }
    const Belief end = filter.current();
    Eigen::Vector3d e = end.mean - truth;
    e.z() = wrapAngle(e.z());
    return std::make_pair(e, end.cov);
  };
  int inflations = 0;
  const auto [e_plain, cov_plain] = run(false, &inflations);
  EXPECT_EQ(inflations, 0);
  EXPECT_GT(e_plain.head<2>().norm(), 1.0) << "without the watch every detection is gated";
  const auto [e, cov] = run(true, &inflations);
  std::printf("error without the watch %.2f m, with it %.3f m after %d inflation(s); NEES %.2f\n",
              e_plain.head<2>().norm(), e.head<2>().norm(), inflations, e.dot(cov.ldlt().solve(e)));
  EXPECT_GE(inflations, 1);
  EXPECT_LT(e.head<2>().norm(), 0.3);
  EXPECT_LT(e.dot(cov.ldlt().solve(e)), 14.16);
}

TEST(GatedRunWatch, TriggersOnlyOnARunAndClampsTheFactor) {
  GatedRunWatch w(3, 25.0);
  EXPECT_EQ(w.gated(100.0), 1.0);
  EXPECT_EQ(w.gated(20.0), 1.0);
  w.accepted();  // the run is broken
  EXPECT_EQ(w.gated(20.0), 1.0);
  EXPECT_EQ(w.gated(20.0), 1.0);
  EXPECT_NEAR(w.gated(30.0), 30.0 / 5.991, 1e-9);  // the run's largest d^2
  EXPECT_EQ(w.run(), 0);
  for (int i = 0; i < 2; ++i) w.gated(1e6);
  EXPECT_EQ(w.gated(1e6), 25.0);  // clamped
  GatedRunWatch never(0, 25.0);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(never.gated(1e6), 1.0);
}

}  // namespace
}  // namespace belief
}  // namespace mptp
