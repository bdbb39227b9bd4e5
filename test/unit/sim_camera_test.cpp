// Tests of the simulated AprilTag camera: pinhole geometry of the rendered
// tags, detection of range and bearing from the detected pose across distance
// and viewing angle, what is drawn (behind, outside the field of view, facing
// away, occluded: not; everything else: yes, and the detector decides), motion
// blur and exposure, tag ids, configuration loading and reproducibility. No
// test reads the planner's sensing model: the camera does not know it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"
#include "mptp/sim/apriltag_camera.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {
namespace {

using mptp::degToRad;
using mptp::radToDeg;

const std::string kSrc = MPTP_SOURCE_DIR;

AprilTagCameraConfig defaultConfig() {
  auto config = loadCameraConfig(kSrc + "/config/camera.yaml");
  EXPECT_TRUE(config.isOk()) << config.status().toString();
  return *config;
}

/// The projected width of a tag's black square [px] (face-on edge, times the
/// foreshortening of the viewing angle psi).
double edgePixels(const Intrinsics& k, double size, double range, double psi) {
  return k.fx * size * std::cos(psi) / range;
}

/// Whether a tag at (range, bearing) lies wholly inside the horizontal field
/// of view of a camera on the robot's axis looking ahead.
bool wholeInView(const Intrinsics& k, double range, double bearing, double size) {
  const double half_fov = std::atan(0.5 * k.width / k.fx);
  return std::abs(bearing) + std::atan(0.5 * size / range) <= half_fov;
}

AprilTagCamera makeCamera(const AprilTagCameraConfig& config) {
  auto camera = AprilTagCamera::create(config);
  EXPECT_TRUE(camera.isOk()) << camera.status().toString();
  return std::move(camera).value();
}

/// A tag seen from the robot at the origin (heading +x) at `range`, `bearing`,
/// with viewing angle `psi` (signed: which side of its normal the robot is on).
world::Landmark tagAt(double range, double bearing, double psi, double size, int id = 3,
                      const std::string& name = "tag") {
  world::Landmark lm;
  lm.id = name;
  lm.kind = "poster";
  lm.x = range * std::cos(bearing);
  lm.y = range * std::sin(bearing);
  lm.z = 0.4;
  lm.yaw = mptp::wrapAngle(bearing + mptp::kPi + psi);
  lm.tag_id = id;
  lm.tag_size = size;
  return lm;
}

const Eigen::Vector3d kOrigin(0.0, 0.0, 0.0);

TEST(SimCamera, ShippedConfigIsTheKinectCameraWithImageEffectsOn) {
  const AprilTagCameraConfig c = defaultConfig();
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.intrinsics.height, 480);
  EXPECT_EQ(c.intrinsics.fy, c.intrinsics.fx);
  EXPECT_DOUBLE_EQ(c.intrinsics.cx, 0.5 * (c.intrinsics.width - 1));
  EXPECT_DOUBLE_EQ(c.intrinsics.cy, 0.5 * (c.intrinsics.height - 1));
  EXPECT_GT(c.render.noise_sigma, 0.0);
  EXPECT_GT(c.render.blur_sigma, 0.0);
  EXPECT_GT(c.render.exposure_time, 0.0);
  EXPECT_GT(c.render.exposure_jitter, 0.0);
}

