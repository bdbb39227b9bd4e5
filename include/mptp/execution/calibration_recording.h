/**
 * @file calibration_recording.h
 * @brief What a calibration run records, however it was recorded (the
 *        simulator in process, or a rosbag from any robot), and how it
 *        becomes the calibration fits' inputs (issue 12 item 4):
 *        - the true and the odometry pose tracks become one
 *          belief::OdometrySegment per motion between two standstills
 *          (segmentsBetweenStandstills);
 *        - the camera frames, with the true pose at each and the map's
 *          landmarks, become one belief::ObservationSample per tag that
 *          could have been seen, detected or not (observationSamples).
 *
 * Nothing here knows a camera or a motion model: "could have been seen" is a
 * deliberately wide geometric candidate set (in front, facing the robot, in
 * line of sight on the map), and the detection envelope is fitted inside it.
 */
#ifndef MPTP_EXECUTION_CALIBRATION_RECORDING_H
#define MPTP_EXECUTION_CALIBRATION_RECORDING_H

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mptp/belief/motion_calibration.h"
#include "mptp/belief/observation_calibration.h"
#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace execution {

/// @brief A pose at a time (a track's sample).
struct StampedPose {
  double time = 0.0;  ///< [s]
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< (x, y, theta)
};

/// @brief One tag the camera reported.
struct FrameDetection {
  int tag_id = -1;
  std::string landmark;   ///< world landmark id, "" if the camera did not say
  double range = 0.0;     ///< [m] measured
  double bearing = 0.0;   ///< [rad] measured
};

/// @brief One camera frame with the true pose at its capture time.
struct CalibrationFrame {
  double time = 0.0;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  std::vector<FrameDetection> detections;
};

/// @brief Which tags count as possibly seen (wider than any camera).
struct CandidateOptions {
  double max_range = 8.0;          ///< [m]
  double max_bearing = 1.2;        ///< [rad] |bearing| in the robot frame (69 deg)
  double max_viewing_angle = 1.45; ///< [rad] (83 deg)
  double tag_clearance = 0.15;     ///< [m] World::hasLineOfSight's
};

/// @brief Standstill detection.
struct StandstillOptions {
  /// A standstill is a run of true poses lasting at least min_duration that
  /// all stay within these of the run's mean pose: a tolerance on the pose,
  /// not on the speed between consecutive poses, so that a motion-capture
  /// track's jitter (0.5 mm at 100-200 Hz is 0.1 m/s pose to pose) does not
  /// look like motion. 5 mm and 10 mrad are ten times such jitter.
  double position_tolerance = 0.005;  ///< [m]
  double heading_tolerance = 0.01;    ///< [rad]
  double min_duration = 0.25;         ///< [s] a standstill lasts at least this
  /// A motion with a step faster than these is a teleport (the simulator's
  /// set_pose, a motion-capture glitch), not a control: it is dropped.
  double max_plausible_speed = 3.0;      ///< [m/s]
  double max_plausible_turn_rate = 10.0; ///< [rad/s]
};

/**
 * @brief One segment per motion between consecutive standstills of the true
 *        track: from the last still instant before the motion to the last
 *        still instant after it, with the odometry interpolated at both
 *        (linearly; headings on the circle). Motions the odometry track does
 *        not cover, with an implausibly fast step (a teleport), that moved
 *        less than the tolerances (a standstill broken by a glitch), or that
 *        the odometry does not see (within the same tolerances: not driven,
 *        e.g. the body settling after it was placed) are skipped; `dropped`
 *        counts them. kInputError if a track is not increasing in
 *        time or has a non-finite pose.
 */
Result<std::vector<belief::OdometrySegment>> segmentsBetweenStandstills(const std::vector<StampedPose>& truth,
                                                                         const std::vector<StampedPose>& odometry,
                                                                         const StandstillOptions& options = {},
                                                                         int* dropped = nullptr);

/// @brief The pose of a time-ordered track at `time`, interpolated; false
///        outside the track.
bool interpolatePose(const std::vector<StampedPose>& track, double time, Eigen::Vector3d* pose);

/// @brief Counts of observationSamples.
struct SampleCounts {
  int frames = 0;
  int candidates = 0;
  int detections = 0;
  int unmatched = 0;   ///< detections of a tag no landmark carries
  int outside = 0;     ///< detections outside the candidate set, left out
};

/**
 * @brief One sample per (frame, candidate landmark): its true geometry from
 *        the frame's true pose, and the frame's detection of it if any
 *        (matched by landmark id, else by tag id). Detections of a
 *        landmark outside the candidate set, and of an unknown tag, are
 *        counted and left out (a sample there would have no non-detections
 *        to compare with).
 */
std::vector<belief::ObservationSample> observationSamples(const std::vector<CalibrationFrame>& frames,
                                                          const world::World& world,
                                                          const CandidateOptions& options = {},
                                                          SampleCounts* counts = nullptr);

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_CALIBRATION_RECORDING_H
