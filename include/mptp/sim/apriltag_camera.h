/**
 * @file apriltag_camera.h
 * @brief The simulated AprilTag camera (issue 7, item 2): renders the world's
 *        tag36h11 landmarks as the robot's camera would see them from the
 *        robot's true pose, runs libapriltag on the image, and turns each
 *        detected tag pose into the range-bearing measurement of the paper's
 *        observation model (Sec. "Motion and Sensor Model", eq. sensor_model).
 *
 * Everything about the camera (intrinsics, mounting, image formation,
 * detector) is config/camera.yaml. It draws every tag inside its frustum that
 * no wall, door or other robot hides, and libapriltag alone decides what is
 * detected: nothing here knows the planner's sensing model, whose limits are
 * calibrated from this camera's detections (issue 12).
 *
 * Range and bearing are computed from the *detected* pose, never from the
 * ground truth: the tag centre estimated in the optical frame is moved into
 * base_link through the mounting, then r = |(x, y)|, phi = atan2(y, x).
 */
#ifndef MPTP_SIM_APRILTAG_CAMERA_H
#define MPTP_SIM_APRILTAG_CAMERA_H

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mptp/common/random.h"
#include "mptp/common/status.h"
#include "mptp/sim/pinhole_camera.h"
#include "mptp/sim/tag_detector.h"
#include "mptp/sim/tag_renderer.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {

/// @brief Everything the simulated camera needs (see config/camera.yaml).
struct AprilTagCameraConfig {
  Intrinsics intrinsics;
  CameraMount mount;
  RenderOptions render;
  DetectorOptions detector;
  /// [m] tags farther from the camera are not drawn: a cost cut, set where
  /// a tag spans under a pixel per cell (the detector cannot find it).
  double max_range = 20.0;
  double tag_clearance = 0.15;  ///< [m] for the default line-of-sight test (World::hasLineOfSight)
};

/// @brief Checks every field.
Status validateCameraConfig(const AprilTagCameraConfig& config);

/**
 * @brief Parses config/camera.yaml text (sections intrinsics, mount, render,
 *        detector, drawing; every key optional with the defaults of the
 *        structs; unknown keys are errors naming the key and line:column).
 */
Result<AprilTagCameraConfig> parseCameraConfig(const std::string& yaml_text,
                                               const std::string& source_name);

/// @brief Loads config/camera.yaml.
Result<AprilTagCameraConfig> loadCameraConfig(const std::string& camera_yaml_path);

/// @brief One measurement: a decoded tag mapped to its landmark.
struct Detection {
  int tag_id = -1;
  std::string landmark;          ///< World landmark id carrying this tag
  double range = 0.0;            ///< [m] planar distance robot centre -> tag centre, detected
  double bearing = 0.0;          ///< [rad] in base_link, (-pi, pi], detected
  double decision_margin = 0.0;
  int hamming = 0;
  Eigen::Vector2d center{0, 0};  ///< [px]
  std::array<Eigen::Vector2d, 4> corners;  ///< [px], apriltag order
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< tag -> optical frame
  Eigen::Vector3d translation{0, 0, 0};  ///< tag centre in the optical frame [m]
  Eigen::Vector3d position_base{0, 0, 0};  ///< tag centre in base_link [m]
  double pose_error = 0.0;

  /// @brief (range, bearing), as the EKF's observation z.
  Eigen::Vector2d measurement() const { return Eigen::Vector2d(range, bearing); }
};

/// @brief A tag that was drawn, with its true geometry.
struct RenderedTag {
  int tag_id = -1;
  std::string landmark;
  TagProjection projection;
  double range = 0.0;          ///< [m] true, robot centre -> tag centre, planar
  double bearing = 0.0;        ///< [rad] true, base_link
  double viewing_angle = 0.0;  ///< [rad] true, |angle| between the tag's facing and the direction to the robot
};

/// @brief The true planar geometry of a tag seen from a robot pose:
///        (range [m], bearing [rad], viewing angle [rad]).
Eigen::Vector3d tagGeometry(const Eigen::Vector3d& robot_pose, const world::Landmark& landmark);

/// @brief The full output of one capture.
struct CaptureResult {
  std::vector<Detection> detections;  ///< sorted by tag id
  std::vector<RenderedTag> rendered;  ///< the tags drawn, in landmark order
  cv::Mat image;                      ///< CV_8UC1, the camera's size
};