TEST(SimCamera, ConfigErrorsNameTheKey) {
  auto unknown = parseCameraConfig("render:\n  supersampel: 3\n", "cam.yaml");
  ASSERT_FALSE(unknown.isOk());
  EXPECT_EQ(unknown.status().code(), StatusCode::kInputError);
  EXPECT_NE(unknown.status().message().find("render.supersampel"), std::string::npos);
  EXPECT_NE(unknown.status().message().find("cam.yaml:2"), std::string::npos);
  auto type = parseCameraConfig("mount:\n  z: high\n", "cam.yaml");
  ASSERT_FALSE(type.isOk());
  EXPECT_NE(type.status().message().find("mount.z"), std::string::npos);
  auto range = parseCameraConfig("detector:\n  max_hamming: 7\n", "cam.yaml");
  ASSERT_FALSE(range.isOk());
  EXPECT_EQ(range.status().code(), StatusCode::kInputError);
  auto section = parseCameraConfig("lens: {}\n", "cam.yaml");
  EXPECT_FALSE(section.isOk());
  auto fx = parseCameraConfig("intrinsics:\n  fx: -1\n", "cam.yaml");
  ASSERT_FALSE(fx.isOk());
  EXPECT_NE(fx.status().message().find("intrinsics.fx"), std::string::npos);
  EXPECT_FALSE(parseCameraConfig("render:\n  exposure_time: -0.01\n", "cam.yaml").isOk());
  auto missing = loadCameraConfig(kSrc + "/config/no_such_camera.yaml");
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
}

TEST(SimCamera, MountFramesFollowRep103) {
  CameraMount m;
  m.x = 0.1;
  m.z = 0.3;
  const PinholeCamera cam(Intrinsics{}, m);
  const Eigen::Isometry3d& t = cam.baseFromOptical();
  // Optical z (axis) = base x, optical x (right) = base -y, optical y (down) = base -z.
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(t.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(t.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0.1, 0.0, 0.3)));
  // Positive pitch looks down: the axis gets a negative z component.
  m.pitch = 0.2;
  const PinholeCamera down(Intrinsics{}, m);
  EXPECT_LT(down.baseFromOptical().linear().col(2).z(), 0.0);
  // A point on the axis projects to the principal point.
  const auto px = cam.project(Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(px->x(), cam.intrinsics().cx, 1e-12);
  EXPECT_NEAR(px->y(), cam.intrinsics().cy, 1e-12);
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1)).has_value());
}

/// Sub-pixel columns where the centre row crosses the mid level first from the
/// left and last from the right: the black square's outer edges.
std::pair<double, double> blackSquareSpan(const cv::Mat& img, int row, double level) {
  double left = -1, right = -1;
  for (int c = 1; c < img.cols; ++c) {
    const double a = img.at<uint8_t>(row, c - 1), b = img.at<uint8_t>(row, c);
    if (a >= level && b < level) {
      left = (c - 1) + (a - level) / (a - b);
      break;
    }
  }
  for (int c = img.cols - 1; c > 0; --c) {
    const double a = img.at<uint8_t>(row, c - 1), b = img.at<uint8_t>(row, c);
    if (a < level && b >= level) {
      right = (c - 1) + (level - a) / (b - a);
      break;
    }
  }
  return {left, right};
}

TEST(SimCamera, FaceOnBlackSquareEdgeIsFxTimesSizeOverDistance) {
  AprilTagCameraConfig config = defaultConfig();
  config.render.noise_sigma = 0.0;
  config.render.exposure_jitter = 0.0;
  AprilTagCamera camera = makeCamera(config);
  const double size = 0.2;
  const double fx = config.intrinsics.fx;
  for (double d : {1.0, 2.0, 3.0, 4.0}) {
    const std::vector<world::Landmark> tags = {tagAt(d, 0.0, 0.0, size)};
    mptp::Random rng(1);
    auto cap = camera.captureDetailed(kOrigin, tags, rng);
    ASSERT_TRUE(cap.isOk());
    ASSERT_EQ(cap->rendered.size(), 1u) << "d=" << d;
    const double expected = fx * size / d;
    EXPECT_NEAR(cap->rendered[0].projection.meanEdgePixels(), expected, 1e-6 * expected);
    // Measured in the image: the black square's extent along the centre row,
    // where black meets the white border (the mid level between them).
    const double level = 0.5 * (config.render.white_level + config.render.black_level);
    const auto span = blackSquareSpan(cap->image, cap->image.rows / 2, level);
    ASSERT_GE(span.first, 0.0);
    ASSERT_GE(span.second, 0.0);
    EXPECT_NEAR(span.second - span.first, expected, 0.5) << "d=" << d;
    // Centred on the principal point (tag straight ahead at camera height).
    EXPECT_NEAR(0.5 * (span.first + span.second), camera.pinhole().intrinsics().cx, 0.5);
  }
}

