#include "mptp/belief/observation_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

ObservationModel::ObservationModel(const ObservationNoise& noise) : noise_(noise) {}

Eigen::Vector2d ObservationModel::observe(const Eigen::Vector3d& x,
                                          const Eigen::Vector2d& landmark) {
  const double dx = landmark(0) - x(0);
  const double dy = landmark(1) - x(1);
  // atan2(0, 0) is 0 (not an error), so this is total.
  return Eigen::Vector2d(std::hypot(dx, dy), wrapAngle(std::atan2(dy, dx) - x(2)));
}

Eigen::Matrix<double, 2, 3> ObservationModel::jacobian(const Eigen::Vector3d& x,
                                                       const Eigen::Vector2d& landmark) {
  const double dx = landmark(0) - x(0);
  const double dy = landmark(1) - x(1);
  const double r = std::max(std::hypot(dx, dy), kMinRange);
  const double r2 = r * r;
  Eigen::Matrix<double, 2, 3> h;
  h << -dx / r, -dy / r, 0.0,  //
      dy / r2, -dx / r2, -1.0;
  return h;
}

Eigen::Vector2d ObservationModel::expected(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark) const {
  return expected(x, landmark, std::numeric_limits<double>::quiet_NaN());
}

Eigen::Vector2d ObservationModel::expected(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark,
                                           double landmark_yaw) const {
  Eigen::Vector2d z = observe(x, landmark);
  // NaN (facing unknown, or no table): bias(r) alone.
  const double psi = std::isfinite(landmark_yaw) && !noise_.range_bias_by_viewing.empty()
                         ? viewingAngle(x.head<2>(), landmark, landmark_yaw)
                         : std::numeric_limits<double>::quiet_NaN();
  z += noise_.bias(z(0), psi);
  z(1) = wrapAngle(z(1));
  return z;
}

Eigen::Matrix<double, 2, 3> ObservationModel::expectedJacobian(const Eigen::Vector3d& x,
                                                               const Eigen::Vector2d& landmark) const {
  Eigen::Matrix<double, 2, 3> h = jacobian(x, landmark);
  h.row(0) *= 1.0 + noise_.rangeBiasDerivative(observe(x, landmark)(0));
  return h;
}

bool ObservationModel::isDegenerate(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark) {
  return !(std::hypot(landmark(0) - x(0), landmark(1) - x(1)) >= kMinRange);
}

Eigen::Matrix2d ObservationModel::noiseCovariance(double range) const {
  const double sr = noise_.sigmaRange(std::max(range, 0.0));
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  q(0, 0) = sr * sr;
  q(1, 1) = noise_.sigma_phi * noise_.sigma_phi;
  return q;
}

Eigen::Vector2d ObservationModel::simulate(const Eigen::Vector3d& x,
                                           const Eigen::Vector2d& landmark, Random& rng) const {
  const Eigen::Vector2d z = expected(x, landmark);
  const Eigen::Matrix2d q = noiseCovariance(observe(x, landmark)(0));
  const auto n = drawLastFirst<2>([&](std::size_t i) { return rng.normal(0.0, std::sqrt(q(i, i))); });
  return Eigen::Vector2d(z(0) + n[0], wrapAngle(z(1) + n[1]));
}

double viewingAngle(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& tag_xy,
                    double tag_yaw) {
  const Eigen::Vector2d to_robot = robot_xy - tag_xy;
  return std::abs(wrapAngle(std::atan2(to_robot(1), to_robot(0)) - tag_yaw));
}

bool isDetectable(const SensingLimits& limits, const Eigen::Vector3d& pose,
                  const Eigen::Vector2d& tag_xy, double tag_yaw) {
  const Eigen::Vector2d z = ObservationModel::observe(pose, tag_xy);
  return limits.canDetect(z(0), z(1), viewingAngle(pose.head<2>(), tag_xy, tag_yaw));
}

}  // namespace belief
}  // namespace mptp
