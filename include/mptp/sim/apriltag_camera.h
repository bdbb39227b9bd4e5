/**
 * @file apriltag_camera.h
 * @brief The simulated AprilTag camera (issue 7, item 2): renders the world's
 *        tag36h11 landmarks as the robot's camera would see them from the
 *        robot's true pose, runs libapriltag on the image, and turns each
 *        detected tag pose into the range-bearing measurement of the paper's
 *        observation model (Sec. "Motion and Sensor Model", eq. sensor_model).
 *
 * The intrinsics and the tag-size thresholds are belief::CameraParams — the
 * `camera` section of config/belief.yaml that the planner derives its sensing
 * limits from (belief::deriveSensingLimits) — so the camera and the planner
 * share one camera. The rest (mounting, image formation, detector) is
 * config/camera.yaml.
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

#include "mptp/belief/params.h"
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
  belief::CameraParams camera;  ///< from config/belief.yaml's `camera` section
  CameraMount mount;
  RenderOptions render;
  DetectorOptions detector;
  /// Render only tags a robot at the true pose can detect according to
  /// belief::SensingLimits derived from `camera` with the landmark's own
  /// tag_size (range, field of view, viewing angle). Off: every tag in front
  /// of the camera within max_range is drawn, and the detector alone decides.
  bool gate_with_sensing_limits = true;
  double max_range = 20.0;      ///< [m] tags farther from the camera are never drawn
  double tag_clearance = 0.15;  ///< [m] for the default line-of-sight test (World::hasLineOfSight)
};

/// @brief Checks every field (camera via belief::validateCamera).
Status validateCameraConfig(const AprilTagCameraConfig& config);

/**
 * @brief Parses config/camera.yaml text (sections mount, render, detector,
 *        gating; every key optional with the defaults of the structs; unknown
 *        keys are errors naming the key and line:column). The intrinsics are
 *        not in this file: `camera` is taken as given.
 */
Result<AprilTagCameraConfig> parseCameraConfig(const std::string& yaml_text,
                                               const std::string& source_name,
                                               const belief::CameraParams& camera);

/// @brief Loads camera.yaml, with the camera section of belief.yaml (loadBeliefParams).
Result<AprilTagCameraConfig> loadCameraConfig(const std::string& camera_yaml_path,
                                              const std::string& belief_yaml_path);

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

  /// @brief (range, bearing), the z of belief::ObservationModel.
  Eigen::Vector2d measurement() const { return Eigen::Vector2d(range, bearing); }
};

/// @brief A tag that was drawn, with its true geometry.
struct RenderedTag {
  int tag_id = -1;
  std::string landmark;
  TagProjection projection;
  double range = 0.0;          ///< [m] true, robot centre -> tag centre, planar
  double bearing = 0.0;        ///< [rad] true, base_link
  double viewing_angle = 0.0;  ///< [rad] true, see belief::viewingAngle
};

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
 *   auto config = sim::loadCameraConfig("config/camera.yaml", "config/belief.yaml");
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
   *        inside the sensing limits when gating, not occluded, and at least
   *        partly inside the image. Occlusion: the injected test, else
   *        World::hasLineOfSight.
   */
  std::vector<RenderedTag> visibleTags(const Eigen::Vector3d& truth,
                                       const world::World& world) const;
  /// @brief As above for a plain landmark list; occlusion only by the
  ///        injected test (none if unset).
  std::vector<RenderedTag> visibleTags(const Eigen::Vector3d& truth,
                                       const std::vector<world::Landmark>& landmarks) const;

  /// @brief Renders, detects and measures. Detections of tag ids no landmark
  ///        carries are dropped; a tag id carried twice maps to the first landmark.
  Result<CaptureResult> captureDetailed(const Eigen::Vector3d& truth, const world::World& world,
                                        mptp::Random& rng);
  /// @brief As above for a plain landmark list (occlusion as in visibleTags).
  Result<CaptureResult> captureDetailed(const Eigen::Vector3d& truth,
                                        const std::vector<world::Landmark>& landmarks,
                                        mptp::Random& rng);

  /// @brief As captureDetailed, returning only the detections (empty on
  ///        error) and optionally the image.
  std::vector<Detection> capture(const Eigen::Vector3d& truth, const world::World& world,
                                 mptp::Random& rng, cv::Mat* image_out = nullptr);

  /// @brief Sensing limits of the camera for a tag of the given edge [m].
  belief::SensingLimits limitsFor(double tag_size) const;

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
                                    const Occlusion& clear, mptp::Random& rng);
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