TEST(SimCamera, DetectsRangeAndBearingFromThePoseAcrossDistanceAndAngle) {
  // 0.3 m tags, 1..12 m, viewing angles to 75 deg. Every tag in view is drawn;
  // the detector decides. Asserted: a tag of at least 3 px per cell (24 px
  // edge, foreshortened) seen within 60 deg is detected, with range and
  // bearing from its detected pose; one under 1 px per cell never is.
  const double size = 0.3;
  const AprilTagCameraConfig config = defaultConfig();
  AprilTagCamera camera = makeCamera(config);
  const Intrinsics& k = config.intrinsics;
  int clear = 0, hopeless = 0, between = 0;
  mptp::Random rng(42);
  for (double d : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 9.0, 12.0}) {
    for (double psi_deg : {0.0, 20.0, -40.0, 55.0, -60.0, 75.0}) {
      for (double phi_deg : {0.0, 15.0, -15.0}) {
        const double psi = degToRad(psi_deg), phi = degToRad(phi_deg);
        const std::vector<world::Landmark> tags = {tagAt(d, phi, psi, size, 17)};
        auto cap = camera.captureDetailed(kOrigin, tags, rng);
        ASSERT_TRUE(cap.isOk());
        const std::string where = "d=" + std::to_string(d) + " psi=" + std::to_string(psi_deg) +
                                  " phi=" + std::to_string(phi_deg);
        ASSERT_TRUE(wholeInView(k, d, phi, size)) << where;
        ASSERT_EQ(cap->rendered.size(), 1u) << where << ": a tag in view is always drawn";
        const double px = edgePixels(k, size, d, psi);
        if (px < 8.0) {
          EXPECT_TRUE(cap->detections.empty()) << where << " (" << px << " px)";
          ++hopeless;
          continue;
        }
        if (px < 24.0 || std::abs(psi_deg) > 60.0) {
          ++between;  // the detector's envelope: what calibration measures
          continue;
        }
        ASSERT_EQ(cap->detections.size(), 1u) << where;
        const Detection& det = cap->detections[0];
        EXPECT_EQ(det.tag_id, 17) << where;
        EXPECT_EQ(det.landmark, "tag") << where;
        EXPECT_NEAR(det.range, d, 0.03 * d + 0.02) << where;
        EXPECT_NEAR(radToDeg(mptp::wrapAngle(det.bearing - phi)), 0.0, 1.0) << where;
        // The detected corners are the projected ones, in the same order.
        for (int i = 0; i < 4; ++i) {
          EXPECT_LT((det.corners[i] - cap->rendered[0].projection.corners[i]).norm(), 1.0)
              << where << " corner " << i;
        }
        ++clear;
      }
    }
  }
  EXPECT_GT(clear, 30);
  EXPECT_GT(hopeless, 3);
  EXPECT_GT(between, 10);
}

TEST(SimCamera, WorldTagsAreDetectedFaceOnAtThreePixelsPerCell) {
  // The worlds' 0.2 m tags, nearly face-on, from 1 m to where the edge is 24 px.
  const AprilTagCameraConfig config = defaultConfig();
  AprilTagCamera camera = makeCamera(config);
  const double reach = config.intrinsics.fx * 0.2 / 24.0;  // 4.375 m
  mptp::Random rng(3);
  for (double d = 1.0; d <= reach - 0.05; d += 0.5) {
    const std::vector<world::Landmark> tags = {tagAt(d, 0.05, 0.1, 0.2, 5)};
    const auto dets = camera.captureDetailed(kOrigin, tags, rng)->detections;
    ASSERT_EQ(dets.size(), 1u) << "d=" << d;
    EXPECT_NEAR(dets[0].range, d, 0.03 * d + 0.02);
    EXPECT_NEAR(dets[0].bearing, 0.05, degToRad(1.0));
  }
}

