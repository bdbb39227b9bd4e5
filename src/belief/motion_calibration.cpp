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

/// One residual with its variance features: var = a . alpha. Its mean is
/// x b[slot] (the heading-rate bias of its run; slot -1: none).
struct Residual {
  double e = 0.0;
  Eigen::Vector4d a = Eigen::Vector4d::Zero();
  int slot = -1;
  double x = 0.0;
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

double residualOf(const Residual& r, const Eigen::VectorXd& b) {
  return r.slot >= 0 ? r.e - r.x * b(r.slot) : r.e;
}

double logLikelihood(const std::vector<Residual>& rs, const Eigen::Vector4d& alpha, const Eigen::VectorXd& b) {
  double ll = 0.0;
  for (const Residual& r : rs) {
    const double v = r.a.dot(alpha);
    if (!(v > 0.0)) return -std::numeric_limits<double>::infinity();
    const double e = residualOf(r, b);
    ll += -0.5 * (std::log(2.0 * mptp::kPi * v) + e * e / v);
  }
  return ll;
}

Eigen::Matrix4d fisherInformation(const std::vector<Residual>& rs, const Eigen::Vector4d& alpha) {
  Eigen::Matrix4d info = Eigen::Matrix4d::Zero();
  for (const Residual& r : rs) {
    const double v = r.a.dot(alpha);
    info += 0.5 * r.a * r.a.transpose() / (v * v);
  }
  return info;
}

/// Fisher scoring with step halving for alpha given the biases b, projected
/// onto alpha >= lowest. Returns the iterations taken.
int scoreAlpha(const std::vector<Residual>& rs, const Eigen::VectorXd& b, double lowest, int max_iterations,
               Eigen::Vector4d* alpha, double* ll) {
  *ll = logLikelihood(rs, *alpha, b);
  int it = 0;
  for (; it < max_iterations; ++it) {
    Eigen::Vector4d score = Eigen::Vector4d::Zero();
    for (const Residual& r : rs) {
      const double v = r.a.dot(*alpha);
      const double e = residualOf(r, b);
      score += 0.5 * r.a * (e * e / (v * v) - 1.0 / v);
    }
    const Eigen::Vector4d step = fisherInformation(rs, *alpha).ldlt().solve(score);
    double t = 1.0;
    bool improved = false;
    Eigen::Vector4d next = *alpha;
    double next_ll = *ll;
    for (int h = 0; h < 30; ++h, t *= 0.5) {
      next = (*alpha + t * step).cwiseMax(lowest);
      next_ll = logLikelihood(rs, next, b);
      if (next_ll >= *ll) {
        improved = true;
        break;
      }
    }
    if (!improved) break;
    const double change =
        ((next - *alpha).cwiseAbs().array() / alpha->cwiseAbs().cwiseMax(lowest).array()).maxCoeff();
    *alpha = next;
    *ll = next_ll;
    if (change < 1e-10) break;
  }
  return it;
}

/// Weighted least squares of the biases given alpha: b_k = sum(x e / v) /
/// sum(x^2 / v) over run k's residuals; `variance` receives 1 / sum(x^2 / v).
Eigen::VectorXd fitBiases(const std::vector<Residual>& rs, const Eigen::Vector4d& alpha, int slots,
                          Eigen::VectorXd* variance) {
  Eigen::VectorXd num = Eigen::VectorXd::Zero(slots), den = Eigen::VectorXd::Zero(slots);
  for (const Residual& r : rs) {
    if (r.slot < 0) continue;
    const double v = r.a.dot(alpha);
    num(r.slot) += r.x * r.e / v;
    den(r.slot) += r.x * r.x / v;
  }
  Eigen::VectorXd b = Eigen::VectorXd::Zero(slots);
  variance->setZero(slots);
  for (int k = 0; k < slots; ++k)
    if (den(k) > 0.0) {
      b(k) = num(k) / den(k);
      (*variance)(k) = 1.0 / den(k);
    }
  return b;
}

}  // namespace

