/**
 * @file params.h
 * @brief Plain parameter structs of the belief module (motion noise, observation
 *        noise, camera, sensing limits) and their loader from YAML.
 *
 * The values used by the project live in config/belief.yaml, which documents
 * every key with its unit and the reason for its value. Sensing limits are
 * *derived* from the camera the simulator renders (deriveSensingLimits), so the
 * planner never expects a detection the camera cannot make; a YAML
 * `sensing_override` section may replace individual derived values explicitly.
 */
#ifndef MPTP_BELIEF_PARAMS_H
#define MPTP_BELIEF_PARAMS_H

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mptp/common/status.h"

namespace mptp {
namespace belief {

/**
 * @brief Odometry error parameters alpha1..alpha4 of the paper's W_k
 *        (Thrun et al. 2005, Table 5.6 indexing; see MotionModel::controlNoise).
 *
 * alpha1: rotation variance per squared rotation      [rad^2/rad^2]
 * alpha2: rotation variance per squared translation   [rad^2/m^2]
 * alpha3: translation variance per squared translation [m^2/m^2]
 * alpha4: translation variance per squared rotation   [m^2/rad^2]
 */
struct MotionNoise {
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double alpha3 = 0.0;
  double alpha4 = 0.0;
  /// Standard deviation [rad/s] of the odometry's heading-rate bias, a
  /// constant per power-up of the base (a gyro's residual bias) with a
  /// zero-mean prior: the odometry turns by b T beyond the truth in time T.
  /// W cannot represent it; OdometrySegmentEkf estimates b as a state.
  /// 0 = no bias (the paper's model).
  double heading_bias_stddev = 0.0;
  /// Speeds [m/s, rad/s] at which a control is driven, for its duration
  /// (MotionModel::controlDuration) where the bias's effect grows with time:
  /// the executor's cruise speeds, config/path_follower.yaml's
  /// max_linear_speed and max_angular_speed (so durations are lower bounds).
  double nominal_linear_speed = 0.4;
  double nominal_angular_speed = 1.2;
};

/**
 * @brief One part of a measurement error that the frames of one tag share
 *        (a function of the view, not drawn afresh in each frame): its
 *        fraction of Q's variance, and how it fades as the view changes, the
 *        correlation between two views d apart being exp(-d / length), d the
 *        view distance (belief::viewDistance) [m]. fraction 0 = none.
 */
struct SharedError {
  double fraction = 0.0;  ///< of Q's variance, in [0, 1)
  double length = 0.0;    ///< [m], > 0 when fraction > 0
};

/**
 * @brief Range-bearing noise Q = diag(sigma_r(r)^2, sigma_phi^2) with
 *        sigma_r(r) = sigma_r0 + k_r * r. Setting k_r = 0 gives the plain
 *        constant-noise model of the paper.
 */
struct ObservationNoise {
  double sigma_r0 = 0.05;   ///< range standard deviation at zero range [m]
  double k_r = 0.0;         ///< growth of the range standard deviation [m/m]
  double sigma_phi = 0.02;  ///< bearing standard deviation [rad]
  /// Calibrated measurement bias (measured minus true): range bias
  /// range_bias0 + range_bias_slope r + range_bias_quadratic r^2 [m] (a
  /// constant bias of the apparent size in pixels biases the range like
  /// r^2), bearing bias [rad]. The EKF predicts z = h(x) + bias; 0 = unbiased
  /// (the paper's model).
  double range_bias0 = 0.0;
  double range_bias_slope = 0.0;
  double range_bias_quadratic = 0.0;  ///< [1/m]
  double bearing_bias = 0.0;
  /// Quadratic growth of the range standard deviation [1/m]: a range read
  /// from the tag's apparent size p = fx s / r has sigma_r = r^2 sigma_p /
  /// (fx s), so pixel noise grows it like r^2 (0 = the paper's form).
  /// (Last, so that brace initialisation {sigma_r0, k_r, sigma_phi} keeps its meaning.)
  double k_r2 = 0.0;
  /// Cubic term of the range bias [1/m^2]: r = fx s / p expanded in a
  /// pixel-size bias or noise dp has its next term in r^3 (0 = none).
  double range_bias_cubic = 0.0;
  /// The parts of the range and the bearing error that frames of one tag
  /// share: a fast and a slow Gauss-Markov component in the view distance
  /// each (OdometrySegmentEkf carries them as states per tag); the rest,
  /// 1 - the fractions' sum, is drawn afresh per frame. All fractions 0 =
  /// independent frames (the paper's model).
  SharedError range_shared[2] = {};
  SharedError bearing_shared[2] = {};
  /// The range bias's dependence on the viewing angle psi, in units of
  /// sigma_r(r) (the homography pose of a tag seen nearly face-on trades its
  /// ambiguous tilt against its distance): values at |psi| = k
  /// range_bias_viewing_step, linearly interpolated, the last one beyond.
  /// Added to bias(r) where the tag's facing is known. Empty = none.
  std::vector<double> range_bias_by_viewing = {};
  double range_bias_viewing_step = 0.05;  ///< [rad]

