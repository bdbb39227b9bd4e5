// Tests of what a calibration recording becomes (execution/calibration_recording.h):
// motions between standstills of the true track become odometry segments
// (with the odometry interpolated at the same instants, and a teleport
// dropped, not fitted); camera frames become one observation sample per tag
// that could have been seen, detected or not; broken tracks are input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "mptp/execution/calibration_recording.h"
#include "draws.h"

namespace mptp {
namespace execution {
namespace {

/// A 50 Hz track: stand, drive 1 m along x, stand, turn +pi/2, stand, jump
/// 3 m (a teleport), stand, drive 0.5 m, stand.
std::vector<StampedPose> scriptedTrack() {
  std::vector<StampedPose> t;
  double time = 0.0;
  Eigen::Vector3d p(1.0, 2.0, 0.0);
  auto hold = [&](double seconds) {
    for (double s = 0.0; s < seconds; s += 0.02) t.push_back({time += 0.02, p});
  };
  auto move = [&](const Eigen::Vector3d& delta, double seconds) {
    const int n = static_cast<int>(std::lround(seconds / 0.02));
    for (int i = 0; i < n; ++i) {
      p += delta / n;
      p(2) = mptp::wrapAngle(p(2));
      t.push_back({time += 0.02, p});
    }
  };
  hold(1.0);
  move(Eigen::Vector3d(1.0, 0.0, 0.0), 3.0);
  hold(1.0);
  move(Eigen::Vector3d(0.0, 0.0, 0.5 * mptp::kPi), 2.0);
  hold(1.0);
  move(Eigen::Vector3d(3.0, 0.0, 0.0), 0.04);  // 75 m/s: a teleport
  hold(1.0);
  move(Eigen::Vector3d(0.0, 0.5, 0.0), 2.0);
  hold(1.0);
  return t;
}

TEST(CalibrationRecording, MotionsBetweenStandstillsBecomeSegmentsAndATeleportIsDropped) {
  const std::vector<StampedPose> truth = scriptedTrack();
  // The odometry: the same motion in its own frame, 2 % long in translation.
  std::vector<StampedPose> odom;
  for (const StampedPose& s : truth)
    odom.push_back({s.time, Eigen::Vector3d(1.02 * (s.pose.x() - 1.0), 1.02 * (s.pose.y() - 2.0), s.pose(2))});
  int dropped = -1;
  auto segments = segmentsBetweenStandstills(truth, odom, StandstillOptions{}, &dropped);
  ASSERT_TRUE(segments.isOk()) << segments.status().toString();
  ASSERT_EQ(segments->size(), 3u);
  EXPECT_EQ(dropped, 1);
  const belief::OdometrySegment& drive = (*segments)[0];
  EXPECT_NEAR((drive.truth_end - drive.truth_start).head<2>().norm(), 1.0, 1e-9);
  EXPECT_NEAR((drive.odom_end - drive.odom_start).head<2>().norm(), 1.02, 1e-9);
  EXPECT_GT(drive.duration, 3.0);
  const belief::OdometrySegment& turn = (*segments)[1];
  EXPECT_NEAR(mptp::wrapAngle(turn.truth_end(2) - turn.truth_start(2)), 0.5 * mptp::kPi, 1e-9);
  EXPECT_NEAR((turn.truth_end - turn.truth_start).head<2>().norm(), 0.0, 1e-9);
  // Its first 5 mm step is within the standstill's tolerance: the segment
  // starts one step later, at the same instant in both tracks.
  const belief::OdometrySegment& last = (*segments)[2];
  const double driven = (last.truth_end - last.truth_start).head<2>().norm();
  EXPECT_NEAR(driven, 0.5, StandstillOptions{}.position_tolerance + 1e-9);
  EXPECT_NEAR((last.odom_end - last.odom_start).head<2>().norm(), 1.02 * driven, 1e-9);
}

// The body settling after it was placed: the truth slips 12 mm in one step
// (beyond the 5 mm standstill tolerance, below a teleport's speed) while the
// odometry shows nothing. Not driven, so not a segment; the drive after it is.
TEST(CalibrationRecording, AMotionTheOdometryDoesNotSeeIsNoSegment) {
  std::vector<StampedPose> truth, odom;
  double time = 0.0;
  Eigen::Vector3d p(1.0, 2.0, 0.0), o(0.0, 0.0, 0.0);
  auto step = [&](const Eigen::Vector3d& dp, const Eigen::Vector3d& dodom) {
    p += dp;
    o += dodom;
    time += 0.02;
    truth.push_back({time, p});
    odom.push_back({time, o});
  };
  for (int i = 0; i < 50; ++i) step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  step(Eigen::Vector3d(0.012, 0.0, 0.0), Eigen::Vector3d::Zero());  // settling: 0.6 m/s for one step
  for (int i = 0; i < 50; ++i) step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int i = 0; i < 150; ++i) step(Eigen::Vector3d(1.0 / 150, 0.0, 0.0), Eigen::Vector3d(1.0 / 150, 0.0, 0.0));
  for (int i = 0; i < 50; ++i) step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  int dropped = -1;
  auto segments = segmentsBetweenStandstills(truth, odom, StandstillOptions{}, &dropped);
  ASSERT_TRUE(segments.isOk()) << segments.status().toString();
  ASSERT_EQ(segments->size(), 1u);
  EXPECT_EQ(dropped, 1);
  EXPECT_NEAR(((*segments)[0].odom_end - (*segments)[0].odom_start).head<2>().norm(), 1.0, 0.01);
}

// A motion-capture track at 200 Hz with 0.5 mm / 0.5 mrad of jitter: pose to
// pose it moves at 0.1 m/s even standing; within the pose tolerances the
// standstills are still found, and the same three motions come out.
TEST(CalibrationRecording, StandstillsAreFoundThroughMotionCaptureJitter) {
  std::vector<StampedPose> clean = scriptedTrack();
  std::vector<StampedPose> truth, odom;
  mptp::Random rng(4);
  for (size_t i = 0; i + 1 < clean.size(); ++i) {
    for (int k = 0; k < 4; ++k) {  // 50 Hz -> 200 Hz
      const double f = 0.25 * k;
      StampedPose s;
      s.time = clean[i].time + f * (clean[i + 1].time - clean[i].time);
      s.pose = clean[i].pose + f * (clean[i + 1].pose - clean[i].pose);
      s.pose(2) = mptp::wrapAngle(clean[i].pose(2) + f * mptp::wrapAngle(clean[i + 1].pose(2) - clean[i].pose(2)));
      odom.push_back(s);
      s.pose += drawnLastFirst([&] { return 0.0005 * rng.normal(); }, [&] { return 0.0005 * rng.normal(); }, [&] { return 0.0005 * rng.normal(); });
      truth.push_back(s);
    }
  }
  StandstillOptions tight;
  tight.position_tolerance = 0.0005;  // at the jitter's level: standstills break up
  auto broken = segmentsBetweenStandstills(truth, odom, tight);
  ASSERT_TRUE(broken.isOk());
  EXPECT_NE(broken->size(), 3u);
  int dropped = -1;
  auto segments = segmentsBetweenStandstills(truth, odom, StandstillOptions{}, &dropped);
  ASSERT_TRUE(segments.isOk()) << segments.status().toString();
  ASSERT_EQ(segments->size(), 3u);
  EXPECT_EQ(dropped, 1);
  // Within the tolerances of the motions (the jitter moves the still instants).
  const StandstillOptions o;
  EXPECT_NEAR(((*segments)[0].truth_end - (*segments)[0].truth_start).head<2>().norm(), 1.0,
              2 * o.position_tolerance);
  EXPECT_NEAR(mptp::wrapAngle((*segments)[1].truth_end(2) - (*segments)[1].truth_start(2)), 0.5 * mptp::kPi,
              2 * o.heading_tolerance);
}

TEST(CalibrationRecording, ATrackOutOfOrderIsAnInputErrorNamingTheSample) {
  std::vector<StampedPose> truth = scriptedTrack();
  std::swap(truth[10], truth[11]);
  auto segments = segmentsBetweenStandstills(truth, scriptedTrack());
  ASSERT_FALSE(segments.isOk());
  EXPECT_EQ(segments.status().code(), StatusCode::kInputError);
  EXPECT_NE(segments.status().message().find("ground truth sample 11"), std::string::npos)
      << segments.status().message();
}

TEST(CalibrationRecording, InterpolatesHeadingsOnTheCircle) {
  const std::vector<StampedPose> track = {{0.0, Eigen::Vector3d(0, 0, 3.0)}, {1.0, Eigen::Vector3d(2, 0, -3.0)}};
  Eigen::Vector3d p;
  ASSERT_TRUE(interpolatePose(track, 0.5, &p));
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(p(2)), mptp::kPi, 1e-9);  // through pi, not through 0
  EXPECT_FALSE(interpolatePose(track, 1.5, &p));
}

TEST(CalibrationRecording, FramesBecomeOneSamplePerTagThatCouldHaveBeenSeen) {
  auto world = world::World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/office.yaml");
  ASSERT_TRUE(world.isOk()) << world.status().toString();
  // The printer's tag is at (11, 10.42) facing -y: stand 2 m in front of it.
  const world::Landmark* printer = nullptr;
  for (const auto& lm : world->landmarks())
    if (lm.id == "printer") printer = &lm;
  ASSERT_NE(printer, nullptr);
  CalibrationFrame facing;
  facing.truth << printer->x, printer->y - 2.0, printer->yaw + mptp::kPi;  // facing it
  facing.detections.push_back({printer->tag_id, "printer", 2.03, 0.01});
  facing.detections.push_back({99, "", 1.0, 0.0});  // no landmark carries tag 99
  CalibrationFrame away = facing;
  away.truth(2) = printer->yaw;  // the printer is behind
  away.detections.clear();
  SampleCounts counts;
  const auto samples = observationSamples({facing, away}, *world, CandidateOptions{}, &counts);
  EXPECT_EQ(counts.frames, 2);
  EXPECT_EQ(counts.unmatched, 1);
  EXPECT_EQ(counts.detections, 1);
  int printer_samples = 0;
  for (const auto& s : samples) {
    if (std::abs(s.range - 2.0) < 1e-9 && s.detected) {
      ++printer_samples;
      EXPECT_NEAR(s.bearing, 0.0, 1e-6);
      EXPECT_NEAR(s.viewing_angle, 0.0, 1e-6);
      EXPECT_DOUBLE_EQ(s.measured_range, 2.03);
      EXPECT_DOUBLE_EQ(s.tag_size, printer->tag_size);
    }
    EXPECT_LE(std::abs(s.bearing), CandidateOptions{}.max_bearing);  // none from behind
  }
  EXPECT_EQ(printer_samples, 1);
}

}  // namespace
}  // namespace execution
}  // namespace mptp
