/**
 * @file model_odometry.h
 * @brief Odometry drawn from the planner's own motion model: its error
 *        follows the paper's odometry model (Sec. "Motion and Sensor Model",
 *        W_k; see MotionModel::controlNoise) per distance travelled and angle
 *        turned, independently of how often it is read.
 *
 * This is the model, not the robot. It generates data with known alphas (the
 * segment EKF's tests; the calibration's self-test, which must recover the
 * alphas it was given). The simulator does not use it: its odometry is
 * sim::BaseOdometry, computed from its wheels and gyro (issue 12).
 *
 * Noise scheme ("segment-exact scale noise"). The true motion is cut into
 * segments; in a run of roadmap edges a segment is one edge (beginSegment() at
 * each edge start), and segments are also cut automatically (see
 * ModelOdometryOptions). At the start of a segment three standard normals
 * z = (z1, z2, z3) are drawn. At any later time t the true motion since the
 * segment start is the control
 *   u(t) = controlBetween(true_start, true(t)) = (drot1, dtrans, drot2),
 * and the odometry pose is
 *   odom(t) = f(odom_start, u(t) + sqrt(diag W(u(t))) .* z),
 * with f the paper's transition (eq. odometry_model) and W its noise
 * covariance. Consequences:
 *  - The error is a deterministic function of the distance travelled and the
 *    angles turned since the segment start; the standard deviations grow
 *    linearly with |drot1|, |dtrans|, |drot2|, as W says (a per-edge scale
 *    error, not a random walk, whose variance would grow only linearly and so
 *    could match W at one edge length only).
 *  - It is rate-independent by construction: reading every step or every 50
 *    steps returns the same values at the same times for the same seed (only
 *    automatic cuts, decided from the samples seen, can move slightly with the
 *    read rate on curved paths).
 *  - Over one whole edge u the odometry displacement is distributed exactly as
 *    MotionModel::sample(x, u) — the model the EKF assumes; with the
 *    same generator state the numbers are identical (z is drawn in the same
 *    order).
 *  - The output is continuous in time (W^(1/2) is continuous in u); zero alphas
 *    give exact odometry.
 */
#ifndef MPTP_BELIEF_MODEL_ODOMETRY_H
#define MPTP_BELIEF_MODEL_ODOMETRY_H

#include <Eigen/Core>
#include <cstdint>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/params.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {

/// @brief Automatic segment cuts. A segment must
///        stay representable as rotate-translate-rotate; it is cut when not.
struct ModelOdometryOptions {
  /// Cut when the path length since the segment start exceeds the straight
  /// distance by more than this [m] (the robot drove a curve or a corner).
  double path_tolerance = 0.1;
  /// Cut when the summed |heading change| since the segment start differs from
  /// |drot1| + |drot2| by more than this [rad] (wiggles, or a sideways nudge).
  double rotation_tolerance = 0.3;
  /// Cut when the straight distance exceeds this [m]; 0 = no limit.
  double max_segment_length = 0.0;
  /// Multiplies all alphas (1 = the planner's model; >1 = a worse robot) [-].
  double noise_scale = 1.0;
};

/// @brief Noisy wheel odometry fed with ground-truth poses (see file comment).
class ModelOdometry {
 public:
  ModelOdometry(const MotionNoise& noise, const ModelOdometryOptions& options,
                std::uint64_t seed);

  /// @brief Restarts at the given true pose [map frame] with the odometry
  ///        pose `odom_pose` [odom frame] (REP-105: usually the origin).
  void reset(const Eigen::Vector3d& true_pose,
             const Eigen::Vector3d& odom_pose = Eigen::Vector3d::Zero());
  /// @brief Feeds the current true pose; returns the odometry pose.
  const Eigen::Vector3d& update(const Eigen::Vector3d& true_pose);
  /// @brief Updates to `true_pose`, then starts a new segment there (an edge start).
  void beginSegment(const Eigen::Vector3d& true_pose);

  /// @brief The last odometry pose [odom frame].
  const Eigen::Vector3d& pose() const { return odom_; }
  /// @brief Number of segments started since reset (explicit and automatic).
  int segmentCount() const { return segments_; }
  /// @brief The effective noise (alphas times noise_scale).
  const MotionNoise& noise() const { return model_.noise(); }

 private:
  void startSegment();

  MotionModel model_;
  ModelOdometryOptions options_;
  mptp::Random rng_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  bool z_drawn_ = false;
  Eigen::Vector3d true_start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d true_last_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d odom_ = Eigen::Vector3d::Zero();
  double path_length_ = 0.0;   ///< summed step translations in the segment [m]
  double rotation_sum_ = 0.0;  ///< summed |step heading changes| in the segment [rad]
  int segments_ = 0;
};

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_MODEL_ODOMETRY_H
