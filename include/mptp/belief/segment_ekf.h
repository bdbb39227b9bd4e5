/**
 * @file segment_ekf.h
 * @brief OdometrySegmentEkf: the paper's EKF (eq:predict, eq:update) run on a
 *        stream of wheel-odometry poses and range-bearing measurements, with
 *        the odometry error modelled the way the planner and the simulator
 *        model it (used by ekf_localization_node).
 *
 * Motion model. The paper's odometry noise is one straight-line control
 * u = (drot1, dtrans, drot2) per *segment* of motion with
 * W = diag(alpha1 drot1^2 + ...), i.e. standard deviations that grow linearly
 * with the motion: a scale error that is the same all along the segment, not
 * a random walk. belief::ModelOdometry draws it exactly so: three standard normals z per segment, and
 *   odom(t) = f(odom_start, u_true(t) + s(u_true(t)) .* z),  s = sqrt(diag W).
 * Splitting a segment into independent predictions would shrink its noise
 * (fifty 2 cm steps have 1/50 of the variance of one metre), and so would
 * restarting the noise at every measurement: the error drawn at the segment
 * start goes on growing after the update, and a filter that forgot it
 * becomes overconfident (mostly in heading) wherever tags are seen often.
 *
 * The filter therefore estimates, within a segment, the 6-vector
 *   y = (x0, z): the pose at the segment start and the segment's noise draw,
 * with prior N((mu0, 0), blockdiag(Sigma0, I)). The pose at any time of the
 * segment is a function of y and of the odometry since the segment start,
 *   x(t) = f(x0, u(t) - s(u(t)) .* z),  u(t) = controlBetween(odom0, odom(t)),
 * so a measurement at any time of the segment (also one that arrives late) is
 * a measurement of y, and the EKF update is done on y with the Jacobian
 * H [df/dx0, -df/du diag(s)], iterated (IEKF: relinearised at the updated
 * mean, at most SegmentOptions::update_iterations times) so that a prior mean that is far off
 * after a landmark-poor stretch does not turn into a confident wrong heading. The belief at time t is y pushed through x(t)
 * (mean) and its Jacobian (covariance). At the segment's end y is
 * marginalised into that belief, and the next segment starts with a fresh z.
 * With no measurement in a segment this is exactly eq:predict with the
 * segment's control.
 *
 * Heading-rate bias. A gyro's residual bias b makes the odometry turn by b T
 * beyond the truth in time T, the same in every segment of a power-up (W
 * cannot hold it: see belief/motion_calibration.h). With
 * MotionNoise::heading_bias_stddev > 0, b is a state: y is the 7-vector
 * (x0, z, b), the control becomes
 *   u_true(t) = u(t) - s .* z - b w,  tau = t - segment start,
 * w = (sbar, 0, tau - sbar) for a translating segment, sbar the path's mean
 * time since the segment start weighted by distance (a heading drifting
 * linearly during a straight run bends it as a rotation of b sbar before it
 * and the rest after; at constant speed sbar = tau / 2, and a base standing
 * after the motion only turns), and (tau, 0, 0) for a turn on the spot. At a segment's end z is marginalised
 * and (pose, b) with their cross-covariance carry over into the next; the
 * prior is b ~ N(0, heading_bias_stddev^2), and a belief reset keeps b's
 * estimate and variance (the bias belongs to the base, not to the pose). With
 * stddev 0, b stays 0 and the filter is the one above.
 *
 * A segment ends where the odometry path stops being rotate-translate-rotate,
 * by the same rules as belief::ModelOdometry's (ModelOdometryOptions: path and
 * rotation tolerances, maximal length), evaluated on the odometry poses; and
 * at a belief reset. A segment in which the base never moved forward
 * (odometry |v| at most turn_in_place_speed) is a turn on the spot: W and the
 * Jacobians are taken for u = (dtheta, 0, 0) (its odometry still shows a few
 * centimetres of alpha4 translation noise, which controlBetween would turn
 * into two large arbitrary rotations with a W orders of magnitude too large);
 * its mean follows the odometry displacement.
 *
 * Polar update. Range and bearing to one known landmark l do not change when
 * the whole trajectory is turned about l (odometry is relative, so are the
 * measurements): along the turn, N_l = (-(y0 - l_y), x0 - l_x, 1, 0, 0, 0, 0)
 * in y, a single landmark observes nothing. An EKF in Cartesian coordinates
 * linearises each measurement at a different estimate, the rows of
 * successive H then span N_l too, and the filter gains information about
 * the turn that the measurements never held (the EKF-SLAM inconsistency,
 * Huang, Mourikis and Roumeliotis, IJRR 2010); and a tag measured precisely
 * pins the robot to a circle about it, which a Gaussian in (x, y) can only
 * draw as its tangent. With polar_update, each measurement of l updates y
 * with x0 in polar coordinates about l, (rho, beta, psi) = (|p0 - l|,
 * atan2(p0 - l), theta0 - beta): the turn about l is the beta axis, h does
 * not depend on beta at any linearisation point (its column of H is 0), and
 * the circle is a line. The chart's mean and covariance are mapped back to y
 * at the posterior mean, where the next update of l starts from again, so a
 * run of measurements of one landmark is one filter in its chart.
 *
 * Shared measurement error. Frames of one tag taken from nearly the same
 * view share most of their error (a function of the view: the detector's
 * corner quantisation, the tag's rendering), so fusing each 5 Hz frame as an
 * independent measurement makes the filter overconfident wherever the robot
 * stands or creeps in front of a tag. With SegmentOptions::shared_error and
 * a noise model with ObservationNoise::range_shared / bearing_shared (the
 * calibration fits them, RepeatCorrelation::SharedFit), the measurement of
 * tag l is
 *   z = h(x) + bias + (sigma_r(r) sum_k s_rk, sigma_phi sum_k s_phik) + v,
 * v ~ N(0, diag((1 - a_r) sigma_r^2, (1 - a_phi) sigma_phi^2)),
 * a the shared fractions' sums, and each component s_k (in units of sigma)
 * a state of l, prior N(0, a_k), appended to y when l is first measured.
 * Between two measurements of l whose views are d apart
 * (belief::viewDistance, from the posterior at the first and the odometry
 * since: standing still is d = 0, whatever the corrections) it is a
 * Gauss-Markov step, s_k <- exp(-d / L_k) s_k + N(0, a_k (1 - exp(-2 d /
 * L_k))), so two frames d apart have the calibrated error correlation
 * sum_k a_k exp(-d / L_k). The states carry over segments (they belong to
 * the tag's view, not to the pose); a belief reset drops them (they were
 * estimated with the pose it replaces), and so does an odometry reset; a tag is dropped
 * (marginalised, exact) once the robot is so far from its last view that
 * every component's correlation is below exp(-6) (d >= |displacement| /
 * sqrt 2), or when more than max_tracked_tags are held (the least recently
 * measured). A Gauss-Markov chain along the route is an approximation of
 * the error as a field over views: a view met again after others is
 * correlated with the last one only.
 *
 * Measurements are applied at their own stamp: the odometry pose at that time
 * is interpolated from a short history. Times are seconds.
 */
