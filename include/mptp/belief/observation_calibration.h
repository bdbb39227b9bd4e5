/**
 * @file observation_calibration.h
 * @brief Fits the planner's observation model to recorded detections (issue
 *        12 item 4): the range-bearing noise Q (sigma_r(r) = sigma_r0 +
 *        k_r r, sigma_phi) by maximum likelihood, the measurement bias Q
 *        cannot represent, whether the noise also depends on the viewing
 *        angle or (for the bearing) the distance, and the detection envelope
 *        of SensingLimits per tag size: the range, field of view and viewing
 *        angle inside which a stated detection rate holds.
 *
 * Data. One ObservationSample per (camera frame, tag that could have been
 * seen): its true geometry from the true pose and the map (range, bearing,
 * viewing angle), whether the camera reported it, and what it measured.
 * "Could have been seen" is the caller's wide candidate set (in front of the
 * camera, facing it, in line of sight); the envelope is found inside it.
 *
 * Repeats. Where the data hold several frames of one tag at the same true
 * geometry (observation stops of more than one frame), the correlation of
 * their normalised errors says how much of Q is shared by the frames: an
 * EKF that takes every frame as independent is overconfident by up to that.
 *
 * Envelope. With rho = r / cos(psi) (SensingLimits' range limit is
 * range_max cos(psi)) and the tag's outer bearing beta = |phi| +
 * atan(tag_size / 2r), the samples are binned along one of rho, |psi| and
 * beta at a time, the other two restricted to well inside their current
 * limits; each limit is the lower edge of the first bin (with enough
 * samples) whose detection rate falls below the stated rate, searched
 * outwards. range_min is the lower edge of the first bin in r, from 0,
 * whose rate reaches it. Three passes settle the coupling. A limit the data
 * never saw fail is marked censored: the true limit lies beyond it.
 *
 * Noise. Over the detections inside the envelope (the planner predicts only
 * those), with residuals e_r = z_r - r, e_phi = wrap(z_phi - phi):
 *   e_r ~ N(b0 + b1 r [+ b2 r^2], sigma_r(r)^2),  e_phi ~ N(b_phi, sigma_phi^2),
 *   sigma_r(r) = sigma_r0 + k_r r [+ k_r2 r^2],
 * the biases by weighted least squares and the sigmas by Fisher scoring,
 * alternated. Each r^2 term (a range read from the tag's apparent size has
 * its pixel noise and pixel bias grow like r^2) is a likelihood-ratio test
 * against the linear form, and is part of the fitted model when significant. Intervals are normal ones from the inverse Fisher information
 * (clamped at 0 for the sigmas). The extra effects are likelihood-ratio
 * tests of one more sigma term each, of either sign: for the range
 * r (sec psi - 1) (positive: noisier when foreshortened; negative: noisier
 * face-on, where the tag's pose is least well conditioned), for the bearing
 * r and sec psi - 1; an effect is "significant" when its statistic exceeds
 * the chi^2(1) quantile at the fit's confidence.
 */
#ifndef MPTP_BELIEF_OBSERVATION_CALIBRATION_H
#define MPTP_BELIEF_OBSERVATION_CALIBRATION_H

#include <string>
#include <utility>
#include <vector>

#include "mptp/belief/motion_calibration.h"
#include "mptp/belief/params.h"
#include "mptp/common/status.h"