Result<MotionNoiseFit> fitMotionNoise(const std::vector<OdometrySegment>& segments,
                                      const MotionFitOptions& options) {
  if (!(options.confidence > 0.0 && options.confidence < 1.0))
    return Status::inputError("fitMotionNoise: confidence must be in (0, 1)");
  const double z = mptp::twoSidedNormalQuantile(options.confidence);
  MotionNoiseFit fit;
  std::vector<Residual> rs;
  std::vector<double> trans_ratio, drift;
  // The runs with a bias term, in order of first appearance.
  std::vector<int> run_ids;
  std::vector<int> run_segments;
  auto slotOf = [&](const OdometrySegment& s) {
    if (!options.fit_heading_bias || !(s.duration > 0.0)) return -1;
    for (size_t k = 0; k < run_ids.size(); ++k)
      if (run_ids[k] == s.run) return static_cast<int>(k);
    run_ids.push_back(s.run);
    run_segments.push_back(0);
    return static_cast<int>(run_ids.size()) - 1;
  };
  struct Turning {
    double heading_residual, rotation, duration;
    int slot;
  };
  std::vector<Turning> turning;  // for the rotation scale, after the bias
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
    if (s.duration > 0.0) drift.push_back(heading_residual / s.duration);
    const bool turn_on_spot = trans < options.turn_threshold;
    if (turn_on_spot && std::abs(dtheta_true) < 1e-9) continue;  // no motion: no information
    const int slot = slotOf(s);
    if (slot >= 0) ++run_segments[static_cast<size_t>(slot)];
    if (std::abs(dtheta_true) >= options.min_rotation)
      turning.push_back(Turning{heading_residual, dtheta_true, s.duration, slot});
    if (turn_on_spot) {
      // A turn on the spot: u = (dtheta, 0, 0), var = alpha1 dtheta^2.
      Residual r;
      r.e = heading_residual;
      r.a << dtheta_true * dtheta_true, 0.0, 0.0, 0.0;
      r.slot = slot;
      r.x = s.duration;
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
    a.slot = slot;
    a.x = 0.5 * s.duration;
    b.e = e2;
    b.a << 0.0, 0.0, t2, r1 + r2;
    g.e = e3;
    g.a << r2, t2, 0.0, 0.0;
    g.slot = slot;
    g.x = 0.5 * s.duration;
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

  const int slots = static_cast<int>(run_ids.size());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(slots), b_var = Eigen::VectorXd::Zero(slots);
  // Start: least squares of e^2 on the features (bias 0), kept positive.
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

  // Alternate: biases given alpha, alpha given the biases (each step raises
  // the likelihood), until both settle.
  double ll = 0.0;
  fit.iterations = 0;
  for (int outer = 0; outer < (slots > 0 ? 50 : 1); ++outer) {
    const Eigen::Vector4d before = alpha;
    if (slots > 0) b = fitBiases(rs, alpha, slots, &b_var);
    fit.iterations += scoreAlpha(rs, b, lowest, options.max_iterations, &alpha, &ll);
    const double change =
        ((alpha - before).cwiseAbs().array() / before.cwiseAbs().cwiseMax(lowest).array()).maxCoeff();
    if (outer > 0 && change < 1e-8) break;
  }
  if (slots > 0) b = fitBiases(rs, alpha, slots, &b_var);
  ll = logLikelihood(rs, alpha, b);

  Eigen::FullPivLU<Eigen::Matrix4d> lu(fisherInformation(rs, alpha));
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
  std::vector<double> rot_ratio;
  for (const Turning& t : turning) {
    const double bias = t.slot >= 0 ? b(t.slot) * t.duration : 0.0;
    rot_ratio.push_back((t.heading_residual - bias) / t.rotation);
  }
  fit.rotation_scale_bias = meanEstimate(rot_ratio, z);
  fit.heading_drift_rate = meanEstimate(drift, z);
  if (slots > 0) {
    double ms = 0.0;
    for (int k = 0; k < slots; ++k) {
      RunHeadingBias rb;
      rb.run = run_ids[static_cast<size_t>(k)];
      rb.segments = run_segments[static_cast<size_t>(k)];
      rb.bias.value = b(k);
      rb.bias.stddev = std::sqrt(b_var(k));
      rb.bias.lower = b(k) - z * rb.bias.stddev;
      rb.bias.upper = b(k) + z * rb.bias.stddev;
      fit.run_heading_bias.push_back(rb);
      ms += (b(k) * b(k) - b_var(k)) / slots;
    }
    // sum b_k^2 / sigma^2 ~ chi^2(K): the interval of sigma^2 at the fit's confidence.
    const double s2 = std::max(0.0, ms);
    Estimate& e = fit.heading_bias_stddev;
    e.value = std::sqrt(s2);
    e.stddev = e.value / std::sqrt(2.0 * slots);  // asymptotic
    const double tail = 0.5 * (1.0 - options.confidence);
    e.lower = std::sqrt(slots * s2 / mptp::chiSquareQuantile(1.0 - tail, slots));
    e.upper = std::sqrt(slots * s2 / mptp::chiSquareQuantile(tail, slots));
  }
  return fit;
}

}  // namespace belief
}  // namespace mptp