#ifndef MPTP_BELIEF_SEGMENT_EKF_H
#define MPTP_BELIEF_SEGMENT_EKF_H

#include <Eigen/Core>
#include <deque>
#include <vector>

#include "mptp/belief/ekf.h"

namespace mptp {
namespace belief {

/// @brief When an odometry segment is closed (mirrors ModelOdometryOptions).
struct SegmentOptions {
  double path_tolerance = 0.1;      ///< [m] path length - straight distance
  double rotation_tolerance = 0.3;  ///< [rad] sum|dtheta| - (|drot1| + |drot2|)
  double max_segment_length = 0.0;  ///< [m]; 0 = no limit
  double max_odom_jump = 1.0;       ///< [m] a larger step between two samples is an odometry reset
  double history = 5.0;             ///< [s] of odometry kept for interpolation
  /// [m/s] a segment whose odometry |v| never exceeds this is a turn on the spot
  double turn_in_place_speed = 0.005;
  /// Iterated-EKF relinearisations per measurement (1 = the plain EKF update).
  int update_iterations = 5;
  /// Add the second-order term of h over the prior (second-order EKF) to the
  /// measurement noise: keeps updates after a wide prior consistent.
  bool second_order = true;
  /// Update in polar coordinates about the measured landmark (see the file
  /// comment): no information about the turn about a single landmark, and
  /// its circle followed exactly. false: Cartesian (x0 as it is).
  bool polar_update = true;
  /// Carry the tags' shared measurement errors as states (see the file
  /// comment) where the noise model has them; false: every frame is
  /// independent with the whole Q (the paper's model).
  bool shared_error = true;
  /// Most tags whose shared errors are held at once (the least recently
  /// measured is dropped first).
  int max_tracked_tags = 16;
};

/// @brief The outcome of one measurement.
enum class UpdateOutcome {
  kAccepted,
  kGated,     ///< rejected by the Mahalanobis gate
  kStale,     ///< older than the current segment start / the odometry history
  kFailed,    ///< the EKF refused it (degenerate geometry, not finite)
};

/**
 * @brief Watches the Mahalanobis gate's verdicts. Landmarks with unique ids
 *        (AprilTags) are not confused with each other, so a run of
 *        `after` detections gated in a row, none accepted in between, says
 *        the belief is overconfident (e.g. after a long landmark-free
 *        stretch), not the detections wrong; a filter that kept gating them
 *        would stay lost. gated() then returns the factor to scale the
 *        covariance by: the run's largest d^2 over chi^2(2) 95 % (5.99),
 *        within [1, max_inflation]; the next detections pass the gate and
 *        correct the belief.
 */
class GatedRunWatch {
 public:
  /// @param after run length that triggers (<= 0: never)
  /// @param max_inflation largest factor (>= 1)
  GatedRunWatch(int after, double max_inflation) : after_(after), max_(max_inflation < 1.0 ? 1.0 : max_inflation) {}
  void accepted() {
    run_ = 0;
    d2_ = 0.0;
  }
  /// @return the covariance factor (> 1) when the run is complete, else 1.
  double gated(double d2);
  int run() const { return run_; }