namespace mptp {
namespace belief {

/// @brief One tag that could have been seen in one camera frame.
struct ObservationSample {
  double tag_size = 0.0;       ///< [m] edge of the black square
  double range = 0.0;          ///< [m] true, robot centre -> tag centre, planar
  double bearing = 0.0;        ///< [rad] true, in the robot frame
  double viewing_angle = 0.0;  ///< [rad] true, tag normal vs direction to the robot
  bool detected = false;
  double measured_range = 0.0;    ///< [m] when detected
  double measured_bearing = 0.0;  ///< [rad] when detected
  int landmark = -1;              ///< which tag (-1: unknown; then no repeat pairs)
  double time = 0.0;              ///< [s] of the frame
  int run = 0;                    ///< which recording (pairs are taken within one)
};

/// @brief Options of fitObservationModel.
struct ObservationFitOptions {
  double confidence = 0.999;     ///< two-sided level of the intervals and tests
  double detection_rate = 0.9;   ///< the envelope's stated rate
  double range_bin = 0.5;        ///< [m] bin width along rho and r
  double angle_bin = 0.1745;     ///< [rad] (10 deg) bin width along |psi|
  double bearing_bin = 0.0698;   ///< [rad] (4 deg) bin width along beta
  int min_bin_samples = 20;      ///< bins with fewer samples are skipped
  /// A detection whose residual exceeds these is an outlier (a misread tag,
  /// a wrong association): counted and left out of the noise fit.
  double outlier_range = 1.0;    ///< [m]
  double outlier_bearing = 0.2;  ///< [rad]
  int max_iterations = 100;
  /// Repeat pairs: two detections of one tag from frames at most
  /// `repeat_time` apart whose true geometry differs by at most these (a
  /// robot standing at one stop for several frames).
  double repeat_time = 2.0;       ///< [s]
  double repeat_range = 0.005;    ///< [m]
  double repeat_angle = 0.002;    ///< [rad] bearing and viewing angle
};

/// @brief How much of the measurement error frames at the same geometry share.
///        Pairs are consecutive detections of one tag in one run; they
///        overlap (a-b, b-c), so the intervals, which take them as
///        independent, are somewhat too narrow.
struct RepeatCorrelation {
  int pairs = 0;        ///< repeat pairs inside the envelope
  /// Correlation of the two frames' errors (after the fitted bias, each
  /// divided by the fitted sigma at its range), with a Fisher-z interval:
  /// the fraction of Q's variance that is a function of the geometry, not
  /// drawn afresh in each frame. 0 = white noise, the EKF's assumption.
  Estimate range, bearing;
  /// Per-frame part alone: sigma of (e1 - e2) / sqrt(2), fitted as
  /// sigma_r0 + k_r r + k_r2 r^2 (range) and a constant (bearing).
  Estimate frame_sigma_r0, frame_k_r, frame_k_r2, frame_sigma_phi;
  /// How the sharing fades with the view: the correlation over consecutive
  /// detections of one tag (at most repeat_time apart), binned by their
  /// viewDistance.
  struct Bin {
    double lo = 0.0, hi = 0.0;  ///< [m]
    int pairs = 0;
    double range = 0.0, bearing = 0.0;  ///< correlations (0 when pairs < 20)
  };
  std::vector<Bin> by_displacement;
  /// The correlation as rho(d) = rho0 exp(-d / L) in the view distance d,
  /// by maximum likelihood over those pairs (each a bivariate normal of the
  /// normalised errors); L's interval from the profile likelihood. pairs_fitted
  /// = 0: too few pairs (< 50). A bound at the searched range's edge [1 mm,
  /// 20 m] is marked censored.
  int pairs_fitted = 0;
  Estimate range_rho0, range_length, bearing_rho0, bearing_length;
  bool range_length_censored = false, bearing_length_censored = false;

