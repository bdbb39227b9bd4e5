#include "mptp/belief/observation_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>

#include "mptp/common/angles.h"
#include "mptp/common/statistics.h"
#include "shared_error_fit.h"

namespace mptp {
namespace belief {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A sigma model sigma_i = f_i . theta (theta >= 0) fitted by Fisher scoring.
struct SigmaFit {
  Eigen::VectorXd theta;
  Eigen::MatrixXd covariance;
  double log_likelihood = -std::numeric_limits<double>::infinity();
  int iterations = 0;
};

double sigmaLogLikelihood(const std::vector<double>& e, const std::vector<Eigen::VectorXd>& f,
                          const Eigen::VectorXd& theta) {
  double ll = 0.0;
  for (size_t i = 0; i < e.size(); ++i) {
    const double s = f[i].dot(theta);
    if (!(s > 0.0)) return -std::numeric_limits<double>::infinity();
    ll += -std::log(s) - 0.5 * e[i] * e[i] / (s * s) - 0.5 * std::log(2.0 * mptp::kPi);
  }
  return ll;
}

Eigen::MatrixXd sigmaFisher(const std::vector<Eigen::VectorXd>& f, const Eigen::VectorXd& theta) {
  const int k = static_cast<int>(theta.size());
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(k, k);
  for (const Eigen::VectorXd& fi : f) {
    const double s = fi.dot(theta);
    info += 2.0 * fi * fi.transpose() / (s * s);
  }
  return info;
}

/// Fits sigma = f . theta; the first feature must be the constant 1.
/// theta_j >= 0 for j < signed_from; the later terms (tested effects) may be
/// negative, as long as every sigma stays positive.
SigmaFit fitSigma(const std::vector<double>& e, const std::vector<Eigen::VectorXd>& f, int max_iterations,
                  int signed_from = 1 << 30) {
  const int k = static_cast<int>(f.front().size());
  // Start: E|e| = sigma sqrt(2 / pi), least squares on |e|, clamped >= 0.
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd atb = Eigen::VectorXd::Zero(k);
  double mean_abs = 0.0;
  for (size_t i = 0; i < e.size(); ++i) {
    ata += f[i] * f[i].transpose();
    atb += f[i] * std::abs(e[i]) * std::sqrt(0.5 * mptp::kPi);
    mean_abs += std::abs(e[i]) / static_cast<double>(e.size());
  }
  Eigen::VectorXd theta = ata.ldlt().solve(atb);
  const double floor0 = std::max(1e-6 * mean_abs, 1e-12);
  for (int j = 0; j < k; ++j)
    if (!(theta(j) >= 0.0)) theta(j) = 0.0;  // also the signed ones: a positive start
  theta(0) = std::max(theta(0), std::max(floor0, 0.5 * mean_abs * std::sqrt(0.5 * mptp::kPi)));
  SigmaFit fit;
  fit.log_likelihood = sigmaLogLikelihood(e, f, theta);
  for (int it = 0; it < max_iterations; ++it) {
    fit.iterations = it + 1;
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(k);
    for (size_t i = 0; i < e.size(); ++i) {
      const double s = f[i].dot(theta);
      grad += f[i] * (e[i] * e[i] / (s * s * s) - 1.0 / s);
    }
    // Active set: a coordinate at its bound whose gradient points outwards
    // stays there; the step is solved over the others.
    const Eigen::MatrixXd info = sigmaFisher(f, theta);
    std::vector<int> free;
    for (int j = 0; j < k; ++j) {
      const bool bounded = j < signed_from;
      const double bound = j == 0 ? floor0 : 0.0;
      if (!(bounded && theta(j) <= bound && grad(j) <= 0.0)) free.push_back(j);
    }
    Eigen::VectorXd step = Eigen::VectorXd::Zero(k);
    if (!free.empty()) {
      const int m = static_cast<int>(free.size());
      Eigen::MatrixXd sub(m, m);
      Eigen::VectorXd g(m);
      for (int a = 0; a < m; ++a) {
        g(a) = grad(free[a]);
        for (int b = 0; b < m; ++b) sub(a, b) = info(free[a], free[b]);
      }
      const Eigen::VectorXd x = sub.ldlt().solve(g);
      for (int a = 0; a < m; ++a) step(free[a]) = x(a);
    }
    double scale = 1.0;
    bool improved = false;
    Eigen::VectorXd next = theta;
    double next_ll = fit.log_likelihood;
    for (int halvings = 0; halvings < 40; ++halvings, scale *= 0.5) {
      next = theta + scale * step;
      for (int j = 0; j < std::min(k, signed_from); ++j) next(j) = std::max(next(j), j == 0 ? floor0 : 0.0);
      next_ll = sigmaLogLikelihood(e, f, next);
      if (next_ll >= fit.log_likelihood) {
        improved = true;
        break;
      }
    }
    if (!improved) break;
    const double gain = next_ll - fit.log_likelihood;
    theta = next;
    fit.log_likelihood = next_ll;
    if (gain < 1e-10 * static_cast<double>(e.size())) break;
  }
  fit.theta = theta;
  fit.covariance = sigmaFisher(f, theta).inverse();
  return fit;
}

/// (1, r, r^2, r^3), the first `terms` of them.
Eigen::VectorXd rangeFeatures(double r, int terms) {
  Eigen::VectorXd f(terms);
  for (int j = 0; j < terms; ++j) f(j) = std::pow(r, j);
  return f;
}

/// The range error model: bias = x . beta and sigma = f . theta, both in
/// (1, r, r^2)'s first terms; alternated WLS and Fisher scoring.
struct RangeFit {
  Eigen::VectorXd bias;
  Eigen::MatrixXd bias_cov;
  SigmaFit sigma;             ///< on the residuals minus the final bias
  std::vector<double> centred;
  int iterations = 0;
};

RangeFit fitRange(const std::vector<double>& er, const std::vector<double>& r, int bias_terms, int sigma_terms,
                  int max_iterations) {
  const size_t n = er.size();
  std::vector<Eigen::VectorXd> f(n), x(n);
  for (size_t i = 0; i < n; ++i) {
    f[i] = rangeFeatures(r[i], sigma_terms);
    x[i] = rangeFeatures(r[i], bias_terms);
  }
  RangeFit fit;
  fit.bias = Eigen::VectorXd::Zero(bias_terms);
  fit.centred.assign(n, 0.0);
  auto centre = [&] {
    for (size_t i = 0; i < n; ++i) fit.centred[i] = er[i] - x[i].dot(fit.bias);
  };
  for (int round = 0; round < 6; ++round) {
    centre();
    fit.sigma = fitSigma(fit.centred, f, max_iterations);
    fit.iterations += fit.sigma.iterations;
    Eigen::MatrixXd xtwx = Eigen::MatrixXd::Zero(bias_terms, bias_terms);
    Eigen::VectorXd xtwe = Eigen::VectorXd::Zero(bias_terms);
    for (size_t i = 0; i < n; ++i) {
      const double s = f[i].dot(fit.sigma.theta);
      xtwx += x[i] * x[i].transpose() / (s * s);
      xtwe += x[i] * er[i] / (s * s);
    }
    fit.bias_cov = xtwx.inverse();
    fit.bias = fit.bias_cov * xtwe;
  }
  // The sigmas (and the likelihood of the tests) on the final residuals.
  centre();
  fit.sigma = fitSigma(fit.centred, f, max_iterations);
  fit.iterations += fit.sigma.iterations;
  return fit;
}

Estimate estimate(double value, double variance, double z, bool nonnegative) {
  Estimate est;
  est.value = value;
  est.stddev = std::sqrt(std::max(0.0, variance));
  est.lower = value - z * est.stddev;
  est.upper = value + z * est.stddev;
  if (nonnegative) est.lower = std::max(0.0, est.lower);
  return est;
}

Estimate proportion(int hits, int n, double z) {
  if (n <= 0) return Estimate{kNaN, kNaN, kNaN, kNaN};
  const double p = static_cast<double>(hits) / n;
  Estimate est = estimate(p, p * (1.0 - p) / n, z, true);
  est.upper = std::min(1.0, est.upper);
  return est;
}

/// The geometry the envelope is searched in.
struct Candidate {
  double r = 0.0;     ///< range
  double rho = 0.0;   ///< r / cos(psi)
  double psi = 0.0;   ///< |viewing angle|
  double beta = 0.0;  ///< |bearing| + atan(tag_size / 2r)
  bool detected = false;
};

struct Limit {
  double value = kNaN;
  bool censored = false;
};

/// Scans bins of width `bin` from `start` upwards along x; the limit is the
/// lower edge of the first populated bin whose rate is below `target`, else
/// the upper edge of the last populated bin (censored).
Limit scanOutwards(const std::vector<std::pair<double, bool>>& xs, double start, double bin, double target,
                   int min_n) {
  Limit lim;
  if (xs.empty()) return lim;
  double top = start;
  for (const auto& x : xs) top = std::max(top, x.first);
  const int bins = static_cast<int>(std::floor((top - start) / bin)) + 1;
  std::vector<int> n(bins, 0), hits(bins, 0);
  for (const auto& x : xs) {
    if (x.first < start) continue;
    const int b = std::min(bins - 1, static_cast<int>((x.first - start) / bin));
    ++n[b];
    hits[b] += x.second ? 1 : 0;
  }
  for (int b = 0; b < bins; ++b) {
    if (n[b] < min_n) continue;
    if (static_cast<double>(hits[b]) < target * n[b]) {
      lim.value = start + b * bin;
      lim.censored = false;
      return lim;
    }
    lim.value = start + (b + 1) * bin;
    lim.censored = true;
  }
  return lim;
}

/// range_min: the lower edge of the first populated bin in r (from 0) that
/// reaches `target`; censored when no populated bin before it failed.
Limit scanRangeMin(const std::vector<std::pair<double, bool>>& xs, double bin, double target, int min_n) {
  Limit lim;
  if (xs.empty()) return lim;
  double top = 0.0;
  for (const auto& x : xs) top = std::max(top, x.first);
  const int bins = static_cast<int>(std::floor(top / bin)) + 1;
  std::vector<int> n(bins, 0), hits(bins, 0);
  for (const auto& x : xs) {
    const int b = std::min(bins - 1, static_cast<int>(x.first / bin));
    ++n[b];
    hits[b] += x.second ? 1 : 0;
  }
  bool failed_before = false;
  for (int b = 0; b < bins; ++b) {
    if (n[b] < min_n) continue;
    if (static_cast<double>(hits[b]) >= target * n[b]) {
      lim.value = b * bin;
      lim.censored = !failed_before;
      return lim;
    }
    failed_before = true;
  }
  return lim;
}

Status tooFew(double tag_size, const char* limit, size_t samples, const ObservationFitOptions& o) {
  return Status::inputError("fitObservationModel: " + std::to_string(tag_size) + " m tags: no bin of " +
                            std::to_string(o.min_bin_samples) + " or more samples among the " +
                            std::to_string(samples) + " that place " + limit +
                            "; it cannot be placed (record more data, e.g. more observation stops)");
}

/// The envelope of one tag size, or kInputError when the data cannot place it.
Result<DetectionEnvelope> envelopeOf(double tag_size, const std::vector<Candidate>& cs,
                                     const ObservationFitOptions& o) {
  DetectionEnvelope env;
  env.tag_size = tag_size;
  env.samples = static_cast<int>(cs.size());
  SensingLimits& l = env.limits;
  l.tag_size = tag_size;
  // Start inside: the 90 % quantiles of the detections' extent (the few
  // detections far outside must not widen the first pass).
  std::vector<double> det_rho, det_psi, det_beta;
  for (const Candidate& c : cs)
    if (c.detected) {
      det_rho.push_back(c.rho);
      det_psi.push_back(c.psi);
      det_beta.push_back(c.beta);
    }
  if (det_rho.empty())
    return Status::inputError("fitObservationModel: no detection of a " + std::to_string(tag_size) +
                              " m tag; its envelope cannot be placed");
  l.range_min = 0.0;
  l.range_max = mptp::quantile(det_rho, 0.9);
  l.max_viewing_angle = mptp::quantile(det_psi, 0.9);
  double fov_half = mptp::quantile(det_beta, 0.9);
  const double inner = 0.75;
  std::vector<std::pair<double, bool>> xs;
  for (int pass = 0; pass < 3; ++pass) {
    xs.clear();
    for (const Candidate& c : cs)
      if (c.psi <= inner * l.max_viewing_angle && c.beta <= inner * fov_half && c.rho <= l.range_max)
        xs.emplace_back(c.r, c.detected);
    const Limit rmin = scanRangeMin(xs, o.range_bin, o.detection_rate, o.min_bin_samples);
    if (std::isnan(rmin.value))
      return Status::inputError(
          "fitObservationModel: " + std::to_string(tag_size) + " m tags: no range bin (of " +
          std::to_string(xs.size()) + " samples well inside the field of view and viewing angle, bins of " +
          std::to_string(o.min_bin_samples) + " or more) reaches the detection rate; range_min cannot be placed "
          "(record more data, e.g. more observation stops)");
    l.range_min = rmin.value;
    env.range_min_censored = rmin.censored;

    xs.clear();
    for (const Candidate& c : cs)
      if (c.psi <= inner * l.max_viewing_angle && c.beta <= inner * fov_half && c.r >= l.range_min)
        xs.emplace_back(c.rho, c.detected);
    const Limit rmax = scanOutwards(xs, l.range_min, o.range_bin, o.detection_rate, o.min_bin_samples);
    if (std::isnan(rmax.value)) return tooFew(tag_size, "range_max", xs.size(), o);
    if (!(rmax.value > l.range_min))
      return Status::inputError("fitObservationModel: " + std::to_string(tag_size) +
                                " m tags: the detection rate fails right above range_min; range_max cannot be placed");
    l.range_max = rmax.value;
    env.range_max_censored = rmax.censored;

    xs.clear();
    for (const Candidate& c : cs)
      if (c.rho <= inner * l.range_max && c.r >= l.range_min && c.beta <= inner * fov_half)
        xs.emplace_back(c.psi, c.detected);
    const Limit va = scanOutwards(xs, 0.0, o.angle_bin, o.detection_rate, o.min_bin_samples);
    if (std::isnan(va.value)) return tooFew(tag_size, "max_viewing_angle", xs.size(), o);
    if (!(va.value > 0.0))
      return Status::inputError("fitObservationModel: " + std::to_string(tag_size) +
                                " m tags: the detection rate fails face-on; max_viewing_angle cannot be placed");
    l.max_viewing_angle = std::min(va.value, 0.5 * mptp::kPi - 1e-6);
    env.viewing_angle_censored = va.censored;

    xs.clear();
    for (const Candidate& c : cs)
      if (c.rho <= inner * l.range_max && c.r >= l.range_min && c.psi <= inner * l.max_viewing_angle)
        xs.emplace_back(c.beta, c.detected);
    const Limit fov = scanOutwards(xs, 0.0, o.bearing_bin, o.detection_rate, o.min_bin_samples);
    if (std::isnan(fov.value)) return tooFew(tag_size, "fov", xs.size(), o);
    if (!(fov.value > 0.0))
      return Status::inputError("fitObservationModel: " + std::to_string(tag_size) +
                                " m tags: the detection rate fails at the image centre; fov cannot be placed");
    fov_half = std::min(fov.value, 0.5 * mptp::kPi - 1e-6);
    env.fov_censored = fov.censored;
  }
  l.fov = 2.0 * fov_half;
  return env;
}

/// rho0 exp(-d / L) by maximum likelihood over pairs (a, b, d) of unit
/// normals; L's profile-likelihood interval at chi^2(1) quantile `chi2`.
void fitCorrelationLength(const std::vector<std::array<double, 3>>& pairs, double chi2, Estimate* rho0,
                          Estimate* length, bool* censored) {
  constexpr double kMin = 1e-3, kMax = 20.0;
  constexpr int kLengths = 241;
  auto logLikelihood = [&](double r0, double l) {
    double ll = 0.0;
    for (const auto& p : pairs) {
      const double rho = r0 * std::exp(-p[2] / l);
      const double one = 1.0 - rho * rho;
      ll += -0.5 * std::log(one) - (p[0] * p[0] - 2.0 * rho * p[0] * p[1] + p[1] * p[1]) / (2.0 * one);
    }
    return ll;
  };
  std::vector<double> lengths(kLengths), profile(kLengths), best_rho(kLengths);
  for (int i = 0; i < kLengths; ++i) {
    lengths[i] = kMin * std::pow(kMax / kMin, static_cast<double>(i) / (kLengths - 1));
    // rho0 by golden-section search (the likelihood is unimodal in it).
    double a = -0.995, b = 0.995;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = logLikelihood(c, lengths[i]), fd = logLikelihood(d, lengths[i]);
    for (int it = 0; it < 40; ++it) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - g * (b - a);
        fc = logLikelihood(c, lengths[i]);
      } else {
        a = c, c = d, fc = fd;
        d = a + g * (b - a);
        fd = logLikelihood(d, lengths[i]);
      }
    }
    best_rho[i] = 0.5 * (a + b);
    profile[i] = logLikelihood(best_rho[i], lengths[i]);
  }
  const int best = static_cast<int>(std::max_element(profile.begin(), profile.end()) - profile.begin());
  int lo = best, hi = best;
  while (lo > 0 && profile[best] - profile[lo - 1] <= 0.5 * chi2) --lo;
  while (hi + 1 < kLengths && profile[best] - profile[hi + 1] <= 0.5 * chi2) ++hi;
  *censored = lo == 0 || hi == kLengths - 1;
  const double z = std::sqrt(chi2);
  *length = Estimate{lengths[best], (lengths[hi] - lengths[lo]) / (2.0 * z), lengths[lo], lengths[hi]};
  // rho0 at the best L, with its profile interval along rho0 (L fixed).
  const double l = lengths[best];
  const double top = profile[best];
  // Each bound by bisection between the estimate and the edge of (-1, 1).
  auto bound = [&](double edge) {
    double inside = best_rho[best], outside = edge;
    if (top - logLikelihood(outside, l) <= 0.5 * chi2) return outside;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (inside + outside);
      (top - logLikelihood(mid, l) <= 0.5 * chi2 ? inside : outside) = mid;
    }
    return inside;
  };
  const double r_lo = bound(-0.995), r_hi = bound(0.995);
  *rho0 = Estimate{best_rho[best], (r_hi - r_lo) / (2.0 * z), r_lo, r_hi};
}

