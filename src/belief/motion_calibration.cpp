#include "mptp/belief/motion_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mptp/belief/motion_model.h"
#include "mptp/common/angles.h"
#include "mptp/common/statistics.h"

namespace mptp {
namespace belief {

namespace {

/// One residual with its variance features: var = a . alpha.
struct Residual {
  double e = 0.0;
  Eigen::Vector4d a = Eigen::Vector4d::Zero();
};

bool finitePose(const Eigen::Vector3d& p) { return p.allFinite(); }

/// Mean and standard error of samples, as an Estimate at quantile z.
Estimate meanEstimate(const std::vector<double>& x, double z) {
  Estimate est;
  if (x.empty()) return est;
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var = x.size() > 1 ? var / static_cast<double>(x.size() - 1) : 0.0;
  est.value = mean;
  est.stddev = std::sqrt(var / static_cast<double>(x.size()));
  est.lower = mean - z * est.stddev;
  est.upper = mean + z * est.stddev;
  return est;
}

double logLikelihood(const std::vector<Residual>& rs, const Eigen::Vector4d& alpha) {
  double ll = 0.0;
  for (const Residual& r : rs) {
    const double v = r.a.dot(alpha);
    if (!(v > 0.0)) return -std::numeric_limits<double>::infinity();
    ll += -0.5 * (std::log(2.0 * mptp::kPi * v) + r.e * r.e / v);
  }
  return ll;
}

}  // namespace

Result<MotionNoiseFit> fitMotionNoise(const std::vector<OdometrySegment>& segments,
                                      const MotionFitOptions& options) {
  if (!(options.confidence > 0.0 && options.confidence < 1.0))
    return Status::inputError("fitMotionNoise: confidence must be in (0, 1)");
  const double z = mptp::twoSidedNormalQuantile(options.confidence);
  MotionNoiseFit fit;
  std::vector<Residual> rs;
  std::vector<double> trans_ratio, rot_ratio, drift;
  for (size_t i = 0; i < segments.size(); ++i) {
    const OdometrySegment& s = segments[i];
    if (!finitePose(s.truth_start) || !finitePose(s.truth_end) || !finitePose(s.odom_start) ||
        !finitePose(s.odom_end))
      return Status::inputError("fitMotionNoise: segment " + std::to_string(i) + " has a non-finite pose");
    const Eigen::Vector2d dt = s.truth_end.head<2>() - s.truth_start.head<2>();
    const double trans = dt.norm();
    const double dtheta_true = mptp::wrapAngle(s.truth_end(2) - s.truth_start(2));
    const double dtheta_odom = mptp::wrapAngle(s.odom_end(2) - s.odom_start(2));
    const double heading_residual = mptp::wrapAngle(dtheta_odom - dtheta_true);
    if (std::abs(dtheta_true) >= options.min_rotation) rot_ratio.push_back(heading_residual / dtheta_true);
    if (s.duration > 0.0) drift.push_back(heading_residual / s.duration);
    if (trans < options.turn_threshold) {
      // A turn on the spot: u = (dtheta, 0, 0), var = alpha1 dtheta^2.
      if (std::abs(dtheta_true) < 1e-9) continue;  // no motion: no information
      Residual r;
      r.e = heading_residual;
      r.a << dtheta_true * dtheta_true, 0.0, 0.0, 0.0;
      rs.push_back(r);
      ++fit.turns_on_spot;
      ++fit.segments;
      continue;
    }
    const Eigen::Vector3d u = MotionModel::controlBetween(s.truth_start, s.truth_end);
    const double c = std::cos(s.odom_start(2)), sn = std::sin(s.odom_start(2));
    const Eigen::Vector2d d0 = s.odom_end.head<2>() - s.odom_start.head<2>();
    const Eigen::Vector2d d(c * d0.x() + sn * d0.y(), -sn * d0.x() + c * d0.y());
    const double e1 = mptp::wrapAngle(std::atan2(d.y(), d.x()) - u(0));
    const double e2 = d.norm() - u(1);
    const double e3 = mptp::wrapAngle(dtheta_odom - (u(0) + e1) - u(2));
    const double r1 = u(0) * u(0), t2 = u(1) * u(1), r2 = u(2) * u(2);
    Residual a, b, g;
    a.e = e1;
    a.a << r1, t2, 0.0, 0.0;
    b.e = e2;
    b.a << 0.0, 0.0, t2, r1 + r2;
    g.e = e3;
    g.a << r2, t2, 0.0, 0.0;
    rs.push_back(a);
    rs.push_back(b);
    rs.push_back(g);
    trans_ratio.push_back(e2 / u(1));
    ++fit.segments;
  }
  fit.residuals = static_cast<int>(rs.size());
  // Observability: every alpha must have a feature somewhere.
  Eigen::Vector4d excitation = Eigen::Vector4d::Zero();
  for (const Residual& r : rs) excitation += r.a;
  static const char* kWhat[4] = {"alpha1 (needs turning: rot1 or rot2 != 0)",
                                 "alpha2 (needs straight segments)",
                                 "alpha3 (needs straight segments)",
                                 "alpha4 (needs straight segments that also turn)"};
  for (int k = 0; k < 4; ++k)
    if (!(excitation(k) > 0.0))
      return Status::inputError("fitMotionNoise: the " + std::to_string(segments.size()) +
                                " segments do not determine " + kWhat[k]);
  if (rs.size() < 8) return Status::inputError("fitMotionNoise: too few segments (" + std::to_string(rs.size()) + " residuals)");

  // Start: least squares of e^2 on the features, kept positive.
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Vector4d atb = Eigen::Vector4d::Zero();
  for (const Residual& r : rs) {
    const double w = 1.0 / std::pow(r.a.sum(), 2);  // residuals of all sizes count alike
    ata += w * r.a * r.a.transpose();
    atb += w * r.a * (r.e * r.e);
  }
  Eigen::Vector4d alpha = ata.ldlt().solve(atb);
  double typical = 0.0;
  for (int k = 0; k < 4; ++k) typical = std::max(typical, std::abs(alpha(k)));
  const double lowest = std::max(1e-12, 1e-9 * typical);
  for (int k = 0; k < 4; ++k) alpha(k) = std::max(alpha(k), std::max(lowest, 0.01 * typical));
  double ll = logLikelihood(rs, alpha);

  // Fisher scoring with step halving, projected onto alpha >= lowest.
  Eigen::Matrix4d info = Eigen::Matrix4d::Zero();
  for (fit.iterations = 0; fit.iterations < options.max_iterations; ++fit.iterations) {
    Eigen::Vector4d score = Eigen::Vector4d::Zero();
    info.setZero();
    for (const Residual& r : rs) {
      const double v = r.a.dot(alpha);
      score += 0.5 * r.a * (r.e * r.e / (v * v) - 1.0 / v);
      info += 0.5 * r.a * r.a.transpose() / (v * v);
    }
    const Eigen::Vector4d step = info.ldlt().solve(score);
    double t = 1.0;
    bool improved = false;
    Eigen::Vector4d next = alpha;
    double next_ll = ll;
    for (int h = 0; h < 30; ++h, t *= 0.5) {
      next = (alpha + t * step).cwiseMax(lowest);
      next_ll = logLikelihood(rs, next);
      if (next_ll >= ll) {
        improved = true;
        break;
      }
    }
    if (!improved) break;
    const double change = ((next - alpha).cwiseAbs().array() / alpha.cwiseAbs().cwiseMax(lowest).array()).maxCoeff();
    alpha = next;
    ll = next_ll;
    if (change < 1e-10) break;
  }
  info.setZero();
  for (const Residual& r : rs) {
    const double v = r.a.dot(alpha);
    info += 0.5 * r.a * r.a.transpose() / (v * v);
  }
  Eigen::FullPivLU<Eigen::Matrix4d> lu(info);
  if (!lu.isInvertible())
    return Status::inputError("fitMotionNoise: the segments do not determine the four alphas separately "
                              "(singular Fisher information); record turns, straight runs and both together");
  const Eigen::Matrix4d cov = lu.inverse();
  fit.noise.alpha1 = alpha(0);
  fit.noise.alpha2 = alpha(1);
  fit.noise.alpha3 = alpha(2);
  fit.noise.alpha4 = alpha(3);
  for (int k = 0; k < 4; ++k) {
    Estimate& e = fit.alpha[k];
    e.value = alpha(k);
    e.stddev = std::sqrt(std::max(0.0, cov(k, k)));
    e.lower = std::max(0.0, e.value - z * e.stddev);
    e.upper = e.value + z * e.stddev;
  }
  fit.log_likelihood = ll;
  fit.translation_scale_bias = meanEstimate(trans_ratio, z);
  fit.rotation_scale_bias = meanEstimate(rot_ratio, z);
  fit.heading_drift_rate = meanEstimate(drift, z);
  return fit;
}

}  // namespace belief
}  // namespace mptp