TEST(SimCamera, TurningBlursTheImageAndLosesTags) {
  // A 0.2 m tag face-on at 3 m: 35 px, 4.4 px per cell. Standing, it is found;
  // turning at 2 rad/s the 1/60 s exposure smears it by 17.5 px (4 cells) and
  // the detector cannot decode it; the smear is what the image shows.
  AprilTagCameraConfig config = defaultConfig();
  config.render.noise_sigma = 0.0;
  config.render.exposure_jitter = 0.0;
  AprilTagCamera camera = makeCamera(config);
  const std::vector<world::Landmark> tags = {tagAt(3.0, 0.0, 0.0, 0.2, 6)};
  mptp::Random rng(4);
  auto still = camera.captureDetailed(kOrigin, tags, rng, 0.0);
  auto slow = camera.captureDetailed(kOrigin, tags, rng, 0.2);
  auto fast = camera.captureDetailed(kOrigin, tags, rng, 2.0);
  ASSERT_TRUE(still.isOk() && slow.isOk() && fast.isOk());
  EXPECT_EQ(still->detections.size(), 1u);
  EXPECT_EQ(slow->detections.size(), 1u);  // 1.75 px of smear
  EXPECT_TRUE(fast->detections.empty());
  // The smear: the black square's horizontal extent at the mid level grows
  // by about the smear's length minus the edge's own ramp; vertically none.
  const double level = 0.5 * (config.render.white_level + config.render.black_level);
  const int row = still->image.rows / 2;
  const auto a = blackSquareSpan(still->image, row, level);
  const auto b = blackSquareSpan(slow->image, row, level);
  EXPECT_NEAR(b.second - b.first, a.second - a.first, 0.5);  // a symmetric box keeps the mid-level width
  cv::Mat diff;
  cv::absdiff(still->image, fast->image, diff);
  EXPECT_GT(cv::norm(diff, cv::NORM_INF), 50.0);
  // Along a column through the tag the blur is horizontal only: the rows
  // above and below the tag stay background.
  EXPECT_NEAR(fast->image.at<uint8_t>(5, still->image.cols / 2), config.render.background_level, 1.0);
}

TEST(SimCamera, ExposureVariesBetweenFrames) {
  AprilTagCameraConfig config = defaultConfig();
  config.render.noise_sigma = 0.0;
  AprilTagCamera camera = makeCamera(config);
  const std::vector<world::Landmark> none;
  mptp::Random rng(7);
  std::vector<double> levels;
  for (int i = 0; i < 40; ++i) levels.push_back(cv::mean(camera.captureDetailed(kOrigin, none, rng)->image)[0]);
  double mean = 0.0, var = 0.0;
  for (double l : levels) mean += l / levels.size();
  for (double l : levels) var += (l - mean) * (l - mean) / (levels.size() - 1);
  const double expected = config.render.background_level * config.render.exposure_jitter;
  // 40 frames: the sample sd is within about +-25 % of the true one (and the
  // 8-bit rounding adds 0.3 levels).
  EXPECT_NEAR(std::sqrt(var), expected, 0.3 * expected + 0.3);
  EXPECT_NEAR(mean, config.render.background_level, 3.0 * expected / std::sqrt(40.0) + 0.5);
  config.render.exposure_jitter = 0.0;
  AprilTagCamera steady = makeCamera(config);
  const double a = cv::mean(steady.captureDetailed(kOrigin, none, rng)->image)[0];
  const double b = cv::mean(steady.captureDetailed(kOrigin, none, rng)->image)[0];
  EXPECT_EQ(a, b);
}

