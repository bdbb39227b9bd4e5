#include "mptp/belief/segment_ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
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
  path_moment_ = 0.0;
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
  // Where the bias's heading error b tau enters the control: all of it in
  // the turn of a turn on the spot; on a straight segment, the heading is
  // b (s - t0) off when the base passes the path at time s, which bends the
  // path as a rotation of b sbar before it (sbar: the path's mean time since
  // the segment start, weighted by distance) and b (tau - sbar) after it.
  // At constant speed sbar = tau / 2; standing still after the motion, only
  // the final rotation grows.
  Eigen::Vector3d w(tau, 0.0, 0.0);
  if (!turn_on_spot) {
    double path = 0.0, moment = 0.0;
    motionAt(t, &path, &moment);
    const double sbar = path > 0.0 ? std::clamp(moment / path, 0.0, tau) : 0.5 * tau;
    w = Eigen::Vector3d(sbar, 0.0, tau - sbar);
  }
  Eigen::Vector3d mean;
  Eigen::Matrix3d fx, fu;
  if (turn_on_spot) {
    // Mean from the odometry displacement, noise terms linear in z.
    fx = MotionModel::stateJacobian(x0, u_noise);
    fu = MotionModel::controlJacobian(x0, u_noise);
    mean = MotionModel::transition(x0, u) - fu * (s.cwiseProduct(z) + b * w);
  } else {
    const Eigen::Vector3d u_true = u - s.cwiseProduct(z) - b * w;
    fx = MotionModel::stateJacobian(x0, u_true);
    fu = MotionModel::controlJacobian(x0, u_true);
    mean = MotionModel::transition(x0, u_true);
  }
  mean(2) = wrapAngle(mean(2));
  if (jacobian) {
    jacobian->leftCols<3>() = fx;
    jacobian->middleCols<3>(3) = -fu * s.asDiagonal();
    jacobian->col(6) = -(fu * w);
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
      path_moment_ = step.norm() * 0.5 * (t - t0_);
    } else {
      path_length_ = path;
      rotation_sum_ = rot;
      path_moment_ += step.norm() * (0.5 * (t + latest_t_) - t0_);
    }
    max_speed_ = std::max(max_speed_, speed);
  }
  history_.push_back(Sample{t, odom, speed, path_length_, path_moment_});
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

