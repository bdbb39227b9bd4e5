/**
 * @file calibration_bag.h
 * @brief Reads a calibration recording from a rosbag (issue 12 item 4): the
 *        true pose track (nav_msgs/Odometry from the simulator's
 *        ground_truth or a motion-capture system), the odometry track
 *        (nav_msgs/Odometry), and the camera's frames (mptp/TagDetectionArray)
 *        with the true pose interpolated at each frame's stamp. What the
 *        fits make of it is execution/calibration_recording.h's; this is only
 *        the rosbag C++ API (Debian's librosbag-dev).
 */
#ifndef MPTP_ROS_CALIBRATION_BAG_H
#define MPTP_ROS_CALIBRATION_BAG_H

#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/execution/calibration_recording.h"

namespace mptp {
namespace ros_adapter {

/// @brief Topic names in the bag (a leading '/' is optional).
struct CalibrationBagTopics {
  std::string truth = "ground_truth";
  std::string odometry = "odom";
  std::string detections = "tag_detections";
};

/// @brief The recording, ready for the fits.
struct CalibrationBagContents {
  std::vector<execution::StampedPose> truth;
  std::vector<execution::StampedPose> odometry;
  std::vector<execution::CalibrationFrame> frames;  ///< inside the truth track
  int detection_messages = 0;
  int frames_without_truth = 0;  ///< stamps outside the truth track or across a teleport
  double duration = 0.0;         ///< [s] of the truth track
};

/**
 * @brief Reads the bag. kInputError naming the file and the reason when it
 *        cannot be opened, a topic is missing or has another message type,
 *        or a track has fewer than two samples. Samples with a stamp not
 *        after the previous one are dropped (a bag may repeat a stamp).
 */
Result<CalibrationBagContents> readCalibrationBag(const std::string& path,
                                                  const CalibrationBagTopics& topics = {});

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_CALIBRATION_BAG_H
