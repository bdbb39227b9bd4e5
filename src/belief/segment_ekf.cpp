#include "mptp/belief/segment_ekf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"

namespace mptp {
namespace belief {

OdometrySegmentEkf::OdometrySegmentEkf(const Ekf& ekf, const SegmentOptions& options)
    : ekf_(ekf), options_(options) {
  const double sb = ekf_.motionModel().noise().heading_bias_stddev;
  y_cov_(6, 6) = sb * sb;  // the prior of the bias, before any segment
}

double OdometrySegmentEkf::headingBiasStddev() const { return std::sqrt(std::max(0.0, y_cov_(6, 6))); }

Eigen::Vector4d OdometrySegmentEkf::withBias(const Belief& belief, Eigen::Matrix4d* cov) const {
  Eigen::Vector4d mean;
  mean << belief.mean, y_mean_(6);
  cov->setZero();
  cov->topLeftCorner<3, 3>() = symmetrise(belief.cov);
  (*cov)(3, 3) = y_cov_(6, 6);
  return mean;
}

void OdometrySegmentEkf::reset(const Belief& belief, double t, const Eigen::Vector3d& odom) {
  Eigen::Matrix4d cov;
  const Eigen::Vector4d mean = withBias(belief, &cov);
  history_.clear();
  history_.push_back(Sample{t, odom, 0.0});
  latest_t_ = t;
  latest_odom_ = odom;
  have_odometry_ = true;
  startSegment(t, odom, mean, cov);
  initialised_ = true;
}

void OdometrySegmentEkf::resetBelief(const Belief& belief) {
  if (!have_odometry_) return;
  Eigen::Matrix4d cov;
  const Eigen::Vector4d mean = withBias(belief, &cov);
  startSegment(latest_t_, latest_odom_, mean, cov);
  initialised_ = true;
}

void OdometrySegmentEkf::startSegment(double t, const Eigen::Vector3d& odom, const Eigen::Vector4d& mean,
                                      const Eigen::Matrix4d& cov) {
  y_mean_.setZero();
  y_mean_.head<3>() = mean.head<3>();
  y_mean_(6) = mean(3);
  y_cov_.setZero();
  y_cov_.topLeftCorner<3, 3>() = cov.topLeftCorner<3, 3>();
  y_cov_.block<3, 1>(0, 6) = cov.block<3, 1>(0, 3);
  y_cov_.block<1, 3>(6, 0) = cov.block<1, 3>(3, 0);
  y_cov_(6, 6) = cov(3, 3);
  y_cov_.block<3, 3>(3, 3).setIdentity();
  y_cov_ = 0.5 * (y_cov_ + y_cov_.transpose());
  o0_ = odom;
  t0_ = t;
  path_length_ = 0.0;
  rotation_sum_ = 0.0;
  max_speed_ = 0.0;
  ++segments_;
}

Eigen::Vector3d OdometrySegmentEkf::poseAt(const StateVector& y, const Eigen::Vector3d& odom, double t,
                                           Jacobian* jacobian) const {
  const Eigen::Vector3d x0 = y.head<3>();
  const Eigen::Vector3d z = y.segment<3>(3);
  const double b = y(6);
  const double tau = std::max(0.0, t - t0_);
  const Eigen::Vector3d u = MotionModel::controlBetween(o0_, odom);
  const bool turn_on_spot = max_speed_ <= options_.turn_in_place_speed;
  // The control whose noise (and Jacobians) the segment has (see the file comment).
  const Eigen::Vector3d u_noise =
      turn_on_spot ? Eigen::Vector3d(wrapAngle(odom(2) - o0_(2)), 0.0, 0.0) : u;
  const Eigen::Vector3d s = ekf_.motionModel().controlNoise(u_noise).diagonal().cwiseMax(0.0).cwiseSqrt();
  // Where the bias's heading error b tau enters the control.
  const Eigen::Vector3d w = turn_on_spot ? Eigen::Vector3d(1.0, 0.0, 0.0) : Eigen::Vector3d(0.5, 0.0, 0.5);
  Eigen::Vector3d mean;
  Eigen::Matrix3d fx, fu;
  if (turn_on_spot) {
    // Mean from the odometry displacement, noise terms linear in z.
    fx = MotionModel::stateJacobian(x0, u_noise);
    fu = MotionModel::controlJacobian(x0, u_noise);
    mean = MotionModel::transition(x0, u) - fu * (s.cwiseProduct(z) + b * tau * w);
  } else {
    const Eigen::Vector3d u_true = u - s.cwiseProduct(z) - b * tau * w;
    fx = MotionModel::stateJacobian(x0, u_true);
    fu = MotionModel::controlJacobian(x0, u_true);
    mean = MotionModel::transition(x0, u_true);
  }
  mean(2) = wrapAngle(mean(2));
  if (jacobian) {
    jacobian->leftCols<3>() = fx;
    jacobian->middleCols<3>(3) = -fu * s.asDiagonal();
    jacobian->col(6) = -tau * (fu * w);
  }
  return mean;
}

Belief OdometrySegmentEkf::predictTo(const Eigen::Vector3d& odom, double t) const {
  Jacobian g;
  Belief b;
  b.mean = poseAt(y_mean_, odom, t, &g);
  b.cov = symmetrise(g * y_cov_ * g.transpose());
  return b;
}

Belief OdometrySegmentEkf::current() const { return predictTo(latest_odom_, latest_t_); }

void OdometrySegmentEkf::jointAtLatest(Eigen::Vector4d* mean, Eigen::Matrix4d* cov) const {
  Eigen::Matrix<double, 4, 7> j = Eigen::Matrix<double, 4, 7>::Zero();
  Jacobian g;
  mean->head<3>() = poseAt(y_mean_, latest_odom_, latest_t_, &g);
  (*mean)(3) = y_mean_(6);
  j.topRows<3>() = g;
  j(3, 6) = 1.0;
  *cov = j * y_cov_ * j.transpose();
  *cov = 0.5 * (*cov + cov->transpose());
}

void OdometrySegmentEkf::addOdometry(double t, const Eigen::Vector3d& odom, double v) {
  const double speed = std::abs(v);
  if (!have_odometry_) {
    history_.push_back(Sample{t, odom, speed});
    latest_t_ = t;
    latest_odom_ = odom;
    have_odometry_ = true;
    return;
  }
  const Eigen::Vector2d step = odom.head<2>() - latest_odom_.head<2>();
  const double step_rot = std::abs(wrapAngle(odom(2) - latest_odom_(2)));
  if (t < latest_t_ || step.norm() > options_.max_odom_jump) {
    // Odometry (or time) was reset: keep the belief and the bias, restart everything at the new sample.
    Eigen::Vector4d mean;
    Eigen::Matrix4d cov;
    jointAtLatest(&mean, &cov);
    history_.clear();
    history_.push_back(Sample{t, odom, 0.0});
    latest_t_ = t;
    latest_odom_ = odom;
    startSegment(t, odom, mean, cov);
    initialised_ = true;
    return;
  }
  if (initialised_) {
    const Eigen::Vector3d u = MotionModel::controlBetween(o0_, odom);
    const double path = path_length_ + step.norm();
    const double rot = rotation_sum_ + step_rot;
    const bool cut =
        path - u(1) > options_.path_tolerance ||
        std::abs(rot - (std::abs(u(0)) + std::abs(u(2)))) > options_.rotation_tolerance ||
        (options_.max_segment_length > 0.0 && u(1) > options_.max_segment_length);
    if (cut && (path_length_ > 0.0 || rotation_sum_ > 0.0)) {
      // Close the segment at the previous sample; this step opens the next one.
      Eigen::Vector4d mean;
      Eigen::Matrix4d cov;
      jointAtLatest(&mean, &cov);
      startSegment(latest_t_, latest_odom_, mean, cov);
      path_length_ = step.norm();
      rotation_sum_ = step_rot;
    } else {
      path_length_ = path;
      rotation_sum_ = rot;
    }
    max_speed_ = std::max(max_speed_, speed);
  }
  history_.push_back(Sample{t, odom, speed});
  latest_t_ = t;
  latest_odom_ = odom;
  trimHistory();
}

void OdometrySegmentEkf::trimHistory() {
  // Keep `history` seconds (at least two samples); measurements older than the
  // segment start are stale anyway.
  const double keep_from = latest_t_ - options_.history;
  while (history_.size() > 2 && history_[1].t <= keep_from) history_.pop_front();
}

Eigen::Vector3d OdometrySegmentEkf::odometryAt(double t) const {
  if (history_.empty()) return latest_odom_;
  if (t <= history_.front().t) return history_.front().odom;
  for (size_t i = 1; i < history_.size(); ++i) {
    const Sample& b = history_[i];
    if (t > b.t) continue;
    const Sample& a = history_[i - 1];
    const double span = b.t - a.t;
    const double s = span > 0.0 ? (t - a.t) / span : 1.0;
    Eigen::Vector3d p = a.odom + s * (b.odom - a.odom);
    p(2) = wrapAngle(a.odom(2) + s * wrapAngle(b.odom(2) - a.odom(2)));
    return p;
  }
  return latest_odom_;
}

UpdateOutcome OdometrySegmentEkf::update(double t, const Eigen::Vector2d& z,
                                         const Eigen::Vector2d& landmark, double gate,
                                         double* mahalanobis2) {
  if (!initialised_ || t < t0_ || history_.empty() || t < history_.front().t)
    return UpdateOutcome::kStale;
  if (!z.allFinite()) return UpdateOutcome::kFailed;
  t = std::min(t, latest_t_);
  const Eigen::Vector3d odom_t = odometryAt(t);
  // Iterated EKF (Gauss-Newton on the MAP estimate of y): relinearise h(x(y))
  // at the updated mean until it settles. After a long landmark-poor stretch
  // the prior mean can be a metre off, and one linearisation at it turns a
  // bearing into a wrong heading correction with a covariance that claims it
  // was right; iterating removes most of that. The gate and Q use the prior.
  const StateVector y0 = y_mean_;
  StateVector yi = y0;
  Jacobian g;
  Eigen::Vector3d x = poseAt(yi, odom_t, t, &g);
  if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
  Eigen::Matrix2d q = ekf_.observationModel().noiseCovariance(ObservationModel::observe(x, landmark)(0));
  if (options_.second_order) {
    // Second-order EKF term (Bar-Shalom et al. 2001, Sec. 10.3): the spread of
    // h over the prior's position uncertainty beyond its linearisation,
    // 1/2 tr(A_i P A_j P) with A_i the Hessians of range and bearing in (x, y)
    // (h is linear in theta) and P the prior's position covariance. Negligible
    // for a tight prior; for a wide one (after a landmark-poor stretch) it
    // keeps one linearisation from claiming what only the true, curved h has.
    const Eigen::Matrix2d p = (g * y_cov_ * g.transpose()).topLeftCorner<2, 2>();  // g: at the prior
    const double dx = landmark.x() - x.x(), dy = landmark.y() - x.y();
    const double r2 = dx * dx + dy * dy, r = std::sqrt(r2);
    Eigen::Matrix2d a_range, a_bearing;
    a_range << dy * dy, -dx * dy, -dx * dy, dx * dx;
    a_range /= r2 * r;
    a_bearing << 2.0 * dx * dy, dy * dy - dx * dx, dy * dy - dx * dx, -2.0 * dx * dy;
    a_bearing /= r2 * r2;
    const Eigen::Matrix2d ap[2] = {a_range * p, a_bearing * p};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) q(i, j) += 0.5 * (ap[i] * ap[j]).trace();
  }
  Eigen::Matrix<double, 7, 2> k;
  Eigen::Matrix<double, 2, 7> hy;
  for (int iter = 0; iter < std::max(1, options_.update_iterations); ++iter) {
    const Eigen::Vector2d h = ekf_.observationModel().expected(x, landmark);  // h(x) + calibrated bias
    hy = ekf_.observationModel().expectedJacobian(x, landmark) * g;
    const Eigen::Matrix<double, 2, 7> hy_c = hy * y_cov_;
    Eigen::Matrix2d s = hy_c * hy.transpose() + q;
    s = 0.5 * (s + s.transpose());
    const Eigen::LLT<Eigen::Matrix2d> llt(s);
    if (llt.info() != Eigen::Success) return UpdateOutcome::kFailed;
    Eigen::Vector2d nu = z - h;
    nu(1) = wrapAngle(nu(1));
    if (iter == 0) {
      const double d2 = nu.dot(llt.solve(nu));
      if (mahalanobis2) *mahalanobis2 = d2;
      if (!std::isfinite(d2)) return UpdateOutcome::kFailed;
      if (gate > 0.0 && d2 > gate) return UpdateOutcome::kGated;
    }
    // K = C Hy^T S^-1;  y_{i+1} = y0 + K (z - h(y_i) - Hy (y0 - y_i)).
    k = llt.solve(hy_c).transpose();
    StateVector dy0 = y0 - yi;
    dy0(2) = wrapAngle(dy0(2));
    StateVector next = y0 + k * (nu - hy * dy0);
    next(2) = wrapAngle(next(2));
    StateVector step = next - yi;
    step(2) = wrapAngle(step(2));
    yi = next;
    if (!yi.allFinite()) return UpdateOutcome::kFailed;
    x = poseAt(yi, odom_t, t, &g);
    if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
    if (step.head<2>().norm() < 1e-4 && std::abs(step(2)) < 1e-5 && step.segment<3>(3).norm() < 1e-4 &&
        std::abs(step(6)) < 1e-7)
      break;
  }
  // Joseph form with the last linearisation keeps C symmetric positive definite.
  const StateMatrix i_kh = StateMatrix::Identity() - k * hy;
  StateMatrix cov = i_kh * y_cov_ * i_kh.transpose() + k * q * k.transpose();
  cov = 0.5 * (cov + cov.transpose());
  if (!cov.allFinite()) return UpdateOutcome::kFailed;
  y_mean_ = yi;
  y_cov_ = cov;
  return UpdateOutcome::kAccepted;
}

double GatedRunWatch::gated(double d2) {
  ++run_;
  if (d2 > d2_) d2_ = d2;
  if (after_ <= 0 || run_ < after_) return 1.0;
  constexpr double kChi2Dof2P95 = 5.991;
  const double k = std::min(max_, std::max(1.0, d2_ / kChi2Dof2P95));
  accepted();  // a new run starts
  return k;
}

}  // namespace belief
}  // namespace mptp