void OdometrySegmentEkf::motionAt(double t, double* path, double* moment) const {
  *path = 0.0;
  *moment = 0.0;
  if (t <= t0_ || history_.empty()) return;
  if (t >= latest_t_) {
    *path = path_length_;
    *moment = path_moment_;
    return;
  }
  // Samples at or before the segment start count as its start (0, 0).
  auto at = [&](const Sample& x, double* p, double* m) {
    *p = x.t <= t0_ ? 0.0 : x.path;
    *m = x.t <= t0_ ? 0.0 : x.moment;
  };
  for (size_t i = 1; i < history_.size(); ++i) {
    const Sample& b = history_[i];
    if (t > b.t) continue;
    const Sample& a = history_[i - 1];
    double pa, ma, pb, mb;
    at(a, &pa, &ma);
    at(b, &pb, &mb);
    const double span = b.t - std::max(a.t, t0_);
    const double f = span > 0.0 ? (t - std::max(a.t, t0_)) / span : 1.0;
    *path = pa + f * (pb - pa);
    *moment = ma + f * (mb - ma);
    return;
  }
  *path = path_length_;
  *moment = path_moment_;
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

namespace {

using Vector7 = Eigen::Matrix<double, 7, 1>;
using Matrix7 = Eigen::Matrix<double, 7, 7>;

/// The coordinates of y = (x0, z, b) a measurement updates in: y itself, or
/// x0 in polar coordinates (rho, beta, psi) about the landmark l, rho = |p0 -
/// l|, beta = atan2(p0 - l), psi = theta0 - beta (see the file comment).
struct Chart {
  bool polar = false;
  Eigen::Vector2d l = Eigen::Vector2d::Zero();

  Vector7 to(const Vector7& y) const {
    if (!polar) return y;
    Vector7 c = y;
    const Eigen::Vector2d d = y.head<2>() - l;
    c(0) = d.norm();
    c(1) = std::atan2(d.y(), d.x());
    c(2) = wrapAngle(y(2) - c(1));
    return c;
  }
  Vector7 from(const Vector7& c) const {
    if (!polar) return c;
    Vector7 y = c;
    y(0) = l.x() + c(0) * std::cos(c(1));
    y(1) = l.y() + c(0) * std::sin(c(1));
    y(2) = wrapAngle(c(2) + c(1));
    return y;
  }
  /// d from / dc at c.
  Matrix7 fromJacobian(const Vector7& c) const {
    Matrix7 j = Matrix7::Identity();
    if (!polar) return j;
    const double cb = std::cos(c(1)), sb = std::sin(c(1));
    j.topLeftCorner<3, 3>() << cb, -c(0) * sb, 0.0,  //
        sb, c(0) * cb, 0.0,                            //
        0.0, 1.0, 1.0;
    return j;
  }
  /// a - b with the angles wrapped.
  Vector7 diff(const Vector7& a, const Vector7& b) const {
    Vector7 d = a - b;
    d(2) = wrapAngle(d(2));
    if (polar) d(1) = wrapAngle(d(1));
    return d;
  }
  void wrapAngles(Vector7* c) const {
    (*c)(2) = wrapAngle((*c)(2));
    if (polar) (*c)(1) = wrapAngle((*c)(1));
  }
};

}  // namespace

UpdateOutcome OdometrySegmentEkf::update(double t, const Eigen::Vector2d& z,
                                         const Eigen::Vector2d& landmark, double gate,
                                         double* mahalanobis2) {
  if (!initialised_ || t < t0_ || history_.empty() || t < history_.front().t)
    return UpdateOutcome::kStale;
  if (!z.allFinite()) return UpdateOutcome::kFailed;
  t = std::min(t, latest_t_);
  const Eigen::Vector3d odom_t = odometryAt(t);
  Jacobian g;
  Eigen::Vector3d x = poseAt(y_mean_, odom_t, t, &g);
  if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
  Eigen::Matrix2d q = ekf_.observationModel().noiseCovariance(ObservationModel::observe(x, landmark)(0));
  Chart chart;
  chart.l = landmark;
  chart.polar = options_.polar_update && (y_mean_.head<2>() - landmark).norm() > 1e-6;
  // The prior in the chart's coordinates c.
  const StateVector c0 = chart.to(y_mean_);
  const StateMatrix to_c = chart.fromJacobian(c0).inverse();
  StateMatrix c_cov = to_c * y_cov_ * to_c.transpose();
  c_cov = 0.5 * (c_cov + c_cov.transpose());
  if (options_.second_order) {
    // Second-order EKF term (Bar-Shalom et al. 2001, Sec. 10.3): the spread of
    // h over the prior's position uncertainty beyond its linearisation,
    // 1/2 tr(A_i P A_j P) with A_i the Hessians of range and bearing in (x, y)
    // (h is linear in theta) and P the prior's position covariance. Negligible
    // for a tight prior; for a wide one (after a landmark-poor stretch) it
    // keeps one linearisation from claiming what only the true, curved h has.
    // In the polar chart h does not depend on the turn about the landmark at
    // all (its curvature along it is the circle the chart follows): P is then
    // the position covariance given that turn.
    Eigen::Matrix3d sigma = g * y_cov_ * g.transpose();  // g: at the prior
    if (chart.polar) {
      // Given beta (the chart's turn coordinate c(1)): Sigma - v v^T / C_bb,
      // v = dx/dc C e_beta.
      const Eigen::Matrix<double, 3, 7> gc = g * chart.fromJacobian(c0);
      const double c_bb = c_cov(1, 1);
      if (c_bb > 0.0) {
        const Eigen::Vector3d v = gc * c_cov.col(1);
        sigma -= v * v.transpose() / c_bb;
      }
    }
    const Eigen::Matrix2d p = sigma.topLeftCorner<2, 2>();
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
  // Iterated EKF (Gauss-Newton on the MAP estimate of c): relinearise h at
  // the updated mean until it settles. After a long landmark-poor stretch
  // the prior mean can be a metre off, and one linearisation at it turns a
  // bearing into a wrong heading correction with a covariance that claims it
  // was right; iterating removes most of that. The gate and Q use the prior.
  StateVector ci = c0;
  Eigen::Matrix<double, 7, 2> k;
  Eigen::Matrix<double, 2, 7> hc;
  for (int iter = 0; iter < std::max(1, options_.update_iterations); ++iter) {
    if (iter > 0) {
      x = poseAt(chart.from(ci), odom_t, t, &g);
      if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
    }
    const Eigen::Vector2d h = ekf_.observationModel().expected(x, landmark);  // h(x) + calibrated bias
    hc = ekf_.observationModel().expectedJacobian(x, landmark) * g * chart.fromJacobian(ci);
    // Range and bearing are the same for every turn about the landmark: in
    // the polar chart that column is 0 (exactly; this removes the round-off).
    if (chart.polar) hc.col(1).setZero();
    const Eigen::Matrix<double, 2, 7> hc_c = hc * c_cov;
    Eigen::Matrix2d s = hc_c * hc.transpose() + q;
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
    // K = C Hc^T S^-1;  c_{i+1} = c0 + K (z - h(c_i) - Hc (c0 - c_i)).
    k = llt.solve(hc_c).transpose();
    StateVector next = c0 + k * (nu - hc * chart.diff(c0, ci));
    chart.wrapAngles(&next);
    const StateVector step = chart.fromJacobian(ci) * chart.diff(next, ci);  // in y
    ci = next;
    if (!ci.allFinite()) return UpdateOutcome::kFailed;
    if (step.head<2>().norm() < 1e-4 && std::abs(step(2)) < 1e-5 && step.segment<3>(3).norm() < 1e-4 &&
        std::abs(step(6)) < 1e-7)
      break;
  }
  // Joseph form with the last linearisation keeps C symmetric positive definite.
  const StateMatrix i_kh = StateMatrix::Identity() - k * hc;
  c_cov = i_kh * c_cov * i_kh.transpose() + k * q * k.transpose();
  // Back to y at the posterior mean (the next update's chart starts there,
  // so a polar posterior carries over unchanged).
  const StateVector y = chart.from(ci);
  const StateMatrix from_c = chart.fromJacobian(ci);
  StateMatrix cov = from_c * c_cov * from_c.transpose();
  cov = 0.5 * (cov + cov.transpose());
  if (!y.allFinite() || !cov.allFinite()) return UpdateOutcome::kFailed;
  y_mean_ = y;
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
