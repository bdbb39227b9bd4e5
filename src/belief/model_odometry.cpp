#include "mptp/belief/model_odometry.h"

#include <cmath>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

namespace {
MotionNoise scaled(MotionNoise n, double s) {
  n.alpha1 *= s;
  n.alpha2 *= s;
  n.alpha3 *= s;
  n.alpha4 *= s;
  return n;
}
}  // namespace

ModelOdometry::ModelOdometry(const MotionNoise& noise, const ModelOdometryOptions& options,
                             std::uint64_t seed)
    : model_(scaled(noise, options.noise_scale)), options_(options), rng_(seed) {
  reset(Eigen::Vector3d::Zero());
}

void ModelOdometry::reset(const Eigen::Vector3d& true_pose, const Eigen::Vector3d& odom_pose) {
  true_last_ = true_pose;
  odom_ = odom_pose;
  segments_ = 0;
  startSegment();
}

void ModelOdometry::startSegment() {
  true_start_ = true_last_;
  odom_start_ = odom_;
  path_length_ = 0.0;
  rotation_sum_ = 0.0;
  z_drawn_ = false;  // drawn on the segment's first update
  ++segments_;
}

const Eigen::Vector3d& ModelOdometry::update(const Eigen::Vector3d& true_pose) {
  const Eigen::Vector2d step = true_pose.head<2>() - true_last_.head<2>();
  const double step_rot = std::abs(mptp::wrapAngle(true_pose(2) - true_last_(2)));
  Eigen::Vector3d u = MotionModel::controlBetween(true_start_, true_pose);
  const double path = path_length_ + step.norm();
  const double rot = rotation_sum_ + step_rot;
  const bool cut = path - u(1) > options_.path_tolerance ||
                   std::abs(rot - (std::abs(u(0)) + std::abs(u(2)))) > options_.rotation_tolerance ||
                   (options_.max_segment_length > 0.0 && u(1) > options_.max_segment_length);
  if (cut && (path_length_ > 0.0 || rotation_sum_ > 0.0)) {
    // Close the segment at the last sample (odom_ is its odometry pose) and
    // account this step to a fresh one, so the output never jumps.
    startSegment();
    u = MotionModel::controlBetween(true_start_, true_pose);
    path_length_ = step.norm();
    rotation_sum_ = step_rot;
  } else {
    path_length_ = path;
    rotation_sum_ = rot;
  }
  if (!z_drawn_) {
    // Same order as MotionModel::sample draws its three normals.
    const auto n = drawLastFirst<3>([&](std::size_t) { return rng_.normal(); });
    z_ = Eigen::Vector3d(n[0], n[1], n[2]);
    z_drawn_ = true;
  }
  const Eigen::Vector3d sd = model_.controlNoise(u).diagonal().cwiseSqrt();
  odom_ = MotionModel::transition(odom_start_, u + sd.cwiseProduct(z_));
  true_last_ = true_pose;
  return odom_;
}

void ModelOdometry::beginSegment(const Eigen::Vector3d& true_pose) {
  update(true_pose);
  startSegment();
}

}  // namespace belief
}  // namespace mptp
