/**
 * @file ekf.h
 * @brief Extended Kalman filter on SE(2) beliefs: the paper's prediction
 *        (eq:predict) and landmark update (eq:update), plus consistency helpers
 *        (NEES and chi-square bounds) for Monte Carlo tests.
 *
 * predict:  mu' = f(mu, u),  Sigma' = F Sigma F^T + V W V^T            (eq:predict)
 *           (plus V B V^T, B = MotionModel::biasNoise, for a model with a
 *           heading-rate bias: this filter does not carry the bias as a
 *           state, it takes its prior effect per control as noise)
 * update:   nu = z - (h(mu') + bias)  (bearing wrapped; the calibrated
 *           measurement bias, 0 for the paper's model),  S = H Sigma' H^T + Q,
 *           K = Sigma' H^T S^-1,  mu = mu' + K nu  (theta wrapped),
 *           Sigma = (I - K H) Sigma' (I - K H)^T + K Q K^T             (eq:update)
 * The covariance update is the Joseph form, algebraically equal to the paper's
 * (I - K H) Sigma' for the optimal gain but symmetric positive semi-definite
 * by construction under rounding; the result is also symmetrised.
 */
#ifndef MPTP_BELIEF_EKF_H
#define MPTP_BELIEF_EKF_H

#include <Eigen/Core>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/status.h"

namespace mptp {
namespace belief {

/// @brief A Gaussian belief b[X] ~ N(mean, cov) over the pose (x, y, theta).
struct Belief {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< [m, m, rad], theta in (-pi, pi]
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();   ///< [m^2 .. rad^2]

  /// @brief trace(Sigma), the paper's uncertainty cost c_Sigma (mixes m^2 and rad^2).
  double trace() const { return cov.trace(); }
};

/// @brief EKF over a MotionModel and an ObservationModel.
class Ekf {
 public:
  Ekf(const MotionModel& motion, const ObservationModel& observation);

  /// @brief Propagates the belief through control u (paper eq:predict).
  Belief predict(const Belief& belief, const Eigen::Vector3d& u) const;

  /**
   * @brief Posterior after a range-bearing measurement z = (r, phi) of the
   *        landmark at `landmark` (paper eq:update; Q evaluated at the predicted
   *        range). Fails with kInfeasible if the landmark is at the predicted
   *        position (bearing undefined), kInputError if z is not finite, and
   *        kInternal if the innovation covariance is not positive definite.
   */
  Result<Belief> update(const Belief& belief, const Eigen::Vector2d& z,
                        const Eigen::Vector2d& landmark) const;

  const MotionModel& motionModel() const { return motion_; }
  const ObservationModel& observationModel() const { return observation_; }

 private:
  MotionModel motion_;
  ObservationModel observation_;
};

/// @brief (A + A^T) / 2.
Eigen::Matrix3d symmetrise(const Eigen::Matrix3d& a);

/// @brief True if `cov` is finite, symmetric (to `tol`, relative) and positive definite.
bool isSymmetricPositiveDefinite(const Eigen::Matrix3d& cov, double tol = 1e-9);

/**
 * @brief Normalised estimation error squared e^T Sigma^-1 e with
 *        e = truth - mean, e(theta) wrapped. Distributed chi^2(3) for a
 *        consistent filter. Fails (kInputError) if cov is not positive definite.
 */
Result<double> nees(const Eigen::Vector3d& truth, const Belief& belief);

/// @brief A two-sided interval [lower, upper].
struct ChiSquareBounds {
  double lower = 0.0;
  double upper = 0.0;
};

/**
 * @brief The two-sided 95% interval of chi^2(dof): the 2.5% and 97.5% quantiles.
 *        Table values for dof <= 10 (dof 3: [0.2158, 9.3484]), the
 *        Wilson-Hilferty approximation (relative error < 1e-3) above. dof >= 1.
 */
ChiSquareBounds chiSquare95(int dof);

/**
 * @brief 95% bounds of the average NEES over `runs` independent Monte Carlo runs
 *        of a `dof`-dimensional state: chiSquare95(dof * runs) / runs
 *        (Bar-Shalom, Li, Kirubarajan 2001, Sec. 5.4).
 */
ChiSquareBounds averageNees95(int dof, int runs);

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_EKF_H