/**
 * @brief Line-of-sight test between two map points (from: the camera's optical
 *        centre, to: the tag centre): true if nothing blocks the ray. The
 *        Bullet simulator injects its ray test; the default is
 *        World::hasLineOfSight on the occupancy grid and closed doors.
 */
using LineOfSightTest =
    std::function<bool(const Eigen::Vector3d& from, const Eigen::Vector3d& to)>;

/**
 * @brief The simulated camera: render the visible tags, detect, measure.
 *
 * Typical use (ROS-free):
 * @code
 *   auto config = sim::loadCameraConfig("config/camera.yaml");
 *   auto camera = sim::AprilTagCamera::create(*config);
 *   camera->setLineOfSightTest(bullet_ray_test);  // optional; default: the world's grid
 *   mptp::Random rng(seed);
 *   for (const sim::Detection& d : camera->capture(true_pose, world, rng))
 *     ekf.update(d.measurement(), landmark_of(d.landmark));
 * @endcode
 * Not thread-safe (the detector and the texture cache are stateful); use one
 * camera per thread. Move-only.
 */
class AprilTagCamera {
 public:
  /// @brief A camera; kInputError on an invalid configuration.
  static Result<AprilTagCamera> create(const AprilTagCameraConfig& config);

  /// @brief Replaces the configuration (the camera is unchanged on error).
  Status configure(const AprilTagCameraConfig& config);
  const AprilTagCameraConfig& config() const { return config_; }
  const PinholeCamera& pinhole() const { return pinhole_; }

  /// @brief Injects the occlusion test; an empty function restores the default.
  void setLineOfSightTest(LineOfSightTest test) { line_of_sight_ = std::move(test); }
  /// @brief Door state used by the default line-of-sight test.
  void setDoorState(const world::DoorState& doors) { doors_ = doors; }

  /**
   * @brief The tags that would be drawn from the true pose (x, y, theta):
   *        printed side facing and in front of the camera, within max_range,
   *        not occluded, and at least partly inside the image. Occlusion: the injected test, else
   *        World::hasLineOfSight.
   */
  std::vector<RenderedTag> visibleTags(const Eigen::Vector3d& truth,
                                       const world::World& world) const;
  /// @brief As above for a plain landmark list; occlusion only by the
  ///        injected test (none if unset).
  std::vector<RenderedTag> visibleTags(const Eigen::Vector3d& truth,
                                       const std::vector<world::Landmark>& landmarks) const;

  /// @brief Renders, detects and measures. Detections of tag ids no landmark
  ///        carries are dropped; a tag id carried twice maps to the first
  ///        landmark. `yaw_rate` [rad/s]: the robot's true yaw rate during
  ///        the exposure (motion blur).
  Result<CaptureResult> captureDetailed(const Eigen::Vector3d& truth, const world::World& world,
                                        mptp::Random& rng, double yaw_rate = 0.0);
  /// @brief As above for a plain landmark list (occlusion as in visibleTags).
  Result<CaptureResult> captureDetailed(const Eigen::Vector3d& truth,
                                        const std::vector<world::Landmark>& landmarks,
                                        mptp::Random& rng, double yaw_rate = 0.0);

  /// @brief As captureDetailed, returning only the detections (empty on
  ///        error) and optionally the image.
  std::vector<Detection> capture(const Eigen::Vector3d& truth, const world::World& world,
                                 mptp::Random& rng, cv::Mat* image_out = nullptr,
                                 double yaw_rate = 0.0);

 private:
  AprilTagCamera(const AprilTagCameraConfig& config, TagRenderer renderer,
                 TagDetector detector);
  /// Occlusion test with access to the landmark (for World::hasLineOfSight).
  using Occlusion = std::function<bool(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                       const world::Landmark& landmark)>;
  std::vector<RenderedTag> visible(const Eigen::Vector3d& truth,
                                   const std::vector<world::Landmark>& landmarks,
                                   const Occlusion& clear) const;
  Result<CaptureResult> captureWith(const Eigen::Vector3d& truth,
                                    const std::vector<world::Landmark>& landmarks,
                                    const Occlusion& clear, mptp::Random& rng, double yaw_rate);
  Occlusion occlusionFor(const world::World* world) const;

  AprilTagCameraConfig config_;
  PinholeCamera pinhole_;
  TagRenderer renderer_;
  TagDetector detector_;
  LineOfSightTest line_of_sight_;
  world::DoorState doors_;
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_APRILTAG_CAMERA_H
