#include "mptp/belief/segment_ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"

namespace mptp {
namespace belief {

namespace {

/// The view distance (belief::viewDistance) between the views of landmark l
/// from poses a and b: the RMS of the robot's displacement (in any frame) and
/// of the landmark's displacement in the robot's frame.
double viewDistanceBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector2d& l) {
  auto inRobot = [&](const Eigen::Vector3d& x) {
    const double c = std::cos(x(2)), s = std::sin(x(2));
    const Eigen::Vector2d d = l - x.head<2>();
    return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  return std::sqrt(0.5 * ((a.head<2>() - b.head<2>()).squaredNorm() + (inRobot(a) - inRobot(b)).squaredNorm()));
}

/// Pose b's odometry displacement from a, applied at pose x.
Eigen::Vector3d composeOdometry(const Eigen::Vector3d& x, const Eigen::Vector3d& odom_a, const Eigen::Vector3d& odom_b) {
  const double ca = std::cos(odom_a(2)), sa = std::sin(odom_a(2));
  const Eigen::Vector2d d = odom_b.head<2>() - odom_a.head<2>();
  const Eigen::Vector2d local(ca * d.x() + sa * d.y(), -sa * d.x() + ca * d.y());
  const double c = std::cos(x(2)), s = std::sin(x(2));
  return Eigen::Vector3d(x(0) + c * local.x() - s * local.y(), x(1) + s * local.x() + c * local.y(),
                         wrapAngle(x(2) + wrapAngle(odom_b(2) - odom_a(2))));
}

/// Removes `n` rows and columns of P (and entries of y) from `at`.
void eraseBlock(Eigen::VectorXd* y, Eigen::MatrixXd* p, int at, int n) {
  const int size = static_cast<int>(y->size()), tail = size - at - n;
  Eigen::VectorXd y2(size - n);
  y2 << y->head(at), y->tail(tail);
  Eigen::MatrixXd p2(size - n, size - n);
  p2.topLeftCorner(at, at) = p->topLeftCorner(at, at);
  p2.topRightCorner(at, tail) = p->topRightCorner(at, tail);
  p2.bottomLeftCorner(tail, at) = p->bottomLeftCorner(tail, at);
  p2.bottomRightCorner(tail, tail) = p->bottomRightCorner(tail, tail);
  *y = std::move(y2);
  *p = std::move(p2);
}

}  // namespace

OdometrySegmentEkf::OdometrySegmentEkf(const Ekf& ekf, const SegmentOptions& options)
    : ekf_(ekf), options_(options) {
  const double sb = ekf_.motionModel().noise().heading_bias_stddev;
  y_cov_(6, 6) = sb * sb;  // the prior of the bias, before any segment
  if (options_.shared_error) {
    const ObservationNoise& q = ekf_.observationModel().noise();
    for (int dim = 0; dim < 2; ++dim)
      for (const SharedError& c : dim == 0 ? q.range_shared : q.bearing_shared)
        if (c.fraction > 0.0 && c.length > 0.0) components_.push_back(Component{dim, c.fraction, c.length});
  }
}

double OdometrySegmentEkf::headingBiasStddev() const { return std::sqrt(std::max(0.0, y_cov_(6, 6))); }

Eigen::VectorXd OdometrySegmentEkf::withCarried(const Belief& belief, Eigen::MatrixXd* cov) const {
  // (pose, b, shared states): the belief, and the carried states' own block.
  const int m = static_cast<int>(y_mean_.size()) - 6;  // b and the shared states
  Eigen::VectorXd mean(3 + m);
  mean << belief.mean, y_mean_.tail(m);
  cov->setZero(3 + m, 3 + m);
  cov->topLeftCorner<3, 3>() = symmetrise(belief.cov);
  cov->bottomRightCorner(m, m) = y_cov_.bottomRightCorner(m, m);
  return mean;
}

void OdometrySegmentEkf::reset(const Belief& belief, double t, const Eigen::Vector3d& odom) {
  tags_.clear();  // a new odometry frame: the last views' odometry poses are meaningless
  y_mean_.conservativeResize(7);
  y_cov_.conservativeResize(7, 7);
  Eigen::MatrixXd cov;
  const Eigen::VectorXd mean = withCarried(belief, &cov);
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
  // The tags' shared errors were estimated jointly with the pose the reset
  // replaces (after standing at a tag, nearly opposite to it): kept with
  // that correlation cut, they could claim what the new pose does not
  // hold. They start again from their prior at the next detection.
  while (!tags_.empty()) dropTag(tags_.size() - 1);
  Eigen::MatrixXd cov;
  const Eigen::VectorXd mean = withCarried(belief, &cov);
  startSegment(latest_t_, latest_odom_, mean, cov);
  initialised_ = true;
}

void OdometrySegmentEkf::startSegment(double t, const Eigen::Vector3d& odom, const Eigen::VectorXd& mean,
                                      const Eigen::MatrixXd& cov) {
  // The joint is (pose, b, shared states); y is (pose, z, b, shared states)
  // with a fresh z ~ N(0, I) independent of the rest.
  const int m = static_cast<int>(mean.size()) - 3;
  y_mean_.setZero(6 + m);
  y_mean_.head<3>() = mean.head<3>();
  y_mean_.tail(m) = mean.tail(m);
  y_cov_.setZero(6 + m, 6 + m);
  y_cov_.topLeftCorner<3, 3>() = cov.topLeftCorner<3, 3>();
  y_cov_.topRightCorner(3, m) = cov.topRightCorner(3, m);
  y_cov_.bottomLeftCorner(m, 3) = cov.bottomLeftCorner(m, 3);
  y_cov_.bottomRightCorner(m, m) = cov.bottomRightCorner(m, m);
  y_cov_.block<3, 3>(3, 3).setIdentity();
  y_cov_ = 0.5 * (y_cov_ + y_cov_.transpose());
  o0_ = odom;
  t0_ = t;
  path_length_ = 0.0;
  path_moment_ = 0.0;
  rotation_sum_ = 0.0;
  max_speed_ = 0.0;
  ++segments_;
  pruneTags(mean.head<2>());
}

void OdometrySegmentEkf::dropTag(size_t i) {
  const int k = static_cast<int>(components_.size());
  const int at = tags_[i].offset;
  eraseBlock(&y_mean_, &y_cov_, at, k);
  tags_.erase(tags_.begin() + static_cast<long>(i));
  for (TrackedTag& tag : tags_)
    if (tag.offset > at) tag.offset -= k;
}

void OdometrySegmentEkf::pruneTags(const Eigen::Vector2d& xy) {
  if (tags_.empty()) return;
  double longest = 0.0;
  for (const Component& c : components_) longest = std::max(longest, c.length);
  // d >= |displacement| / sqrt 2; exp(-d / L) < exp(-6) for every component.
  const double far = std::sqrt(2.0) * 6.0 * longest;
  for (size_t i = tags_.size(); i-- > 0;)
    if ((tags_[i].pose.head<2>() - xy).norm() > far) dropTag(i);
}

Eigen::Vector3d OdometrySegmentEkf::poseAt(const Eigen::VectorXd& y, const Eigen::Vector3d& odom, double t,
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
  b.cov = symmetrise(g * y_cov_.topLeftCorner<7, 7>() * g.transpose());
  return b;
}

Belief OdometrySegmentEkf::current() const { return predictTo(latest_odom_, latest_t_); }

void OdometrySegmentEkf::jointAtLatest(Eigen::VectorXd* mean, Eigen::MatrixXd* cov) const {
  const int n = static_cast<int>(y_mean_.size()), m = n - 6;  // b and the shared states
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3 + m, n);
  Jacobian g;
  mean->resize(3 + m);
  mean->head<3>() = poseAt(y_mean_, latest_odom_, latest_t_, &g);
  mean->tail(m) = y_mean_.tail(m);
  j.topLeftCorner<3, 7>() = g;
  j.bottomRightCorner(m, m).setIdentity();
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
    // Odometry (or time) was reset: keep the belief and the bias, restart
    // everything at the new sample (the tags' last views are in the old odometry frame).
    Eigen::VectorXd mean;
    Eigen::MatrixXd cov;
    while (!tags_.empty()) dropTag(tags_.size() - 1);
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
      Eigen::VectorXd mean;
      Eigen::MatrixXd cov;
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

/// The coordinates of y = (x0, z, b, shared states) a measurement updates
/// in: y itself, or x0 in polar coordinates (rho, beta, psi) about the
/// landmark l, rho = |p0 - l|, beta = atan2(p0 - l), psi = theta0 - beta
/// (see the file comment); the other entries are unchanged.
struct Chart {
  bool polar = false;
  Eigen::Vector2d l = Eigen::Vector2d::Zero();