  /// @brief The viewing-angle term at |psi| [units of sigma_r] (0 without a table).
  double viewingBias(double psi) const {
    if (range_bias_by_viewing.empty() || !(range_bias_viewing_step > 0.0) || !std::isfinite(psi)) return 0.0;
    const double u = std::abs(psi) / range_bias_viewing_step;
    const size_t k = static_cast<size_t>(u);
    if (k + 1 >= range_bias_by_viewing.size()) return range_bias_by_viewing.back();
    const double f = u - static_cast<double>(k);
    return (1.0 - f) * range_bias_by_viewing[k] + f * range_bias_by_viewing[k + 1];
  }

  /// @brief Summed shared fraction of the range (dim 0) or bearing (dim 1) error.
  double sharedFraction(int dim) const {
    const SharedError* c = dim == 0 ? range_shared : bearing_shared;
    double sum = 0.0;
    for (int k = 0; k < 2; ++k)
      if (c[k].length > 0.0) sum += c[k].fraction;  // a component without a length is none (no state carries it)
    return sum;
  }
  /// @brief Whether any part of the error is shared between frames.
  bool hasSharedError() const { return sharedFraction(0) > 0.0 || sharedFraction(1) > 0.0; }

  /// @brief Range standard deviation at range r [m].
  double sigmaRange(double r) const { return sigma_r0 + (k_r + k_r2 * r) * r; }
  /// @brief The expected measurement bias (range, bearing) at true range r.
  Eigen::Vector2d bias(double r) const {
    return Eigen::Vector2d(range_bias0 + (range_bias_slope + (range_bias_quadratic + range_bias_cubic * r) * r) * r,
                           bearing_bias);
  }
  /// @brief The bias at true range r and viewing angle psi (NaN: unknown,
  ///        bias(r) alone).
  Eigen::Vector2d bias(double r, double psi) const {
    Eigen::Vector2d b = bias(r);
    b(0) += sigmaRange(r) * viewingBias(psi);
    return b;
  }
  /// @brief d(range bias)/dr at range r [m/m].
  double rangeBiasDerivative(double r) const {
    return range_bias_slope + (2.0 * range_bias_quadratic + 3.0 * range_bias_cubic * r) * r;
  }

  /// @brief Constant (range-independent) noise.
  static ObservationNoise constant(double sigma_r, double sigma_phi) {
    ObservationNoise n;
    n.sigma_r0 = sigma_r;
    n.k_r = 0.0;
    n.sigma_phi = sigma_phi;
    return n;
  }
};

/// @brief The simulated camera and the AprilTags it must detect.
struct CameraParams {
  int image_width = 640;            ///< [px]
  int image_height = 480;           ///< [px]
  double fx = 525.0;                ///< horizontal focal length [px]
  double tag_size = 0.16;           ///< edge of the tag's black square [m]
  double min_tag_pixels = 24.0;     ///< smallest reliably detected tag edge [px]
  double min_foreshortening = 0.5;  ///< smallest cos(viewing angle) accepted [-]
};

/**
 * @brief Where a tag can be detected from, relative to the robot and the tag.
 *
 * A tag at range r, bearing phi (robot frame) and viewing angle psi (between
 * the tag's facing direction and the direction from the tag to the robot) is
 * detectable iff (see canDetect):
 *   range_min <= r <= range_max * cos(psi)   (foreshortened edge >= min pixels),
 *   |phi| + atan(tag_size / 2 / r) <= fov / 2 (the whole tag is in the image),
 *   |psi| <= max_viewing_angle.
 */
struct SensingLimits {
  double range_min = 0.0;          ///< [m]
  double range_max = 0.0;          ///< face-on detection range [m]
  double fov = 0.0;                ///< full horizontal field of view [rad]
  double max_viewing_angle = 0.0;  ///< [rad], in [0, pi/2)
  double tag_size = 0.0;           ///< [m], for the field-of-view margin

