/**
 * @file motion_calibration.h
 * @brief Fits the paper's odometry noise alpha1..alpha4 (MotionModel's W) to
 *        recorded segments of motion by maximum likelihood (issue 12 item 4),
 *        and reports separately what W cannot represent: a bias common to the
 *        segments (a scale error of the translation or of the rotations).
 *
 * Data. One OdometrySegment per straight-line control: the true poses at its
 * start and end (ground truth or motion capture) and the odometry poses at
 * the same instants. Its true control is u = controlBetween(truth_start,
 * truth_end) = (rot1, trans, rot2); the odometry's is the same decomposition
 * of the odometry motion, measured against u (so the residual is defined for
 * every segment, also where the odometry's own decomposition would flip):
 *   e1 = wrap(atan2(odometry displacement in its start frame) - rot1),
 *   e2 = |odometry displacement| - trans,
 *   e3 = wrap(odometry heading change - rot1 - e1 - rot2) ... = the rest.
 * A segment whose true translation is below turn_threshold is a turn on the
 * spot; only its heading change is used, e = wrap(dtheta_odom - dtheta_true),
 * with variance alpha1 dtheta^2 (u = (dtheta, 0, 0)).
 *
 * Model. Under the paper's model the residuals are independent normals with
 * variances linear in alpha (MotionModel::controlNoise):
 *   var e1 = alpha1 rot1^2 + alpha2 trans^2,
 *   var e2 = alpha3 trans^2 + alpha4 (rot1^2 + rot2^2),
 *   var e3 = alpha1 rot2^2 + alpha2 trans^2.
 * The maximum-likelihood alpha (alpha >= 0) is found by Fisher scoring from
 * the least-squares moment estimate; the confidence intervals are the normal
 * ones from the inverse Fisher information at the estimate (clamped at 0).
 *
 * Heading-rate bias. A gyro's residual bias b (rad/s, constant from one
 * power-up of the base to the next power-up, then drawn anew) turns the
 * odometry's heading by b T over a segment of duration T beyond the truth:
 * it is neither zero-mean per segment nor independent across segments, so W
 * cannot hold it, and a fit that left it in the residuals would report it as
 * alpha1 (turns) and alpha2 (straight runs). With fit_heading_bias (default)
 * the model is the paper's W plus a bias b_k per run k (OdometrySegment::run,
 * one recording between power-ups): the heading residuals are
 *   turn on the spot: e - b_k T,   straight: e1 - b_k T/2, e3 - b_k T/2
 * (for a constant forward speed a heading that drifts linearly during the
 * translation bends the path as a rotation of b T/2 before it, and the rest
 * b T/2 after it). b_k (weighted least squares given alpha) and alpha (Fisher
 * scoring given b) are fitted alternately to the joint maximum. Segments of
 * unknown duration carry no bias term.
 *
 * Across runs the bias is a draw of a zero-mean distribution (what is left
 * after the driver's start-up gyro calibration has no preferred sign): its
 * standard deviation is estimated as the root mean square of the runs' b_k,
 * less their estimation variances, with a chi-square interval on as many
 * degrees of freedom as there are runs (one run gives |b_1|, a wide
 * estimate; record several power-ups). OdometrySegmentEkf carries b as a
 * state with that prior.
 *
 * Systematic error. Beyond the bias, a calibration error of the wheels is
 * neither zero-mean nor independent across segments either. The fit reports
 * the mean relative residuals (e2 / trans over the straight segments, the
 * heading residual / rotation over all turning, both after the bias is
 * removed) and the mean heading residual per second before it is removed,
 * with their standard errors; a bias is "significant" when its interval at
 * the fit's confidence excludes 0.
 */
#ifndef MPTP_BELIEF_MOTION_CALIBRATION_H
#define MPTP_BELIEF_MOTION_CALIBRATION_H

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mptp/belief/params.h"
#include "mptp/common/status.h"

namespace mptp {
namespace belief {

/// @brief One straight-line control, seen by the truth and by the odometry.
struct OdometrySegment {
  Eigen::Vector3d truth_start = Eigen::Vector3d::Zero();  ///< map frame (x, y, theta)
  Eigen::Vector3d truth_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_start = Eigen::Vector3d::Zero();   ///< odom frame, same instants
  Eigen::Vector3d odom_end = Eigen::Vector3d::Zero();
  double duration = 0.0;  ///< [s] start to end; 0 = unknown (no drift-rate estimate)
  int run = 0;            ///< recording between power-ups of the base (its own heading-rate bias)
};

/// @brief An estimate with its standard error and confidence interval.
struct Estimate {
  double value = 0.0;
  double stddev = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  /// @brief Whether the interval excludes 0 (for a bias: it is significant).
  bool excludesZero() const { return lower > 0.0 || upper < 0.0; }
};

/// @brief Options of fitMotionNoise.
struct MotionFitOptions {
  double confidence = 0.999;     ///< two-sided level of the intervals
  double turn_threshold = 0.05;  ///< [m] true translation below this: a turn on the spot
  double min_rotation = 0.05;    ///< [rad] rotations below this carry no rotation bias sample
  bool fit_heading_bias = true;  ///< a heading-rate bias per run (see the file comment)
  int max_iterations = 100;
};

/// @brief One run's fitted heading-rate bias.
struct RunHeadingBias {
  int run = 0;
  int segments = 0;   ///< segments of known duration in the run
  Estimate bias;      ///< [rad/s] b_k: odometry heading rate minus the truth's
};

/// @brief The fitted alphas, their intervals, and the systematic error.
struct MotionNoiseFit {
  MotionNoise noise;               ///< the maximum-likelihood alphas
  std::array<Estimate, 4> alpha;   ///< alpha1..alpha4 with intervals
  int segments = 0;                ///< used (straight + turns on the spot)
  int turns_on_spot = 0;
  int residuals = 0;
  int iterations = 0;
  double log_likelihood = 0.0;
  /// Mean of e2 / trans over the straight segments: the odometry's
  /// translation scale error (+0.01 = it reports 1 % too far).
  Estimate translation_scale_bias;
  /// Mean of (heading residual) / |true rotation| over the segments that turn
  /// by at least min_rotation: the odometry's rotation scale error.
  Estimate rotation_scale_bias;
  /// Mean of (heading residual) / duration over the segments with a known
  /// duration [rad/s]: a heading drift in time, as a gyro's residual bias
  /// makes (zero stddev when no segment has a duration). Before the fitted
  /// bias is removed.
  Estimate heading_drift_rate;
  /// Per run, the fitted heading-rate bias (empty without fit_heading_bias).
  std::vector<RunHeadingBias> run_heading_bias;
  /// The bias's spread across runs [rad/s] (value: the RMS estimate, and its
  /// interval; 0 without fit_heading_bias or without durations). It is what
  /// MotionNoise::heading_bias_stddev takes.
  Estimate heading_bias_stddev;
};

/**
 * @brief Maximum-likelihood alpha1..alpha4 from the segments (see the file
 *        comment). kInputError, naming what is missing, if the segments
 *        cannot determine every alpha (e.g. no turns: alpha1 and alpha4 are
 *        unobservable) or contain a non-finite pose.
 */
Result<MotionNoiseFit> fitMotionNoise(const std::vector<OdometrySegment>& segments,
                                      const MotionFitOptions& options = MotionFitOptions{});

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_MOTION_CALIBRATION_H