 private:
  int after_;
  double max_;
  int run_ = 0;
  double d2_ = 0.0;
};

/// @brief The EKF over odometry segments (see the file comment).
class OdometrySegmentEkf {
 public:
  OdometrySegmentEkf(const Ekf& ekf, const SegmentOptions& options);

  /// @brief Sets the belief at the odometry pose `odom` of time t.
  void reset(const Belief& belief, double t, const Eigen::Vector3d& odom);
  /// @brief Resets the belief at the latest odometry sample (needs one).
  void resetBelief(const Belief& belief);
  bool initialised() const { return initialised_; }
  /// @brief Whether an odometry sample has been seen.
  bool hasOdometry() const { return have_odometry_; }

  /// @brief Adds an odometry sample with the base's forward speed v [m/s]
  ///        (t must not decrease; a jump in time backwards or in space beyond
  ///        max_odom_jump restarts the segment with the belief kept).
  void addOdometry(double t, const Eigen::Vector3d& odom, double v = 0.0);

  /// @brief The belief at the latest odometry sample.
  Belief current() const;
  /// @brief Time and odometry pose of the latest sample.
  double latestTime() const { return latest_t_; }
  const Eigen::Vector3d& latestOdometry() const { return latest_odom_; }

  /**
   * @brief A range-bearing measurement z of `landmark` taken at time t
   *        (segment start <= t <= latestTime()). `gate` is the largest accepted
   *        squared Mahalanobis distance of the innovation (<= 0: no gate);
   *        `mahalanobis2` receives it.
   */
  UpdateOutcome update(double t, const Eigen::Vector2d& z, const Eigen::Vector2d& landmark,
                       double gate, double* mahalanobis2 = nullptr);
  /// @brief As above for a landmark facing `landmark_yaw` [rad] (a tag): the
  ///        expected range includes the bias's viewing-angle term
  ///        (ObservationNoise::range_bias_by_viewing; its gradient in the
  ///        pose is left out of H). NaN: unknown facing.
  UpdateOutcome update(double t, const Eigen::Vector2d& z, const Eigen::Vector2d& landmark, double landmark_yaw,
                       double gate, double* mahalanobis2 = nullptr);