  Eigen::VectorXd to(const Eigen::VectorXd& y) const {
    Eigen::VectorXd c = y;
    if (!polar) return c;
    const Eigen::Vector2d d = y.head<2>() - l;
    c(0) = d.norm();
    c(1) = std::atan2(d.y(), d.x());
    c(2) = wrapAngle(y(2) - c(1));
    return c;
  }
  Eigen::VectorXd from(const Eigen::VectorXd& c) const {
    Eigen::VectorXd y = c;
    if (!polar) return y;
    y(0) = l.x() + c(0) * std::cos(c(1));
    y(1) = l.y() + c(0) * std::sin(c(1));
    y(2) = wrapAngle(c(2) + c(1));
    return y;
  }
  /// d from / dc at c: identity but for its top-left 3 x 3 block, returned.
  Eigen::Matrix3d headJacobian(const Eigen::VectorXd& c) const {
    Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
    if (!polar) return j;
    const double cb = std::cos(c(1)), sb = std::sin(c(1));
    j << cb, -c(0) * sb, 0.0,  //
        sb, c(0) * cb, 0.0,    //
        0.0, 1.0, 1.0;
    return j;
  }
  /// a - b with the angles wrapped.
  Eigen::VectorXd diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    Eigen::VectorXd d = a - b;
    d(2) = wrapAngle(d(2));
    if (polar) d(1) = wrapAngle(d(1));
    return d;
  }
  void wrapAngles(Eigen::VectorXd* c) const {
    (*c)(2) = wrapAngle((*c)(2));
    if (polar) (*c)(1) = wrapAngle((*c)(1));
  }
};

/// J P J^T for J = blockdiag(head, I).
Eigen::MatrixXd transformHead(const Eigen::MatrixXd& p, const Eigen::Matrix3d& head) {
  Eigen::MatrixXd q = p;
  q.topRows<3>() = head * p.topRows<3>();
  q.leftCols<3>() = q.leftCols<3>() * head.transpose();
  return 0.5 * (q + q.transpose());
}

}  // namespace

