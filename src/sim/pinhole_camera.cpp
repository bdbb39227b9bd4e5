#include "mptp/sim/pinhole_camera.h"

#include <cmath>

namespace mptp {
namespace sim {

Eigen::Matrix3d Intrinsics::matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

PinholeCamera::PinholeCamera(const Intrinsics& intrinsics, const CameraMount& mount)
    : intrinsics_(intrinsics), mount_(mount) {
  // Camera body frame (x along the optical axis, y left, z up) in base_link.
  const Eigen::Matrix3d body = (Eigen::AngleAxisd(mount.yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(mount.pitch, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  // Optical axes expressed in the body frame: x_opt = -y_body, y_opt = -z_body,
  // z_opt = x_body.
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  base_from_optical_.linear() = body * body_from_optical;
  base_from_optical_.translation() = Eigen::Vector3d(mount.x, mount.y, mount.z);
}

Eigen::Isometry3d PinholeCamera::mapFromOptical(const Eigen::Vector3d& robot_pose) const {
  Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
  map_from_base.linear() =
      Eigen::AngleAxisd(robot_pose(2), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  map_from_base.translation() = Eigen::Vector3d(robot_pose(0), robot_pose(1), 0.0);
  return map_from_base * base_from_optical_;
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p) const {
  if (!(p.z() >= kNearPlane)) return std::nullopt;
  return Eigen::Vector2d(intrinsics_.fx * p.x() / p.z() + intrinsics_.cx,
                         intrinsics_.fy * p.y() / p.z() + intrinsics_.cy);
}

bool PinholeCamera::inImage(const Eigen::Vector2d& px, double margin) const {
  return px.x() >= -0.5 + margin && px.y() >= -0.5 + margin &&
         px.x() <= intrinsics_.width - 0.5 - margin && px.y() <= intrinsics_.height - 0.5 - margin;
}

}  // namespace sim
}  // namespace mptp