  int segmentCount() const { return segments_; }
  /// @brief Tags whose shared errors are states now.
  int trackedTags() const { return static_cast<int>(tags_.size()); }
  /// @brief Size of the state (7 + shared components x tracked tags).
  int stateSize() const { return static_cast<int>(y_mean_.size()); }
  double segmentStartTime() const { return t0_; }

  /// @brief The heading-rate bias estimate [rad/s] and its standard deviation
  ///        (0, 0 when the model has none).
  double headingBias() const { return y_mean_(6); }
  double headingBiasStddev() const;

 private:
  using Jacobian = Eigen::Matrix<double, 3, 7>;  // of the pose in (x0, z, b)
  struct Sample {
    double t;
    Eigen::Vector3d odom;
    double speed;         ///< |v| [m/s]
    double path = 0.0;    ///< the segment's odometry path up to t [m]
    double moment = 0.0;  ///< its integral of (s - t0) over the path [m s]
  };
  /// A tag whose shared errors are states y(offset ...).
  struct TrackedTag {
    Eigen::Vector2d landmark;
    int offset = 0;
    double t = 0.0;            ///< its last accepted measurement
    Eigen::Vector3d pose;      ///< the posterior pose then
    Eigen::Vector3d odom;      ///< and the odometry pose then
  };
  /// One shared component per tag: the quantity (0 range, 1 bearing), fraction, length.
  struct Component {
    int dim;
    double fraction, length;
  };
  /// The segment's path and path moment at time t (interpolated; 0 at its start).
  void motionAt(double t, double* path, double* moment) const;
  /// Odometry pose at time t by interpolation of the history (t within it).
  Eigen::Vector3d odometryAt(double t) const;
  /// The pose at odometry pose `odom` (time t) of the segment for segment state y, and its Jacobian in (x0, z, b).
  Eigen::Vector3d poseAt(const Eigen::VectorXd& y, const Eigen::Vector3d& odom, double t, Jacobian* jacobian) const;
  Belief predictTo(const Eigen::Vector3d& odom, double t) const;
  /// (pose, b, shared states) at the latest sample with their covariance.
  void jointAtLatest(Eigen::VectorXd* mean, Eigen::MatrixXd* cov) const;
  /// Starts a segment at (t, odom) from the joint (pose, b, shared states).
  void startSegment(double t, const Eigen::Vector3d& odom, const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov);
  /// The joint of `belief` and the current bias and shared states (uncorrelated with it).
  Eigen::VectorXd withCarried(const Belief& belief, Eigen::MatrixXd* cov) const;
  /// Drops tracked tag i's states from y (marginalisation).
  void dropTag(size_t i);
  /// Drops the tags that no longer correlate with a view from position `xy`.
  void pruneTags(const Eigen::Vector2d& xy);
  void trimHistory();

  Ekf ekf_;
  SegmentOptions options_;
  bool initialised_ = false;
  bool have_odometry_ = false;
  /// (pose at the segment start, noise draw z, heading-rate bias b, the tracked tags' shared errors)
  Eigen::VectorXd y_mean_ = Eigen::VectorXd::Zero(7);
  Eigen::MatrixXd y_cov_ = Eigen::MatrixXd::Zero(7, 7);
  std::vector<Component> components_;  ///< per tag (none: frames independent)
  std::vector<TrackedTag> tags_;
  Eigen::Vector3d o0_ = Eigen::Vector3d::Zero();  ///< odometry pose at the segment start
  double t0_ = 0.0;
  double path_length_ = 0.0;        ///< odometry path since the segment start [m]
  double path_moment_ = 0.0;        ///< integral of (s - t0) over that path [m s]
  double rotation_sum_ = 0.0;       ///< summed |dtheta| since the segment start [rad]
  double max_speed_ = 0.0;          ///< largest |v| since the segment start [m/s]
  double latest_t_ = 0.0;
  Eigen::Vector3d latest_odom_ = Eigen::Vector3d::Zero();
  std::deque<Sample> history_;
  int segments_ = 0;
};

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_SEGMENT_EKF_H
