/**
 * @file observation_model.h
 * @brief The range-bearing landmark observation model of the paper (Sec.
 *        "Motion and Sensor Model", eq. (sensor_model), the measurement-function
 *        form of eq:measurement_model), and AprilTag detectability.
 *
 * For robot pose x = (x, y, theta) and landmark l = (lx, ly), dx = lx - x,
 * dy = ly - y:
 *   r   = sqrt(dx^2 + dy^2)                      [m]
 *   phi = wrap(atan2(dy, dx) - theta)            [rad], in (-pi, pi]
 * with noise v ~ N(0, Q), Q = diag(sigma_r(r)^2, sigma_phi^2),
 * sigma_r(r) = sigma_r0 + k_r r + k_r2 r^2 (k_r = k_r2 = 0: the paper's constant Q).
 */
#ifndef MPTP_BELIEF_OBSERVATION_MODEL_H
#define MPTP_BELIEF_OBSERVATION_MODEL_H

#include <Eigen/Core>

#include "mptp/belief/params.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

/// @brief Range-bearing observation model h(x, l), its Jacobian H and noise Q.
class ObservationModel {
 public:
  /// Below this robot-landmark distance [m] the bearing is undefined.
  static constexpr double kMinRange = 1e-9;

  explicit ObservationModel(const ObservationNoise& noise = ObservationNoise{});

  /// @brief h(x, l) = (r, phi). Total: at r = 0 it returns (0, wrap(-theta)).
  static Eigen::Vector2d observe(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark);

  /**
   * @brief H = dh/dx, the paper's H_k:
   *   [-dx/r    -dy/r     0]
   *   [ dy/r^2  -dx/r^2  -1]
   * r is clamped to kMinRange so the result is always finite; callers should
   * reject degenerate geometry first (isDegenerate), as Ekf::update does.
   */
  static Eigen::Matrix<double, 2, 3> jacobian(const Eigen::Vector3d& x,
                                              const Eigen::Vector2d& landmark);

  /// @brief The expected measurement h(x, l) + bias(r) (ObservationNoise's
  ///        calibrated bias; = observe for an unbiased model); bearing wrapped.
  Eigen::Vector2d expected(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark) const;
  /// @brief As above with the landmark's facing yaw known (NaN: unknown): the
  ///        bias includes its viewing-angle term (ObservationNoise::viewingBias).
  Eigen::Vector2d expected(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark, double landmark_yaw) const;

  /// @brief d expected / dx = diag(1 + d(range bias)/dr, 1) H.
  Eigen::Matrix<double, 2, 3> expectedJacobian(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark) const;

  /// @brief True if the landmark is (numerically) at the robot's position.
  static bool isDegenerate(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark);

  /// @brief Q at range r: diag(sigma_r(r)^2, sigma_phi^2), sigma_r(r) = sigma_r0 + k_r r + k_r2 r^2.
  Eigen::Matrix2d noiseCovariance(double range) const;

  /**
   * @brief A simulated measurement expected(x, l) + v, v ~ N(0, Q(r)) with Q taken at
   *        the true range; the bearing is wrapped. Used to simulate future
   *        observations while planning (paper Sec. on belief-space PRM).
   */
  Eigen::Vector2d simulate(const Eigen::Vector3d& x, const Eigen::Vector2d& landmark,
                           Random& rng) const;

  const ObservationNoise& noise() const { return noise_; }

 private:
  ObservationNoise noise_;
};

/**
 * @brief Viewing angle of a tag [rad, in [0, pi]]: the angle between the tag's
 *        facing direction (its outward normal, yaw `tag_yaw` in the map) and the
 *        direction from the tag to the robot. 0 = seen face-on.
 */
double viewingAngle(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& tag_xy, double tag_yaw);

/// @brief Whether a robot at `pose` can detect the tag at `tag_xy` facing
///        `tag_yaw` (range, field of view and viewing angle; occlusion is the
///        caller's concern). See SensingLimits::canDetect.
bool isDetectable(const SensingLimits& limits, const Eigen::Vector3d& pose,
                  const Eigen::Vector2d& tag_xy, double tag_yaw);

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_OBSERVATION_MODEL_H
