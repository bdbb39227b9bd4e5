/**
 * @file pinhole_camera.h
 * @brief The simulated camera's geometry: a distortion-free pinhole model
 *        (intrinsics from config/camera.yaml) and its mounting on the robot.
 *
 * Frames (REP-103/105): the map frame and the robot's base_link are x forward,
 * y left, z up; the camera's optical frame is x right, y down, z along the
 * optical axis (the convention of OpenCV and apriltag's estimate_tag_pose).
 * Pixel coordinates follow OpenCV: the centre of pixel (u, v) is at the
 * integer coordinates (u, v), so the image spans [-0.5, width - 0.5].
 */
#ifndef MPTP_SIM_PINHOLE_CAMERA_H
#define MPTP_SIM_PINHOLE_CAMERA_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>


namespace mptp {
namespace sim {

/// @brief Pinhole intrinsics [px], no distortion. Defaults: the standard
///        Kinect/Xtion RGB calibration, VGA (ROS openni/freenect camera_info).
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;  ///< principal point at the image centre, (width - 1) / 2
  double cy = 239.5;  ///< (height - 1) / 2
  /// @brief The 3x3 camera matrix K.
  Eigen::Matrix3d matrix() const;
};

/**
 * @brief Where the camera sits on the robot (base_link): the position of its
 *        optical centre and the direction of its optical axis.
 *
 * Defaults: on the robot's vertical axis at 0.4 m, the height of the worlds'
 * tag centres (a TurtleBot 2 with the camera on its top plate), looking along
 * the heading. With x = y = 0 the range and bearing the camera measures are
 * those of the planner's observation model exactly.
 */
struct CameraMount {
  double x = 0.0;      ///< [m] forward of the robot centre
  double y = 0.0;      ///< [m] left of the robot centre
  double z = 0.4;      ///< [m] above the floor
  double yaw = 0.0;    ///< [rad] optical axis relative to the heading, about +z (left)
  double pitch = 0.0;  ///< [rad] about the camera's +y (left) axis; > 0 tilts it down
};

/// @brief A pinhole camera mounted on a planar robot.
class PinholeCamera {
 public:
  /// Points closer than this along the optical axis [m] are not projected.
  static constexpr double kNearPlane = 0.01;

  PinholeCamera() = default;
  PinholeCamera(const Intrinsics& intrinsics, const CameraMount& mount);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  const CameraMount& mount() const { return mount_; }

  /// @brief Transform from the optical frame to base_link.
  const Eigen::Isometry3d& baseFromOptical() const { return base_from_optical_; }
  /// @brief Transform from the optical frame to the map for robot pose (x, y, theta).
  Eigen::Isometry3d mapFromOptical(const Eigen::Vector3d& robot_pose) const;

  /// @brief Pixel of a point in the optical frame; nullopt if z < kNearPlane.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_optical) const;
  /// @brief True if the pixel lies inside the image, `margin` px from its edges.
  bool inImage(const Eigen::Vector2d& pixel, double margin = 0.0) const;

 private:
  Intrinsics intrinsics_;
  CameraMount mount_;
  Eigen::Isometry3d base_from_optical_ = Eigen::Isometry3d::Identity();
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_PINHOLE_CAMERA_H
