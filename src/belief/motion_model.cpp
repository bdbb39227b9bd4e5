#include "mptp/belief/motion_model.h"

#include <cmath>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

MotionModel::MotionModel(const MotionNoise& noise) : noise_(noise) {}

Eigen::Vector3d MotionModel::transition(const Eigen::Vector3d& x, const Eigen::Vector3d& u) {
  const double heading = x(2) + u(0);
  return Eigen::Vector3d(x(0) + u(1) * std::cos(heading), x(1) + u(1) * std::sin(heading),
                         wrapAngle(x(2) + u(0) + u(2)));
}

Eigen::Matrix3d MotionModel::stateJacobian(const Eigen::Vector3d& x, const Eigen::Vector3d& u) {
  const double heading = x(2) + u(0);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -u(1) * std::sin(heading);
  f(1, 2) = u(1) * std::cos(heading);
  return f;
}

Eigen::Matrix3d MotionModel::controlJacobian(const Eigen::Vector3d& x, const Eigen::Vector3d& u) {
  const double heading = x(2) + u(0);
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  Eigen::Matrix3d v;
  v << -u(1) * s, c, 0.0,  //
      u(1) * c, s, 0.0,    //
      1.0, 0.0, 1.0;
  return v;
}

Eigen::Matrix3d MotionModel::controlNoise(const Eigen::Vector3d& u) const {
  const double rot1_sq = u(0) * u(0);
  const double trans_sq = u(1) * u(1);
  const double rot2_sq = u(2) * u(2);
  // As printed in the paper (Thrun 2005 Table 5.6 indexing): note that alpha2
  // (not alpha3) couples translation into both rotations, and alpha4 couples
  // both rotations into the translation.
  Eigen::Matrix3d w = Eigen::Matrix3d::Zero();
  w(0, 0) = noise_.alpha1 * rot1_sq + noise_.alpha2 * trans_sq;
  w(1, 1) = noise_.alpha3 * trans_sq + noise_.alpha4 * (rot1_sq + rot2_sq);
  w(2, 2) = noise_.alpha2 * trans_sq + noise_.alpha1 * rot2_sq;
  return w;
}

Eigen::Matrix3d MotionModel::processNoise(const Eigen::Vector3d& x,
                                          const Eigen::Vector3d& u) const {
  const Eigen::Matrix3d v = controlJacobian(x, u);
  return v * (controlNoise(u) + biasNoise(u)) * v.transpose();
}

double MotionModel::controlDuration(const Eigen::Vector3d& u) const {
  return (std::abs(u(0)) + std::abs(u(2))) / noise_.nominal_angular_speed +
         std::abs(u(1)) / noise_.nominal_linear_speed;
}

Eigen::Matrix3d MotionModel::biasNoise(const Eigen::Vector3d& u) const {
  if (!(noise_.heading_bias_stddev > 0.0)) return Eigen::Matrix3d::Zero();
  const double t = controlDuration(u);
  const Eigen::Vector3d w =
      u(1) < kTurnOnSpotThreshold ? Eigen::Vector3d(1.0, 0.0, 0.0) : Eigen::Vector3d(0.5, 0.0, 0.5);
  const double s = noise_.heading_bias_stddev * t;
  return (s * s) * w * w.transpose();
}

Eigen::Vector3d MotionModel::sample(const Eigen::Vector3d& x, const Eigen::Vector3d& u,
                                    Random& rng) const {
  const Eigen::Matrix3d w = controlNoise(u);
  // Thrun's algorithm subtracts the sample; the distribution is symmetric, so
  // adding is the same model.
  const auto n = drawLastFirst<3>([&](std::size_t i) { return rng.normal(0.0, std::sqrt(w(i, i))); });
  const Eigen::Vector3d noisy(u(0) + n[0], u(1) + n[1], u(2) + n[2]);
  return transition(x, noisy);
}

Eigen::Vector3d MotionModel::controlBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double dx = b(0) - a(0);
  const double dy = b(1) - a(1);
  const double trans = std::hypot(dx, dy);
  if (!(trans >= kTurnOnSpotThreshold)) {
    return Eigen::Vector3d(wrapAngle(b(2) - a(2)), 0.0, 0.0);
  }
  const double rot1 = wrapAngle(std::atan2(dy, dx) - a(2));
  const double rot2 = wrapAngle(b(2) - a(2) - rot1);
  return Eigen::Vector3d(rot1, trans, rot2);
}

}  // namespace belief
}  // namespace mptp