TEST(SimCamera, MountOffsetIsCompensated) {
  AprilTagCameraConfig config = defaultConfig();
  config.mount.x = -0.08;
  config.mount.y = 0.03;
  config.mount.z = 0.30;
  config.mount.pitch = degToRad(-3.0);  // tilted slightly up towards the 0.4 m tags
  AprilTagCamera camera = makeCamera(config);
  mptp::Random rng(5);
  const Eigen::Vector3d pose(1.0, 2.0, 0.7);
  for (double d : {1.5, 3.0}) {
    for (double phi_deg : {-15.0, 0.0, 15.0}) {
      world::Landmark lm = tagAt(d, degToRad(phi_deg), degToRad(10.0), 0.2, 9);
      // Move the tag with the robot's pose.
      const Eigen::Vector2d p =
          Eigen::Rotation2Dd(pose(2)) * Eigen::Vector2d(lm.x, lm.y) + pose.head<2>();
      lm.x = p.x();
      lm.y = p.y();
      lm.yaw = mptp::wrapAngle(lm.yaw + pose(2));
      auto cap = camera.captureDetailed(pose, std::vector<world::Landmark>{lm}, rng);
      ASSERT_TRUE(cap.isOk());
      ASSERT_EQ(cap->detections.size(), 1u) << d << " " << phi_deg;
      const Eigen::Vector3d truth = tagGeometry(pose, lm);
      EXPECT_NEAR(cap->detections[0].range, truth(0), 0.03 * truth(0) + 0.02);
      EXPECT_NEAR(radToDeg(mptp::wrapAngle(cap->detections[0].bearing - truth(1))), 0.0, 1.0);
      EXPECT_NEAR(cap->detections[0].position_base.z(), 0.4, 0.05);
    }
  }
}

TEST(SimCamera, TagsBehindOutsideTheFieldOfViewOrFacingAwayAreNotRendered) {
  AprilTagCameraConfig config = defaultConfig();
  AprilTagCamera camera = makeCamera(config);
  const double half_fov = std::atan(0.5 * config.intrinsics.width / config.intrinsics.fx);
  const std::vector<world::Landmark> cases = {
      tagAt(2.0, mptp::kPi, 0.0, 0.2),                                  // behind the robot
      tagAt(2.0, degToRad(100.0), 0.0, 0.2),                            // to the side
      tagAt(2.0, half_fov + degToRad(8.0), 0.0, 0.2),                   // outside the FoV
      tagAt(2.0, 0.0, degToRad(120.0), 0.2),                            // printed side facing away
      tagAt(config.max_range + 0.5, 0.0, 0.0, 0.2),                     // beyond max_range
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    mptp::Random rng(11);
    auto cap = camera.captureDetailed(kOrigin, std::vector<world::Landmark>{cases[i]}, rng);
    ASSERT_TRUE(cap.isOk());
    EXPECT_TRUE(cap->rendered.empty()) << "case " << i;
    EXPECT_TRUE(cap->detections.empty()) << "case " << i;
    // Nothing dark was drawn.
    double lo = 0, hi = 0;
    cv::minMaxLoc(cap->image, &lo, &hi);
    EXPECT_GT(lo, config.render.background_level * (1.0 - 4.0 * config.render.exposure_jitter) - 20)
        << "case " << i;
  }
  // Partly in view is drawn (what is inside the image), and not detected
  // whole; steeply oblique (75 deg) is drawn, and the detector decides.
  mptp::Random rng(12);
  const world::Landmark edge = tagAt(2.0, half_fov + degToRad(1.0), 0.0, 0.2);
  EXPECT_EQ(camera.visibleTags(kOrigin, std::vector<world::Landmark>{edge}).size(), 1u);
  EXPECT_EQ(camera.visibleTags(kOrigin, std::vector<world::Landmark>{tagAt(2.0, 0.0, degToRad(75.0), 0.2)}).size(), 1u);
  EXPECT_TRUE(camera.capture(kOrigin, world::World(), rng).empty());
}

