// Tests of the calibration bag reader (ros_adapter::readCalibrationBag): a
// bag written with the rosbag C++ API, as launch/calibrate.launch records
// one, reads back as the true and odometry tracks and the camera frames with
// the true pose at their stamps; a frame across a teleport has no true pose;
// the tracks give the segments between standstills; a missing file, a
// missing topic and a topic of another type are input errors that say so.
#include <gtest/gtest.h>
#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>

#include <cmath>
#include <string>

#include "mptp/ros/calibration_bag.h"
#include "mptp/ros/sensor_conversions.h"

namespace mptp {
namespace ros_adapter {
namespace {

nav_msgs::Odometry odometry(double t, double x, double y, double yaw) {
  return toOdometry(Eigen::Vector3d(x, y, yaw), 0.0, 0.0, ros::Time(t), "map", "base_link");
}

/// 50 Hz: stand 1 s, drive 1 m along x in 2 s, stand 1 s, teleport 5 m, stand 1 s.
/// Odometry reads 1 % long. Camera frames at 5 Hz, each seeing tag 0.
std::string writeBag(const std::string& name, bool with_detections = true, bool odom_as_truth_type = true) {
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  double x = 0.0;
  int step = 0;
  for (double t = 1.0; t < 7.0; t += 0.02, ++step) {
    if (t >= 2.0 && t < 4.0) x += 0.01;     // 0.5 m/s
    if (std::abs(t - 5.0) < 0.01) x += 5.0;  // teleport
    const ros::Time stamp(t);
    bag.write("/ground_truth", stamp, odometry(t, x, 0.0, 0.0));
    if (odom_as_truth_type) bag.write("/odom", stamp, odometry(t, 1.01 * x, 0.0, 0.0));
    // Frames at 5 Hz, and one between the two true poses of the teleport.
    if (with_detections && (step % 10 == 5 || std::abs(t - 4.98) < 0.005)) {
      mptp::TagDetectionArray frame;
      frame.header.stamp = step % 10 == 5 ? stamp : ros::Time(4.99);
      frame.header.frame_id = "base_link";
      mptp::TagDetection d;
      d.tag_id = 0;
      d.landmark = "printer";
      d.range = 2.0;
      d.bearing = 0.1;
      frame.detections.push_back(d);
      bag.write("/tag_detections", stamp, frame);
    }
  }
  if (!odom_as_truth_type) {
    mptp::TagDetectionArray wrong;
    wrong.header.stamp = ros::Time(1.0);
    bag.write("/odom", ros::Time(1.0), wrong);
  }
  bag.close();
  return path;
}

TEST(CalibrationBag, ReadsTracksAndFramesWithTheTruePoseAtTheirStamps) {
  auto bag = readCalibrationBag(writeBag("cal_ok.bag"));
  ASSERT_TRUE(bag.isOk()) << bag.status().toString();
  EXPECT_EQ(bag->truth.size(), bag->odometry.size());
  EXPECT_GT(bag->truth.size(), 250u);
  EXPECT_EQ(bag->detection_messages, 31);
  // The frame whose stamp falls across the teleport (t = 4.99) is dropped.
  EXPECT_EQ(bag->frames_without_truth, 1);
  EXPECT_EQ(bag->frames.size(), 30u);
  for (const execution::CalibrationFrame& f : bag->frames) {
    ASSERT_EQ(f.detections.size(), 1u);
    EXPECT_EQ(f.detections[0].landmark, "printer");
    EXPECT_DOUBLE_EQ(f.detections[0].range, 2.0);
    // The true pose is the track's at the stamp.
    Eigen::Vector3d p;
    ASSERT_TRUE(execution::interpolatePose(bag->truth, f.time, &p));
    EXPECT_NEAR((p - f.truth).norm(), 0.0, 1e-12);
  }
  auto segments = execution::segmentsBetweenStandstills(bag->truth, bag->odometry);
  ASSERT_TRUE(segments.isOk()) << segments.status().toString();
  ASSERT_EQ(segments->size(), 1u);  // the drive; the teleport is dropped
  const belief::OdometrySegment& s = (*segments)[0];
  EXPECT_NEAR((s.truth_end - s.truth_start).head<2>().norm(), 1.0, 1e-6);
  EXPECT_NEAR((s.odom_end - s.odom_start).head<2>().norm(), 1.01, 1e-6);
}

TEST(CalibrationBag, MissingFileTopicOrTypeIsAnInputErrorThatSaysWhich) {
  auto none = readCalibrationBag(testing::TempDir() + "no_such.bag");
  ASSERT_FALSE(none.isOk());
  EXPECT_EQ(none.status().code(), StatusCode::kInputError);
  EXPECT_NE(none.status().message().find("no_such.bag"), std::string::npos) << none.status().message();

  auto no_topic = readCalibrationBag(writeBag("cal_nodet.bag", /*with_detections=*/false));
  ASSERT_FALSE(no_topic.isOk());
  EXPECT_NE(no_topic.status().message().find("no topic 'tag_detections'"), std::string::npos)
      << no_topic.status().message();
  EXPECT_NE(no_topic.status().message().find("ground_truth"), std::string::npos) << no_topic.status().message();

  auto wrong = readCalibrationBag(writeBag("cal_type.bag", true, /*odom_as_truth_type=*/false));
  ASSERT_FALSE(wrong.isOk());
  EXPECT_NE(wrong.status().message().find("'odom' is mptp/TagDetectionArray, expected nav_msgs/Odometry"),
            std::string::npos)
      << wrong.status().message();

  CalibrationBagTopics topics;
  topics.truth = "/mocap/pose";
  auto renamed = readCalibrationBag(writeBag("cal_names.bag"), topics);
  ASSERT_FALSE(renamed.isOk());
  EXPECT_NE(renamed.status().message().find("'/mocap/pose'"), std::string::npos) << renamed.status().message();
}

}  // namespace
}  // namespace ros_adapter
}  // namespace mptp