// ---- The range bias's viewing-angle term (ObservationModelFit::range_bias_by_viewing) ----

/// Hat-function weights of |psi| on knots k step: (k, 1 - f), (k + 1, f).
void viewingHats(double psi, double step, int knots, int* k, double* f) {
  const double u = std::abs(psi) / step;
  *k = std::min(static_cast<int>(u), knots - 2);
  *f = std::clamp(u - *k, 0.0, 1.0);
}

struct ViewingBias {
  Eigen::VectorXd values;
  std::vector<Estimate> estimates;
  std::vector<int> samples;
  double max_z = 0.0, threshold = 0.0;
  bool significant = false;
};

/// Least squares of the normalised residuals u on the hat functions of
/// |psi| (a small ridge keeps knots without data at 0), jackknifed over `group`.
ViewingBias fitViewingBias(const std::vector<double>& u, const std::vector<double>& psi,
                           const std::vector<int>& group, int groups, double step, double z, double confidence) {
  double max_psi = 0.0;
  for (double p : psi) max_psi = std::max(max_psi, std::abs(p));
  const int knots = std::max(2, static_cast<int>(std::ceil(max_psi / step)) + 1);
  std::vector<Eigen::MatrixXd> a(groups, Eigen::MatrixXd::Zero(knots, knots));
  std::vector<Eigen::VectorXd> b(groups, Eigen::VectorXd::Zero(knots));
  Eigen::MatrixXd a_all = Eigen::MatrixXd::Zero(knots, knots);
  Eigen::VectorXd b_all = Eigen::VectorXd::Zero(knots);
  for (size_t i = 0; i < u.size(); ++i) {
    int k;
    double f;
    viewingHats(psi[i], step, knots, &k, &f);
    const double h[2] = {1.0 - f, f};
    for (int x = 0; x < 2; ++x) {
      b[group[i]](k + x) += h[x] * u[i];
      for (int y = 0; y < 2; ++y) a[group[i]](k + x, k + y) += h[x] * h[y];
    }
  }
  for (int g = 0; g < groups; ++g) {
    a_all += a[g];
    b_all += b[g];
  }
  const Eigen::MatrixXd ridge = 1e-3 * Eigen::MatrixXd::Identity(knots, knots);
  ViewingBias out;
  out.values = (a_all + ridge).ldlt().solve(b_all);
  std::vector<Eigen::VectorXd> reps;
  for (int g = 0; g < groups; ++g) reps.push_back((a_all - a[g] + ridge).ldlt().solve(b_all - b[g]));
  const double m = static_cast<double>(reps.size());
  out.threshold = mptp::twoSidedNormalQuantile(1.0 - (1.0 - confidence) / knots);
  for (int k = 0; k < knots; ++k) {
    double mean = 0.0, ss = 0.0;
    for (const auto& rp : reps) mean += rp(k) / m;
    for (const auto& rp : reps) ss += (rp(k) - mean) * (rp(k) - mean);
    const double se = m >= 2.0 ? std::sqrt((m - 1.0) / m * ss) : kNaN;
    out.estimates.push_back(Estimate{out.values(k), se, out.values(k) - z * se, out.values(k) + z * se});
    out.samples.push_back(static_cast<int>(std::lround(a_all.row(k).sum())));
    if (out.samples.back() >= 30 && se > 0.0) out.max_z = std::max(out.max_z, std::abs(out.values(k)) / se);
  }
  out.significant = groups >= 2 && out.max_z > out.threshold;
  return out;
}

}  // namespace