TEST(SimCamera, OccludedTagsAreNotRenderedAndTheRayTestIsInjectable) {
  AprilTagCamera camera = makeCamera(defaultConfig());
  const std::vector<world::Landmark> tags = {tagAt(2.0, 0.0, 0.0, 0.2, 4)};
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> rays;
  camera.setLineOfSightTest([&rays](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    rays.emplace_back(from, to);
    return false;
  });
  mptp::Random rng(2);
  auto blocked = camera.captureDetailed(kOrigin, tags, rng);
  ASSERT_TRUE(blocked.isOk());
  EXPECT_TRUE(blocked->rendered.empty());
  EXPECT_TRUE(blocked->detections.empty());
  ASSERT_EQ(rays.size(), 1u);
  // The ray runs from the optical centre to the tag centre, in 3-D.
  EXPECT_TRUE(rays[0].first.isApprox(Eigen::Vector3d(0.0, 0.0, 0.4)));
  EXPECT_TRUE(rays[0].second.isApprox(Eigen::Vector3d(2.0, 0.0, 0.4)));
  camera.setLineOfSightTest([](const Eigen::Vector3d&, const Eigen::Vector3d&) { return true; });
  auto clear = camera.captureDetailed(kOrigin, tags, rng);
  ASSERT_EQ(clear->detections.size(), 1u);
  EXPECT_EQ(clear->detections[0].tag_id, 4);
}

class SimCameraWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(SimCameraWorld, WallsOccludeByDefault) {
  auto loaded = world::World::load(kSrc + "/config/worlds/" + GetParam() + ".yaml");
  ASSERT_TRUE(loaded.isOk()) << loaded.status().toString();
  const world::World& w = *loaded;
  AprilTagCamera camera = makeCamera(defaultConfig());
  // Around every landmark, on a grid of free positions facing the tag, within
  // 60 deg of its normal and near enough for 3 px per cell: the tag is drawn
  // iff World::hasLineOfSight. A few of each kind are captured: occluded ones
  // are never detected, clear ones are, with the landmark's id.
  int occluded = 0, visible = 0, occluded_captured = 0, visible_captured = 0;
  mptp::Random rng(8);
  for (const world::Landmark& lm : w.landmarks()) {
    const Intrinsics& k = camera.pinhole().intrinsics();
    const double reach = k.fx * lm.tag_size / 24.0;
    for (double dx = -reach; dx <= reach; dx += 0.4) {
      for (double dy = -reach; dy <= reach; dy += 0.4) {
        const Eigen::Vector2d p(lm.x + dx, lm.y + dy);
        if (!w.isPointFree(p, 0.05)) continue;
        const Eigen::Vector3d pose(p.x(), p.y(), std::atan2(-dy, -dx));
        const Eigen::Vector3d g = tagGeometry(pose, lm);
        if (g(2) > degToRad(60.0) || edgePixels(k, lm.tag_size, g(0), g(2)) < 24.0 || g(0) < 0.5) continue;
        const bool los = w.hasLineOfSight(p, lm);
        bool drawn = false;
        for (const auto& t : camera.visibleTags(pose, w)) drawn = drawn || t.landmark == lm.id;
        EXPECT_EQ(drawn, los) << lm.id << " from " << p.transpose();
        (los ? visible : occluded) += 1;
        if (!los && occluded_captured < 2) {
          ++occluded_captured;
          for (const Detection& d : camera.capture(pose, w, rng)) EXPECT_NE(d.landmark, lm.id);
        }
        if (los && visible_captured < 2) {
          ++visible_captured;
          bool found = false;
          for (const Detection& d : camera.capture(pose, w, rng)) {
            if (d.landmark == lm.id) {
              found = true;
              EXPECT_EQ(d.tag_id, lm.tag_id);
            }
          }
          EXPECT_TRUE(found) << lm.id << " from " << p.transpose();
        }
      }
    }
  }
  std::cout << GetParam() << ": " << visible << " clear, " << occluded << " occluded poses\n";
  EXPECT_GE(visible, 10);
  // The office tags all face open space; the corridor and willow worlds have
  // walls between some tags and poses that would see them.
  if (GetParam() != "office") {
    EXPECT_GE(occluded, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, SimCameraWorld, ::testing::Values("office", "corridor", "willow"));

TEST(SimCamera, SeveralTagsKeepTheirIds) {
  AprilTagCamera camera = makeCamera(defaultConfig());
  const std::vector<world::Landmark> tags = {
      tagAt(2.5, degToRad(-12.0), degToRad(10.0), 0.2, 0, "a"),
      tagAt(3.0, degToRad(0.0), 0.0, 0.2, 586, "b"),  // the last tag36h11 id
      tagAt(2.0, degToRad(14.0), degToRad(-20.0), 0.2, 42, "c"),
  };
  mptp::Random rng(9);
  auto cap = camera.captureDetailed(kOrigin, tags, rng);
  ASSERT_TRUE(cap.isOk());
  ASSERT_EQ(cap->detections.size(), 3u);
  EXPECT_EQ(cap->detections[0].tag_id, 0);
  EXPECT_EQ(cap->detections[0].landmark, "a");
  EXPECT_EQ(cap->detections[1].tag_id, 42);
  EXPECT_EQ(cap->detections[1].landmark, "c");
  EXPECT_EQ(cap->detections[2].tag_id, 586);
  EXPECT_EQ(cap->detections[2].landmark, "b");
  for (const Detection& d : cap->detections) EXPECT_EQ(d.hamming, 0);
  // A tag id no landmark carries is drawn by nobody, so never reported.
  const std::vector<world::Landmark> bad = {tagAt(2.0, 0.0, 0.0, 0.2, 5000, "x")};
  EXPECT_TRUE(camera.captureDetailed(kOrigin, bad, rng)->rendered.empty());
}

TEST(SimCamera, SameSeedSameImageAndDetections) {
  AprilTagCamera camera = makeCamera(defaultConfig());
  const std::vector<world::Landmark> tags = {tagAt(3.0, 0.1, 0.3, 0.2, 1),
                                             tagAt(2.0, -0.2, -0.2, 0.2, 2)};
  mptp::Random a(123), b(123), c(124);
  auto ca = camera.captureDetailed(kOrigin, tags, a);
  auto cb = camera.captureDetailed(kOrigin, tags, b);
  auto cc = camera.captureDetailed(kOrigin, tags, c);
  ASSERT_TRUE(ca.isOk() && cb.isOk() && cc.isOk());
  EXPECT_EQ(cv::norm(ca->image, cb->image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(ca->image, cc->image, cv::NORM_INF), 0.0);
  ASSERT_EQ(ca->detections.size(), cb->detections.size());
  ASSERT_EQ(ca->detections.size(), 2u);
  for (size_t i = 0; i < ca->detections.size(); ++i) {
    EXPECT_EQ(ca->detections[i].tag_id, cb->detections[i].tag_id);
    EXPECT_EQ(ca->detections[i].range, cb->detections[i].range);
    EXPECT_EQ(ca->detections[i].bearing, cb->detections[i].bearing);
  }
}

TEST(SimCamera, NoiseAndBlurChangeTheImageNotTheAnswer) {
  AprilTagCameraConfig config = defaultConfig();
  config.render.noise_sigma = 6.0;
  config.render.blur_sigma = 0.8;
  AprilTagCamera camera = makeCamera(config);
  const std::vector<world::Landmark> tags = {tagAt(2.0, 0.1, 0.2, 0.2, 7)};
  mptp::Random rng(4);
  cv::Mat image;
  auto dets = camera.capture(kOrigin, world::World(), rng, &image);
  EXPECT_TRUE(dets.empty());  // an empty world has no landmarks
  EXPECT_EQ(image.type(), CV_8UC1);
  auto cap = camera.captureDetailed(kOrigin, tags, rng);
  ASSERT_EQ(cap->detections.size(), 1u);
  EXPECT_NEAR(cap->detections[0].range, 2.0, 0.08);
  EXPECT_NEAR(cap->detections[0].bearing, 0.1, degToRad(1.0));
  // Invalid settings are refused with a typed error and leave the camera as it was.
  AprilTagCameraConfig bad = config;
  bad.render.supersampling = 0;
  const Status s = camera.configure(bad);
  EXPECT_EQ(s.code(), StatusCode::kInputError);
  EXPECT_EQ(camera.config().render.supersampling, config.render.supersampling);
}

}  // namespace
}  // namespace sim
}  // namespace mptp