  /// The sharing as OdometrySegmentEkf models it: two Gauss-Markov
  /// components in the view distance d, rho(d) = a_fast exp(-d / L_fast) +
  /// a_slow exp(-d / L_slow) (L_fast <= L_slow). Fitted over every pair of
  /// detections of one tag in one run (not only consecutive ones: the slow
  /// part shows between views metres apart), binned in log d, by weighted
  /// least squares of the binned correlations (weight: the distinct frames in
  /// a bin, not its pairs, which share frames). Intervals: the delete-one
  /// jackknife over the (run, tag) groups, the lengths in log. groups < 2:
  /// not fitted.
  struct SharedFit {
    int groups = 0;
    long long pairs = 0;
    Estimate fraction[2], length[2];  ///< [0] fast, [1] slow; length [m]
    double rms_residual = 0.0;        ///< of the fit to the binned correlations
  };
  SharedFit range_shared, bearing_shared;
  /// Those pairs' correlations by view distance (log bins; 0 when < 20 pairs).
  std::vector<Bin> by_view_distance;
};

/**
 * @brief How far apart two views of one tag are [m]: the root mean square of
 *        the robot's displacement in the tag's frame (r (cos psi, sin psi))
 *        and the tag's displacement in the robot's frame (r (cos phi, sin
 *        phi)). A translation by delta gives about delta; a turn on the spot
 *        by dtheta, r dtheta / sqrt(2).
 */
double viewDistance(double range_a, double bearing_a, double viewing_a, double range_b, double bearing_b,
                    double viewing_b);

/// @brief The detection envelope of one tag size.
struct DetectionEnvelope {
  double tag_size = 0.0;
  SensingLimits limits;          ///< in SensingLimits' form
  bool range_max_censored = false;  ///< never seen to fail: the limit is beyond
  bool range_min_censored = false;  ///< no samples closer: the limit may be below
  bool fov_censored = false;
  bool viewing_angle_censored = false;
  int samples = 0;               ///< of this tag size
  int inside = 0;                ///< of them inside the envelope
  Estimate rate_inside;          ///< detection rate inside (normal interval)
  Estimate rate_outside;         ///< and outside it
};

/// @brief One extra noise term tested against the planner's form.
struct NoiseEffect {
  std::string term;              ///< e.g. "r*(sec(psi)-1)"
  Estimate coefficient;          ///< its sigma coefficient in the extended fit (signed)
  double lr_statistic = 0.0;     ///< 2 (logL_extended - logL_base)
  bool significant = false;
};

/// @brief Binned statistics of the candidates inside the field of view.
struct NoiseCell {
  double tag_size = 0.0;                      ///< [m]
  double range_lo = 0.0, range_hi = 0.0;      ///< [m]
  double viewing_lo = 0.0, viewing_hi = 0.0;  ///< [rad]
  int samples = 0;                            ///< candidates in the cell
  int detections = 0;
  double range_error_mean = 0.0, range_error_std = 0.0;      ///< [m]
  double bearing_error_mean = 0.0, bearing_error_std = 0.0;  ///< [rad]
};

/// @brief The fitted observation model.
struct ObservationModelFit {
  ObservationNoise noise;        ///< the planner's form with its biases, maximum likelihood
  Estimate sigma_r0, k_r, sigma_phi;
  Estimate range_bias0;          ///< [m] mean range error b0 + b1 r: b0
  Estimate range_bias_slope;     ///< [m/m] b1
  Estimate range_bias_quadratic; ///< [1/m] b2 (0 when its test is not significant)
  Estimate range_bias_cubic;     ///< [1/m^2] b3 (0 unless b2 is kept and its own test is significant)
  Estimate k_r2;                 ///< [1/m] sigma_r's r^2 term (0 when its test is not significant)
  /// The likelihood-ratio tests of the r^2 terms, each alone against the
  /// linear bias and sigma; coefficient = its value in that test's fit.
  NoiseEffect bias_quadratic_test, sigma_quadratic_test;
  /// The bias's r^3 term against the quadratic bias (run when b2 is kept).
  NoiseEffect bias_cubic_test;
  /// The range bias's viewing-angle term: the range residual in units of
  /// sigma_r(r) at |psi| = k range_bias_viewing_step (piecewise linear, least
  /// squares, fitted alternately with the polynomial bias), with 99.9 %
  /// intervals by the delete-one jackknife over the (run, tag) groups (frames
  /// of one tag share their errors). In the model (noise.range_bias_by_viewing)
  /// when some knot's |value| / stddev exceeds the Bonferroni-corrected
  /// normal quantile (viewing_bias_max_z against viewing_bias_threshold), up
  /// to the last knot with >= 30 detections.
  std::vector<Estimate> range_bias_by_viewing;
  std::vector<int> range_bias_by_viewing_samples;  ///< detections near each knot (hat weights summed)
  double range_bias_viewing_step = 0.05;
  bool viewing_bias_significant = false;
  double viewing_bias_max_z = 0.0, viewing_bias_threshold = 0.0;
  Estimate bearing_bias;         ///< [rad]
  std::vector<NoiseEffect> range_effects, bearing_effects;
  std::vector<DetectionEnvelope> envelopes;  ///< one per tag size whose envelope the data place, ascending
  /// Tag sizes whose envelope the data cannot place (e.g. never detected),
  /// with the reason; their samples take no part in the fit.
  std::vector<std::pair<double, std::string>> undetermined;
  std::vector<NoiseCell> cells;  ///< range x viewing-angle bins
  RepeatCorrelation repeats;     ///< pairs = 0 when the data hold none
  int samples = 0;
  int detections = 0;            ///< in all
  int used = 0;                  ///< inside an envelope and not outliers: the noise fit's
  int outliers = 0;
  int iterations = 0;
};

/**
 * @brief Fits the model (see the file comment). A tag size whose envelope
 *        cannot be placed is left out and listed in `undetermined`.
 *        kInputError naming the problem on non-finite or negative values, a
 *        tag size <= 0, invalid options, no tag size with an envelope, or too
 *        few detections (< 20 inside the envelopes) to fit.
 */
Result<ObservationModelFit> fitObservationModel(const std::vector<ObservationSample>& samples,
                                                const ObservationFitOptions& options = ObservationFitOptions{});

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_OBSERVATION_CALIBRATION_H