double viewDistance(double range_a, double bearing_a, double viewing_a, double range_b, double bearing_b,
                    double viewing_b) {
  const Eigen::Vector2d pa(range_a * std::cos(viewing_a), range_a * std::sin(viewing_a));
  const Eigen::Vector2d pb(range_b * std::cos(viewing_b), range_b * std::sin(viewing_b));
  const Eigen::Vector2d qa(range_a * std::cos(bearing_a), range_a * std::sin(bearing_a));
  const Eigen::Vector2d qb(range_b * std::cos(bearing_b), range_b * std::sin(bearing_b));
  return std::sqrt(0.5 * ((pa - pb).squaredNorm() + (qa - qb).squaredNorm()));
}

Result<ObservationModelFit> fitObservationModel(const std::vector<ObservationSample>& samples,
                                                const ObservationFitOptions& o) {
  if (!(o.confidence > 0.0 && o.confidence < 1.0) || !(o.detection_rate > 0.0 && o.detection_rate < 1.0) ||
      !(o.range_bin > 0.0) || !(o.angle_bin > 0.0) || !(o.bearing_bin > 0.0) || o.min_bin_samples < 1 ||
      !(o.outlier_range > 0.0) || !(o.outlier_bearing > 0.0))
    return Status::inputError(
        "fitObservationModel: needs confidence and detection_rate in (0, 1), positive bins and outlier limits, "
        "min_bin_samples >= 1");
  const double z = mptp::twoSidedNormalQuantile(o.confidence);
  ObservationModelFit fit;
  fit.samples = static_cast<int>(samples.size());
  std::map<double, std::vector<Candidate>> by_size;
  for (size_t i = 0; i < samples.size(); ++i) {
    const ObservationSample& s = samples[i];
    const std::string where = "fitObservationModel: sample " + std::to_string(i);
    if (!std::isfinite(s.tag_size) || !(s.tag_size > 0.0)) return Status::inputError(where + ": tag_size must be > 0");
    if (!std::isfinite(s.range) || !(s.range > 0.0) || !std::isfinite(s.bearing) ||
        !std::isfinite(s.viewing_angle) || !(std::abs(s.viewing_angle) < 0.5 * mptp::kPi))
      return Status::inputError(where + ": needs a finite range > 0, bearing, and |viewing angle| < pi/2");
    if (s.detected && (!std::isfinite(s.measured_range) || !std::isfinite(s.measured_bearing)))
      return Status::inputError(where + ": detected with a non-finite measurement");
    Candidate c;
    c.r = s.range;
    c.psi = std::abs(s.viewing_angle);
    c.rho = s.range / std::cos(c.psi);
    c.beta = std::abs(mptp::wrapAngle(s.bearing)) + std::atan2(0.5 * s.tag_size, s.range);
    c.detected = s.detected;
    by_size[s.tag_size].push_back(c);
    fit.detections += s.detected ? 1 : 0;
  }
  if (fit.detections == 0) return Status::inputError("fitObservationModel: no detections in " +
                                                     std::to_string(samples.size()) + " samples");
  std::string why_none;
  for (const auto& [size, cs] : by_size) {
    auto env = envelopeOf(size, cs, o);
    if (!env) {
      fit.undetermined.emplace_back(size, env.status().message());
      why_none += (why_none.empty() ? "" : "; ") + env.status().message();
      continue;
    }
    fit.envelopes.push_back(*env);
  }
  if (fit.envelopes.empty()) return Status::inputError(why_none);
  auto envelopeFor = [&](double size) -> DetectionEnvelope* {
    for (DetectionEnvelope& e : fit.envelopes)
      if (e.tag_size == size) return &e;
    return nullptr;  // an undetermined size
  };

  // Rates inside and outside each envelope; the residuals inside.
  std::vector<double> er, ephi, r, sec_minus_1;
  std::vector<const ObservationSample*> used_samples;  // parallel to er
  std::map<double, std::pair<int, int>> in_hits, out_hits;  // size -> (hits, n)
  for (const ObservationSample& s : samples) {
    const DetectionEnvelope* found = envelopeFor(s.tag_size);
    if (!found) continue;
    const DetectionEnvelope& env = *found;
    const bool inside = env.limits.canDetect(s.range, s.bearing, s.viewing_angle);
    auto& counter = inside ? in_hits[s.tag_size] : out_hits[s.tag_size];
    counter.first += s.detected ? 1 : 0;
    counter.second += 1;
    if (!inside || !s.detected) continue;
    const double e_r = s.measured_range - s.range;
    const double e_phi = mptp::wrapAngle(s.measured_bearing - s.bearing);
    if (std::abs(e_r) > o.outlier_range || std::abs(e_phi) > o.outlier_bearing) {
      ++fit.outliers;
      continue;
    }
    er.push_back(e_r);
    ephi.push_back(e_phi);
    used_samples.push_back(&s);
    r.push_back(s.range);
    sec_minus_1.push_back(1.0 / std::cos(std::abs(s.viewing_angle)) - 1.0);
  }
  for (DetectionEnvelope& env : fit.envelopes) {
    const auto in = in_hits[env.tag_size];
    const auto out = out_hits[env.tag_size];
    env.inside = in.second;
    env.rate_inside = proportion(in.first, in.second, z);
    env.rate_outside = proportion(out.first, out.second, z);
  }
  fit.used = static_cast<int>(er.size());
  if (fit.used < 20)
    return Status::inputError("fitObservationModel: " + std::to_string(fit.used) +
                              " detections inside the envelope (need >= 20) to fit the noise");
  const size_t n = er.size();

  // Range: bias b0 + b1 r [+ b2 r^2] (weighted least squares) alternated
  // with sigma = sigma_r0 + k_r r [+ k_r2 r^2] (Fisher scoring); each r^2
  // term is kept when its likelihood-ratio test against the linear form is
  // significant.
  const double chi2 = z * z;  // chi^2(1) quantile at the confidence
  const RangeFit base = fitRange(er, r, 2, 2, o.max_iterations);
  const RangeFit quad_bias = fitRange(er, r, 3, 2, o.max_iterations);
  const RangeFit quad_sigma = fitRange(er, r, 2, 3, o.max_iterations);
  auto test = [&](const char* term, const RangeFit& ext, const Estimate& coefficient) {
    NoiseEffect effect;
    effect.term = term;
    effect.coefficient = coefficient;
    effect.lr_statistic = std::max(0.0, 2.0 * (ext.sigma.log_likelihood - base.sigma.log_likelihood));
    effect.significant = effect.lr_statistic > chi2;
    return effect;
  };
  fit.bias_quadratic_test =
      test("r^2", quad_bias, estimate(quad_bias.bias(2), quad_bias.bias_cov(2, 2), z, false));
  fit.sigma_quadratic_test = test(
      "r^2", quad_sigma, estimate(quad_sigma.sigma.theta(2), quad_sigma.sigma.covariance(2, 2), z, true));
  int bias_terms = fit.bias_quadratic_test.significant ? 3 : 2;
  const int sigma_terms = fit.sigma_quadratic_test.significant ? 3 : 2;
  fit.iterations += base.iterations + quad_bias.iterations + quad_sigma.iterations;
  if (bias_terms == 3) {
    // The next term of the expansion, nested: r^3 against the quadratic bias
    // (both with the sigma form just chosen).
    const RangeFit quadratic = fitRange(er, r, 3, sigma_terms, o.max_iterations);
    const RangeFit cubic = fitRange(er, r, 4, sigma_terms, o.max_iterations);
    fit.iterations += quadratic.iterations + cubic.iterations;
    fit.bias_cubic_test.term = "r^3";
    fit.bias_cubic_test.coefficient = estimate(cubic.bias(3), cubic.bias_cov(3, 3), z, false);
    fit.bias_cubic_test.lr_statistic =
        std::max(0.0, 2.0 * (cubic.sigma.log_likelihood - quadratic.sigma.log_likelihood));
    fit.bias_cubic_test.significant = fit.bias_cubic_test.lr_statistic > chi2;
    if (fit.bias_cubic_test.significant) bias_terms = 4;
  }
  RangeFit range = fitRange(er, r, bias_terms, sigma_terms, o.max_iterations);
  fit.iterations += range.iterations;
  {
    // The viewing-angle term, alternated with the polynomial: the residuals in
    // units of sigma_r by |psi|; the polynomial refitted on the range errors
    // less that term (two rounds).
    std::vector<double> psi(n), u(n);
    std::vector<int> group(n);
    std::map<std::pair<int, int>, int> group_of;
    for (size_t i = 0; i < n; ++i) {
      psi[i] = std::abs(used_samples[i]->viewing_angle);
      const auto key = std::make_pair(used_samples[i]->run, used_samples[i]->landmark);
      group[i] = group_of.emplace(key, static_cast<int>(group_of.size())).first->second;
    }
    const int groups = static_cast<int>(group_of.size());
    auto sigmaOf = [&](const RangeFit& f, size_t i) { return rangeFeatures(r[i], sigma_terms).dot(f.sigma.theta); };
    auto biasOf = [&](const RangeFit& f, size_t i) { return rangeFeatures(r[i], bias_terms).dot(f.bias); };
    const double step = fit.range_bias_viewing_step;
    ViewingBias vb;
    // The term the polynomial was last refitted without (the model's, so
    // that the two agree even when a later round finds none).
    ViewingBias applied;
    bool have_applied = false;
    for (int round = 0; round < 2; ++round) {
      for (size_t i = 0; i < n; ++i) u[i] = (er[i] - biasOf(range, i)) / sigmaOf(range, i);
      vb = fitViewingBias(u, psi, group, groups, step, z, o.confidence);
      if (!vb.significant) break;
      std::vector<double> corrected(n);
      const int knots = static_cast<int>(vb.values.size());
      for (size_t i = 0; i < n; ++i) {
        int k;
        double f;
        viewingHats(psi[i], step, knots, &k, &f);
        corrected[i] = er[i] - sigmaOf(range, i) * ((1.0 - f) * vb.values(k) + f * vb.values(k + 1));
      }
      range = fitRange(corrected, r, bias_terms, sigma_terms, o.max_iterations);
      fit.iterations += range.iterations;
      applied = vb;
      have_applied = true;
    }
    if (have_applied) vb = applied;
    fit.range_bias_by_viewing = vb.estimates;
    fit.range_bias_by_viewing_samples = vb.samples;
    fit.viewing_bias_significant = vb.significant;
    fit.viewing_bias_max_z = vb.max_z;
    fit.viewing_bias_threshold = vb.threshold;
    if (vb.significant) {
      // Up to the last knot with data enough to hold it (>= 30 detections); beyond it the model keeps its value.
      size_t last = 0;
      for (size_t k = 0; k < vb.samples.size(); ++k)
        if (vb.samples[k] >= 30) last = k;
      fit.noise.range_bias_by_viewing.assign(vb.values.data(), vb.values.data() + last + 1);
    }
    fit.noise.range_bias_viewing_step = step;
  }
  const SigmaFit& range_fit = range.sigma;
  const std::vector<double>& centred = range.centred;
  fit.sigma_r0 = estimate(range_fit.theta(0), range_fit.covariance(0, 0), z, true);
  fit.k_r = estimate(range_fit.theta(1), range_fit.covariance(1, 1), z, true);
  fit.k_r2 = sigma_terms == 3 ? estimate(range_fit.theta(2), range_fit.covariance(2, 2), z, true)
                              : Estimate{0.0, 0.0, 0.0, 0.0};
  fit.range_bias0 = estimate(range.bias(0), range.bias_cov(0, 0), z, false);
  fit.range_bias_slope = estimate(range.bias(1), range.bias_cov(1, 1), z, false);
  fit.range_bias_quadratic = bias_terms >= 3 ? estimate(range.bias(2), range.bias_cov(2, 2), z, false)
                                             : Estimate{0.0, 0.0, 0.0, 0.0};
  fit.range_bias_cubic = bias_terms == 4 ? estimate(range.bias(3), range.bias_cov(3, 3), z, false)
                                         : Estimate{0.0, 0.0, 0.0, 0.0};
  {
    std::vector<Eigen::VectorXd> f_range_ext(n);
    for (size_t i = 0; i < n; ++i) {
      f_range_ext[i] = Eigen::VectorXd(sigma_terms + 1);
      f_range_ext[i].head(sigma_terms) = rangeFeatures(r[i], sigma_terms);
      f_range_ext[i](sigma_terms) = r[i] * sec_minus_1[i];
    }
    SigmaFit ext = fitSigma(centred, f_range_ext, o.max_iterations, sigma_terms);
    NoiseEffect effect;
    effect.term = "r*(sec(psi)-1)";
    effect.coefficient = estimate(ext.theta(sigma_terms), ext.covariance(sigma_terms, sigma_terms), z, false);
    effect.lr_statistic = std::max(0.0, 2.0 * (ext.log_likelihood - range_fit.log_likelihood));
    effect.significant = effect.lr_statistic > chi2;
    fit.range_effects.push_back(effect);
  }

  // Bearing: constant bias and constant sigma (the planner's form).
  double mean_phi = 0.0;
  for (double e : ephi) mean_phi += e / static_cast<double>(n);
  std::vector<double> phi_centred(n);
  for (size_t i = 0; i < n; ++i) phi_centred[i] = ephi[i] - mean_phi;
  std::vector<Eigen::VectorXd> f_const(n, Eigen::VectorXd::Ones(1));
  const SigmaFit bearing_fit = fitSigma(phi_centred, f_const, o.max_iterations);
  fit.iterations += bearing_fit.iterations;
  const double sphi = bearing_fit.theta(0);
  fit.sigma_phi = estimate(sphi, bearing_fit.covariance(0, 0), z, true);
  fit.bearing_bias = estimate(mean_phi, sphi * sphi / static_cast<double>(n), z, false);
  const std::pair<const char*, const std::vector<double>*> bearing_terms[] = {{"r", &r},
                                                                              {"sec(psi)-1", &sec_minus_1}};
  for (const auto& [term, values] : bearing_terms) {
    std::vector<Eigen::VectorXd> f_ext(n);
    for (size_t i = 0; i < n; ++i) f_ext[i] = Eigen::Vector2d(1.0, (*values)[i]);
    SigmaFit ext = fitSigma(phi_centred, f_ext, o.max_iterations, 1);
    NoiseEffect effect;
    effect.term = term;
    effect.coefficient = estimate(ext.theta(1), ext.covariance(1, 1), z, false);
    effect.lr_statistic = std::max(0.0, 2.0 * (ext.log_likelihood - bearing_fit.log_likelihood));
    effect.significant = effect.lr_statistic > chi2;
    fit.bearing_effects.push_back(effect);
  }
  fit.noise.sigma_r0 = fit.sigma_r0.value;
  fit.noise.k_r = fit.k_r.value;
  fit.noise.k_r2 = fit.k_r2.value;
  fit.noise.range_bias0 = fit.range_bias0.value;
  fit.noise.range_bias_slope = fit.range_bias_slope.value;
  fit.noise.range_bias_quadratic = fit.range_bias_quadratic.value;
  fit.noise.range_bias_cubic = fit.range_bias_cubic.value;
  fit.noise.sigma_phi = fit.sigma_phi.value;
  fit.noise.bearing_bias = fit.bearing_bias.value;
  for (const Estimate* e : {&fit.sigma_r0, &fit.k_r, &fit.k_r2, &fit.sigma_phi, &fit.range_bias0,
                            &fit.range_bias_slope, &fit.range_bias_quadratic, &fit.range_bias_cubic, &fit.bearing_bias})
    if (!std::isfinite(e->value) || !std::isfinite(e->stddev))
      return Status::inputError("fitObservationModel: the noise fit is degenerate (a non-finite estimate or "
                                "interval): the detections do not vary enough in range");

  // Repeat pairs: the same tag from (nearly) the same true geometry in two
  // frames close in time; their normalised errors' correlation.
  {
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      const ObservationSample& x = *used_samples[a];
      const ObservationSample& y = *used_samples[b];
      if (x.run != y.run) return x.run < y.run;
      return x.landmark != y.landmark ? x.landmark < y.landmark : x.time < y.time;
    });
    RepeatCorrelation& rc = fit.repeats;
    const double edges[] = {0.0, 0.005, 0.05, 0.15, 0.3, 0.6, 1.2};
    for (size_t b = 0; b + 1 < std::size(edges); ++b) rc.by_displacement.push_back({edges[b], edges[b + 1], 0, 0.0, 0.0});
    std::vector<std::array<double, 6>> sums(rc.by_displacement.size(), std::array<double, 6>{});
    auto normalised = [&](size_t i) {
      const ObservationNoise& q = fit.noise;
      return Eigen::Vector2d((er[i] - q.bias(r[i], used_samples[i]->viewing_angle)(0)) / q.sigmaRange(r[i]),
                             (ephi[i] - q.bearing_bias) / q.sigma_phi);
    };
    std::vector<std::pair<size_t, size_t>> pairs;
    std::vector<std::array<double, 3>> range_pairs, bearing_pairs;  // (e_a, e_b, view distance)
    for (size_t k = 1; k < n; ++k) {
      const ObservationSample& x = *used_samples[order[k - 1]];
      const ObservationSample& y = *used_samples[order[k]];
      if (x.landmark < 0 || x.run != y.run || x.landmark != y.landmark || !(y.time - x.time <= o.repeat_time))
        continue;
      if (std::abs(x.range - y.range) <= o.repeat_range &&
          std::abs(mptp::wrapAngle(x.bearing - y.bearing)) <= o.repeat_angle &&
          std::abs(mptp::wrapAngle(x.viewing_angle - y.viewing_angle)) <= o.repeat_angle)
        pairs.emplace_back(order[k - 1], order[k]);
      const double d = viewDistance(x.range, x.bearing, x.viewing_angle, y.range, y.bearing, y.viewing_angle);
      const Eigen::Vector2d ea = normalised(order[k - 1]), eb = normalised(order[k]);
      range_pairs.push_back({ea(0), eb(0), d});
      bearing_pairs.push_back({ea(1), eb(1), d});
      for (size_t b = 0; b < rc.by_displacement.size(); ++b) {
        if (d < rc.by_displacement[b].lo || d >= rc.by_displacement[b].hi) continue;
        ++rc.by_displacement[b].pairs;
        std::array<double, 6>& a = sums[b];
        a[0] += ea(0) * eb(0), a[1] += ea(0) * ea(0), a[2] += eb(0) * eb(0);
        a[3] += ea(1) * eb(1), a[4] += ea(1) * ea(1), a[5] += eb(1) * eb(1);
      }
    }
    rc.pairs_fitted = static_cast<int>(range_pairs.size());
    if (rc.pairs_fitted >= 50) {
      fitCorrelationLength(range_pairs, z * z, &rc.range_rho0, &rc.range_length, &rc.range_length_censored);
      fitCorrelationLength(bearing_pairs, z * z, &rc.bearing_rho0, &rc.bearing_length, &rc.bearing_length_censored);
    } else {
      rc.pairs_fitted = 0;
    }
    for (size_t b = 0; b < rc.by_displacement.size(); ++b) {
      if (rc.by_displacement[b].pairs < 20) continue;
      const std::array<double, 6>& a = sums[b];
      rc.by_displacement[b].range = a[0] / std::sqrt(a[1] * a[2]);
      rc.by_displacement[b].bearing = a[3] / std::sqrt(a[4] * a[5]);
    }
    rc.pairs = static_cast<int>(pairs.size());
    if (rc.pairs >= 20) {
      const double m = static_cast<double>(pairs.size());
      double s12 = 0.0, s11 = 0.0, s22 = 0.0, p12 = 0.0, p11 = 0.0, p22 = 0.0, dphi2 = 0.0;
      std::vector<double> d_range(pairs.size());
      std::vector<Eigen::VectorXd> f(pairs.size());
      for (size_t k = 0; k < pairs.size(); ++k) {
        const auto [a, b] = pairs[k];
        const Eigen::Vector2d ea = normalised(a), eb = normalised(b);
        const double ra = ea(0), rb = eb(0), pa = ea(1), pb = eb(1);
        s12 += ra * rb;
        s11 += ra * ra;
        s22 += rb * rb;
        p12 += pa * pb;
        p11 += pa * pa;
        p22 += pb * pb;
        d_range[k] = (er[a] - er[b]) / std::sqrt(2.0);
        f[k] = rangeFeatures(0.5 * (r[a] + r[b]), 3);
        const double dphi = mptp::wrapAngle(ephi[a] - ephi[b]) / std::sqrt(2.0);
        dphi2 += dphi * dphi;
      }
      auto correlation = [&](double c12, double c11, double c22) {
        const double rho = std::clamp(c12 / std::sqrt(c11 * c22), -0.999999, 0.999999);
        const double se = 1.0 / std::sqrt(m - 3.0);  // Fisher z
        return Estimate{rho, (1.0 - rho * rho) * se, std::tanh(std::atanh(rho) - z * se),
                        std::tanh(std::atanh(rho) + z * se)};
      };
      rc.range = correlation(s12, s11, s22);
      rc.bearing = correlation(p12, p11, p22);
      const SigmaFit frame = fitSigma(d_range, f, o.max_iterations);
      fit.iterations += frame.iterations;
      rc.frame_sigma_r0 = estimate(frame.theta(0), frame.covariance(0, 0), z, true);
      rc.frame_k_r = estimate(frame.theta(1), frame.covariance(1, 1), z, true);
      rc.frame_k_r2 = estimate(frame.theta(2), frame.covariance(2, 2), z, true);
      const double sphi = std::sqrt(dphi2 / m);  // ML of a constant sigma
      rc.frame_sigma_phi = estimate(sphi, sphi * sphi / (2.0 * m), z, true);
    }
    // Every pair of one tag's detections in one run: the fast and slow shared components.
    std::vector<SharedView> views;
    std::map<std::pair<int, int>, int> group_of;
    for (size_t k = 0; k < n; ++k) {
      const ObservationSample& x = *used_samples[order[k]];
      if (x.landmark < 0) continue;
      const auto key = std::make_pair(x.run, x.landmark);
      const auto it = group_of.emplace(key, static_cast<int>(group_of.size())).first;
      const Eigen::Vector2d e = normalised(order[k]);
      views.push_back(SharedView{it->second, e(0), e(1), x.range, x.bearing, x.viewing_angle});
    }
    fitSharedError(views, z, &rc);
    // Each quantity on its own (one may have too few bins), and only
    // components that carry a part of the variance.
    for (int q = 0; q < 2; ++q) {
      const RepeatCorrelation::SharedFit& f = q == 0 ? rc.range_shared : rc.bearing_shared;
      SharedError* out = q == 0 ? fit.noise.range_shared : fit.noise.bearing_shared;
      if (f.groups < 2) continue;
      for (int c = 0; c < 2; ++c)
        if (f.fraction[c].value > 0.0 && f.length[c].value > 0.0)
          out[c] = SharedError{f.fraction[c].value, f.length[c].value};
    }
  }

  // Cells: range x viewing angle, over the candidates inside the field of
  // view and beyond range_min of their size (where range and angle decide).
  const double cell_r = 0.5, cell_psi = 15.0 * mptp::kPi / 180.0;
  struct Acc {
    int n = 0, det = 0;
    double sr = 0, sr2 = 0, sp = 0, sp2 = 0;
  };
  std::map<std::tuple<double, int, int>, Acc> cells;
  for (const ObservationSample& s : samples) {
    const DetectionEnvelope* env = envelopeFor(s.tag_size);
    if (!env) continue;
    const SensingLimits& l = env->limits;
    const double beta = std::abs(mptp::wrapAngle(s.bearing)) + std::atan2(0.5 * s.tag_size, s.range);
    if (beta > 0.5 * l.fov || s.range < l.range_min) continue;
    Acc& a = cells[{s.tag_size, static_cast<int>(s.range / cell_r),
                    static_cast<int>(std::abs(s.viewing_angle) / cell_psi)}];
    ++a.n;
    if (!s.detected) continue;
    const double e_r = s.measured_range - s.range;
    const double e_phi = mptp::wrapAngle(s.measured_bearing - s.bearing);
    if (std::abs(e_r) > o.outlier_range || std::abs(e_phi) > o.outlier_bearing) continue;
    ++a.det;
    a.sr += e_r;
    a.sr2 += e_r * e_r;
    a.sp += e_phi;
    a.sp2 += e_phi * e_phi;
  }
  for (const auto& [key, a] : cells) {
    NoiseCell c;
    c.tag_size = std::get<0>(key);
    c.range_lo = std::get<1>(key) * cell_r;
    c.range_hi = c.range_lo + cell_r;
    c.viewing_lo = std::get<2>(key) * cell_psi;
    c.viewing_hi = c.viewing_lo + cell_psi;
    c.samples = a.n;
    c.detections = a.det;
    if (a.det > 0) {
      c.range_error_mean = a.sr / a.det;
      c.bearing_error_mean = a.sp / a.det;
    }
    if (a.det > 1) {
      c.range_error_std = std::sqrt(std::max(0.0, (a.sr2 - a.sr * a.sr / a.det) / (a.det - 1)));
      c.bearing_error_std = std::sqrt(std::max(0.0, (a.sp2 - a.sp * a.sp / a.det) / (a.det - 1)));
    }
    fit.cells.push_back(c);
  }
  return fit;
}

}  // namespace belief
}  // namespace mptp