  /// @brief Whether a tag at (range, bearing, viewing_angle) is detectable.
  bool canDetect(double range, double bearing, double viewing_angle) const;
};

/**
 * @brief Sensing limits implied by the camera:
 *   range_max = fx * tag_size / min_tag_pixels   (tag edge >= min_tag_pixels face-on),
 *   range_min = fx * tag_size / min(width, height) (tag still fits in the image),
 *   fov = 2 * atan(width / 2 / fx),
 *   max_viewing_angle = acos(min_foreshortening) (60 deg for 0.5: the apparent
 *   width is halved).
 * The camera must be valid (see validateCamera).
 */
SensingLimits deriveSensingLimits(const CameraParams& camera);

/// @brief Checks that camera parameters are usable (positive sizes, ratio in (0, 1]).
Status validateCamera(const CameraParams& camera);

/// @brief Explicit replacements for derived sensing limits; unset = derived.
struct SensingOverride {
  std::optional<double> range_min;
  std::optional<double> range_max;
  std::optional<double> fov;
  std::optional<double> max_viewing_angle;

  bool any() const { return range_min || range_max || fov || max_viewing_angle; }
};

/// @brief `derived` with every value set in `override_values` replaced.
SensingLimits applyOverride(SensingLimits derived, const SensingOverride& override_values);

/// @brief All parameters of the belief module.
struct BeliefParams {
  MotionNoise motion;
  ObservationNoise observation;
  CameraParams camera;
  SensingOverride sensing_override;
  /// Effective limits: deriveSensingLimits(camera), or the calibrated
  /// envelope when a calibration is included, with sensing_override applied.
  SensingLimits sensing;
  /// The included calibration file ("" = none: the hand-set values) and the
  /// command that produced it (its provenance).
  std::string calibration;
  std::string calibration_command;
};

/**
 * @brief The sensing limits for a tag of edge `tag_size` [m]: params.sensing
 *        with range_max scaled by tag_size / sensing.tag_size (range_max =
 *        fx tag_size / min_tag_pixels is linear in the size; sensing.tag_size
 *        is the size the limits hold for: the camera's for derived limits,
 *        the envelope's for a calibration) unless sensing_override fixes it,
 *        and the tag's own size for the field-of-view margin. tag_size <= 0:
 *        params.sensing unchanged. The planner and the localisation EKF use it alike.
 */
SensingLimits limitsForTag(const BeliefParams& params, double tag_size);

/**
 * @brief Loads BeliefParams from a YAML file (format: config/belief.yaml).
 *
 * Every key of `motion`, `observation` and `camera` is required; the optional
 * `sensing_override` map may hold range_min, range_max, fov, max_viewing_angle.
 * The optional `calibration` names a file written by mptp_calibrate (relative
 * to this one's directory): its motion, observation and sensing sections
 * (all required there, with a provenance) replace the hand-set motion and
 * observation values and the sensing limits derived from the camera.
 * Unknown keys are errors (they are usually typos). Errors are kInputError
 * (kNotFound for a missing file) and name the file, the key and, where known,
 * line:column. apply_calibration = false: the hand-set values, with
 * `calibration` resolved but neither read nor applied (what a calibration is
 * compared against).
 */
Result<BeliefParams> loadBeliefParams(const std::string& path, bool apply_calibration = true);

/// @brief As loadBeliefParams, from YAML text; `source_name` is used in messages.
Result<BeliefParams> parseBeliefParams(const std::string& yaml_text, const std::string& source_name,
                                       bool apply_calibration = true);

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_PARAMS_H
