#include "mptp/belief/ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "mptp/common/angles.h"

namespace mptp {
namespace belief {

Ekf::Ekf(const MotionModel& motion, const ObservationModel& observation)
    : motion_(motion), observation_(observation) {}

Belief Ekf::predict(const Belief& belief, const Eigen::Vector3d& u) const {
  // MotionModel::transition, stateJacobian and processNoise, with the one
  // sin/cos of the heading they all need computed once (same arithmetic).
  const Eigen::Vector3d& x = belief.mean;
  const double heading = x(2) + u(0);
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -u(1) * s;
  f(1, 2) = u(1) * c;
  Eigen::Matrix3d v;
  v << -u(1) * s, c, 0.0,  //
      u(1) * c, s, 0.0,    //
      1.0, 0.0, 1.0;
  const Eigen::Matrix3d q = v * (motion_.controlNoise(u) + motion_.biasNoise(u)) * v.transpose();
  Belief out;
  out.mean = Eigen::Vector3d(x(0) + u(1) * c, x(1) + u(1) * s, wrapAngle(x(2) + u(0) + u(2)));
  out.cov = symmetrise(f * belief.cov * f.transpose() + q);
  return out;
}

Result<Belief> Ekf::update(const Belief& belief, const Eigen::Vector2d& z,
                           const Eigen::Vector2d& landmark) const {
  if (!z.allFinite()) return Status::inputError("EKF update: measurement is not finite");
  if (ObservationModel::isDegenerate(belief.mean, landmark)) {
    return Status(StatusCode::kInfeasible,
                  "EKF update: landmark coincides with the predicted robot position");
  }
  // z_hat = h(x) + the calibrated bias (0 for the paper's unbiased model).
  const Eigen::Vector2d z_hat = observation_.expected(belief.mean, landmark);
  Eigen::Vector2d innovation = z - z_hat;
  innovation(1) = wrapAngle(innovation(1));

  const Eigen::Matrix<double, 2, 3> h = observation_.expectedJacobian(belief.mean, landmark);
  const Eigen::Matrix2d q = observation_.noiseCovariance(ObservationModel::observe(belief.mean, landmark)(0));
  const Eigen::Matrix<double, 2, 3> h_sigma = h * belief.cov;  // H Sigma'
  Eigen::Matrix2d s = h_sigma * h.transpose() + q;
  s = 0.5 * (s + s.transpose());

  const Eigen::LLT<Eigen::Matrix2d> llt(s);
  if (llt.info() != Eigen::Success) {
    return Status::internal("EKF update: innovation covariance S is not positive definite");
  }
  // K = Sigma' H^T S^-1 = (S^-1 H Sigma')^T, Sigma' and S being symmetric.
  const Eigen::Matrix<double, 3, 2> k = llt.solve(h_sigma).transpose();

  Belief out;
  out.mean = belief.mean + k * innovation;
  out.mean(2) = wrapAngle(out.mean(2));
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - k * h;
  out.cov = symmetrise(i_kh * belief.cov * i_kh.transpose() + k * q * k.transpose());
  return out;
}

Eigen::Matrix3d symmetrise(const Eigen::Matrix3d& a) { return 0.5 * (a + a.transpose()); }

bool isSymmetricPositiveDefinite(const Eigen::Matrix3d& cov, double tol) {
  if (!cov.allFinite()) return false;
  const double scale = std::max(cov.cwiseAbs().maxCoeff(), 1e-300);
  if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > tol * scale) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(symmetrise(cov), Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0;
}

Result<double> nees(const Eigen::Vector3d& truth, const Belief& belief) {
  const Eigen::LLT<Eigen::Matrix3d> llt(symmetrise(belief.cov));
  if (!belief.cov.allFinite() || llt.info() != Eigen::Success) {
    return Status::inputError("NEES: covariance is not positive definite");
  }
  Eigen::Vector3d e = truth - belief.mean;
  e(2) = wrapAngle(e(2));
  return e.dot(llt.solve(e));
}

ChiSquareBounds chiSquare95(int dof) {
  // 2.5% and 97.5% quantiles of chi^2(k), k = 1..10.
  static constexpr double kTable[10][2] = {
      {0.000982, 5.023886},  {0.050636, 7.377759},  {0.215795, 9.348404},  {0.484419, 11.143287},
      {0.831212, 12.832502}, {1.237344, 14.449375}, {1.689869, 16.012764}, {2.179731, 17.534546},
      {2.700389, 19.022768}, {3.246973, 20.483177}};
  if (dof < 1) return ChiSquareBounds{0.0, 0.0};
  if (dof <= 10) return ChiSquareBounds{kTable[dof - 1][0], kTable[dof - 1][1]};
  // Wilson-Hilferty: chi^2_p(k) ~ k (1 - 2/(9k) + z_p sqrt(2/(9k)))^3.
  constexpr double kZ975 = 1.959963984540054;
  const double k = static_cast<double>(dof);
  const double a = 2.0 / (9.0 * k);
  const auto quantile = [&](double z) { return k * std::pow(1.0 - a + z * std::sqrt(a), 3); };
  return ChiSquareBounds{quantile(-kZ975), quantile(kZ975)};
}

ChiSquareBounds averageNees95(int dof, int runs) {
  if (runs < 1) return ChiSquareBounds{0.0, 0.0};
  const ChiSquareBounds b = chiSquare95(dof * runs);
  return ChiSquareBounds{b.lower / runs, b.upper / runs};
}

}  // namespace belief
}  // namespace mptp
