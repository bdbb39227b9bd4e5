/**
 * @file motion_model.h
 * @brief The odometry motion model of the paper (Sec. "Motion and Sensor Model",
 *        eq. (odometry_model), the state-transition form of eq:odometry_model),
 *        after Thrun, Burgard and Fox, Probabilistic Robotics (2005), Sec. 5.4.
 *
 * State x = (x, y, theta) [m, m, rad]; control u = (drot1, dtrans, drot2)
 * [rad, m, rad]: rotate by drot1, translate by dtrans, rotate by drot2.
 *   x'     = x + dtrans cos(theta + drot1)
 *   y'     = y + dtrans sin(theta + drot1)
 *   theta' = theta + drot1 + drot2            (wrapped to (-pi, pi])
 */
#ifndef MPTP_BELIEF_MOTION_MODEL_H
#define MPTP_BELIEF_MOTION_MODEL_H

#include <Eigen/Core>

#include "mptp/belief/params.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

/// @brief Odometry motion model f(x, u), its Jacobians F, V and control noise W.
class MotionModel {
 public:
  /// Below this translation [m] a control is a turn on the spot.
  static constexpr double kTurnOnSpotThreshold = 1e-9;

  explicit MotionModel(const MotionNoise& noise = MotionNoise{});

  /// @brief f(x, u): the noise-free transition (paper eq. odometry_model).
  static Eigen::Vector3d transition(const Eigen::Vector3d& x, const Eigen::Vector3d& u);

  /**
   * @brief F = df/dx, the paper's F_k:
   *   [1 0 -dtrans sin(theta + drot1)]
   *   [0 1  dtrans cos(theta + drot1)]
   *   [0 0  1                        ]
   * (The paper's symbolic header prints d/dx(3) in the middle column; the
   * numeric matrix, reproduced here, is the derivative w.r.t. x(1), x(2), x(3).)
   */
  static Eigen::Matrix3d stateJacobian(const Eigen::Vector3d& x, const Eigen::Vector3d& u);

  /**
   * @brief V = df/du, the paper's V_k:
   *   [-dtrans sin(theta + drot1)  cos(theta + drot1)  0]
   *   [ dtrans cos(theta + drot1)  sin(theta + drot1)  0]
   *   [ 1                          0                   1]
   */
  static Eigen::Matrix3d controlJacobian(const Eigen::Vector3d& x, const Eigen::Vector3d& u);

  /**
   * @brief W, the control-space noise covariance, exactly as printed in the paper:
   *   W = diag(alpha1 drot1^2 + alpha2 dtrans^2,
   *            alpha3 dtrans^2 + alpha4 (drot1^2 + drot2^2),
   *            alpha2 dtrans^2 + alpha1 drot2^2).
   * The alphas are indexed as in Thrun et al. 2005, Table 5.6 (alpha1: rot from
   * rot, alpha2: rot from trans, alpha3: trans from trans, alpha4: trans from
   * rot), which is what the paper prints; other conventions (e.g. the first
   * edition's standard-deviation form) are not used. Units: [rad^2, m^2, rad^2].
   */
  Eigen::Matrix3d controlNoise(const Eigen::Vector3d& u) const;

  /// @brief The time [s] control u takes at the nominal speeds:
  ///        (|drot1| + |drot2|) / angular + dtrans / linear.
  double controlDuration(const Eigen::Vector3d& u) const;

  /**
   * @brief The heading-rate bias's effect on one control, as control-space
   *        noise: sigma_b^2 T^2 w w^T, T = controlDuration(u), w = (1/2, 0,
   *        1/2) (the drifting heading bends a straight run as a rotation of
   *        b T / 2 before and after it) or (1, 0, 0) for a turn on the spot.
   *        Zero without a bias (heading_bias_stddev 0). This is the bias
   *        drawn anew for every control, i.e. not tracked as a state: what
   *        the planner's Ekf assumes (OdometrySegmentEkf tracks it instead).
   */
  Eigen::Matrix3d biasNoise(const Eigen::Vector3d& u) const;

  /// @brief R = V (W + biasNoise) V^T, the linearised process noise in state
  ///        space (eq:predict; V W V^T for the paper's model).
  Eigen::Matrix3d processNoise(const Eigen::Vector3d& x, const Eigen::Vector3d& u) const;

  /**
   * @brief Draws a successor of x under the true noisy motion, as Thrun's
   *        sample_motion_model_odometry: each control component is perturbed by
   *        an independent zero-mean normal with the variance in W, then f is
   *        applied. The sampled spread therefore matches W (and, to first
   *        order, V W V^T) — the model the EKF assumes.
   */
  Eigen::Vector3d sample(const Eigen::Vector3d& x, const Eigen::Vector3d& u, Random& rng) const;

  /**
   * @brief The straight-line control taking pose a to pose b:
   *   drot1 = wrap(atan2(dy, dx) - theta_a), dtrans = |b - a|,
   *   drot2 = wrap(theta_b - theta_a - drot1).
   * If dtrans < kTurnOnSpotThreshold the motion is a turn on the spot:
   * drot1 = wrap(theta_b - theta_a), dtrans = 0, drot2 = 0. Never divides.
   */
  static Eigen::Vector3d controlBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

  const MotionNoise& noise() const { return noise_; }

 private:
  MotionNoise noise_;
};

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_MOTION_MODEL_H