UpdateOutcome OdometrySegmentEkf::update(double t, const Eigen::Vector2d& z,
                                         const Eigen::Vector2d& landmark, double gate,
                                         double* mahalanobis2) {
  return update(t, z, landmark, std::numeric_limits<double>::quiet_NaN(), gate, mahalanobis2);
}

UpdateOutcome OdometrySegmentEkf::update(double t, const Eigen::Vector2d& z, const Eigen::Vector2d& landmark,
                                         double landmark_yaw, double gate, double* mahalanobis2) {
  if (!initialised_ || t < t0_ || history_.empty() || t < history_.front().t)
    return UpdateOutcome::kStale;
  if (!z.allFinite()) return UpdateOutcome::kFailed;
  t = std::min(t, latest_t_);
  const Eigen::Vector3d odom_t = odometryAt(t);
  Jacobian g;
  Eigen::Vector3d x = poseAt(y_mean_, odom_t, t, &g);
  if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
  const ObservationModel& obs = ekf_.observationModel();
  const Eigen::Vector2d h0 = ObservationModel::observe(x, landmark);
  Eigen::Matrix2d q = obs.noiseCovariance(h0(0));

  // The tag's shared errors: its states in y (a working copy, committed only
  // when the measurement is accepted), stepped over the view distance since
  // its last measurement, or appended with their prior.
  Eigen::VectorXd y_mean = y_mean_;
  Eigen::MatrixXd y_cov = y_cov_;
  const int n_comp = static_cast<int>(components_.size());
  int tag_index = -1;
  for (size_t i = 0; i < tags_.size(); ++i)
    if ((tags_[i].landmark - landmark).norm() <= 1e-9) tag_index = static_cast<int>(i);
  int offset = -1;
  if (n_comp > 0) {
    if (tag_index >= 0) {
      const TrackedTag& tag = tags_[tag_index];
      offset = tag.offset;
      const double d = viewDistanceBetween(tag.pose, composeOdometry(tag.pose, tag.odom, odom_t), landmark);
      for (int k = 0; k < n_comp; ++k) {
        const double f = std::exp(-d / components_[k].length);
        const int i = offset + k;
        y_mean(i) *= f;
        y_cov.row(i) *= f;
        y_cov.col(i) *= f;
        y_cov(i, i) += components_[k].fraction * (1.0 - f * f);
      }
    } else {
      const int n = static_cast<int>(y_mean.size());
      offset = n;
      y_mean.conservativeResize(n + n_comp);
      y_mean.tail(n_comp).setZero();
      Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(n + n_comp, n + n_comp);
      grown.topLeftCorner(n, n) = y_cov;
      for (int k = 0; k < n_comp; ++k) grown(n + k, n + k) = components_[k].fraction;
      y_cov = std::move(grown);
    }
    // What is left per frame.
    q(0, 0) *= 1.0 - obs.noise().sharedFraction(0);
    q(1, 1) *= 1.0 - obs.noise().sharedFraction(1);
  }
  const int n = static_cast<int>(y_mean.size());
  // The shared errors' contribution to the expected measurement, in units of sigma.
  auto sharedColumns = [&](double range, Eigen::MatrixXd* hc) {
    for (int k = 0; k < n_comp; ++k)
      (*hc)(components_[k].dim, offset + k) =
          components_[k].dim == 0 ? obs.noise().sigmaRange(range) : obs.noise().sigma_phi;
  };

  Chart chart;
  chart.l = landmark;
  chart.polar = options_.polar_update && (y_mean.head<2>() - landmark).norm() > 1e-6;
  // The prior in the chart's coordinates c.
  const Eigen::VectorXd c0 = chart.to(y_mean);
  Eigen::MatrixXd c_cov = transformHead(y_cov, chart.headJacobian(c0).inverse());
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
    Eigen::Matrix3d sigma = g * y_cov.topLeftCorner<7, 7>() * g.transpose();  // g: at the prior
    if (chart.polar) {
      // Given beta (the chart's turn coordinate c(1)): Sigma - v v^T / C_bb,
      // v = dx/dc C e_beta.
      Eigen::Matrix<double, 3, 7> gc = g;
      gc.leftCols<3>() = g.leftCols<3>() * chart.headJacobian(c0);
      const double c_bb = c_cov(1, 1);
      if (c_bb > 0.0) {
        const Eigen::Vector3d v = gc * c_cov.col(1).head<7>();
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
  Eigen::VectorXd ci = c0;
  Eigen::MatrixXd k(n, 2);
  Eigen::MatrixXd hc = Eigen::MatrixXd::Zero(2, n);
  for (int iter = 0; iter < std::max(1, options_.update_iterations); ++iter) {
    if (iter > 0) {
      x = poseAt(chart.from(ci), odom_t, t, &g);
      if (ObservationModel::isDegenerate(x, landmark)) return UpdateOutcome::kFailed;
    }
    const double range = ObservationModel::observe(x, landmark)(0);
    Eigen::Vector2d h = obs.expected(x, landmark, landmark_yaw);  // h(x) + calibrated bias
    Eigen::Matrix<double, 3, 7> gc = g;
    gc.leftCols<3>() = g.leftCols<3>() * chart.headJacobian(ci);
    hc.setZero();
    hc.leftCols<7>() = obs.expectedJacobian(x, landmark) * gc;
    // Range and bearing are the same for every turn about the landmark: in
    // the polar chart that column is 0 (exactly; this removes the round-off).
    if (chart.polar) hc.col(1).setZero();
    if (n_comp > 0) {
      sharedColumns(range, &hc);
      h += hc.middleCols(offset, n_comp) * ci.segment(offset, n_comp);
    }
    const Eigen::MatrixXd hc_c = hc * c_cov;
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
    Eigen::VectorXd next = c0 + k * (nu - hc * chart.diff(c0, ci));
    chart.wrapAngles(&next);
    Eigen::VectorXd step = chart.diff(next, ci);
    step.head<3>() = chart.headJacobian(ci) * step.head<3>();  // in y
    ci = next;
    if (!ci.allFinite()) return UpdateOutcome::kFailed;
    if (step.head<2>().norm() < 1e-4 && std::abs(step(2)) < 1e-5 && step.segment<3>(3).norm() < 1e-4 &&
        std::abs(step(6)) < 1e-7 && (n == 7 || step.tail(n - 7).norm() < 1e-4))
      break;
  }
  // Joseph form with the last linearisation keeps C symmetric positive definite.
  const Eigen::MatrixXd i_kh = Eigen::MatrixXd::Identity(n, n) - k * hc;
  c_cov = i_kh * c_cov * i_kh.transpose() + k * q * k.transpose();
  // Back to y at the posterior mean (the next update's chart starts there,
  // so a polar posterior carries over unchanged).
  const Eigen::VectorXd y = chart.from(ci);
  const Eigen::MatrixXd cov = transformHead(c_cov, chart.headJacobian(ci));
  if (!y.allFinite() || !cov.allFinite()) return UpdateOutcome::kFailed;
  y_mean_ = y;
  y_cov_ = cov;
  if (n_comp > 0) {
    const Eigen::Vector3d pose = poseAt(y_mean_, odom_t, t, nullptr);
    if (tag_index >= 0) {
      tags_[tag_index].t = t;
      tags_[tag_index].pose = pose;
      tags_[tag_index].odom = odom_t;
    } else {
      tags_.push_back(TrackedTag{landmark, offset, t, pose, odom_t});
      if (static_cast<int>(tags_.size()) > std::max(1, options_.max_tracked_tags)) {
        size_t oldest = 0;
        for (size_t i = 1; i < tags_.size(); ++i)
          if (tags_[i].t < tags_[oldest].t) oldest = i;
        dropTag(oldest);
      }
    }
  }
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
