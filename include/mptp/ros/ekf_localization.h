/**
 * @file ekf_localization.h
 * @brief EkfLocalization (issue 7, item 2): the paper's EKF (belief::Ekf,
 *        eq:predict and eq:update) run on wheel odometry and AprilTag
 *        range-bearing detections, publishing the belief as
 *        geometry_msgs/PoseWithCovarianceStamped and TF map->odom.
 *
 * Odometry is turned into controls the way the paper defines them: one
 * straight-line control u = (drot1, dtrans, drot2) per *segment* of motion,
 * with W evaluated for the whole segment, never per odometry message. W grows
 * with the square of the control (W = diag(alpha1 drot1^2 + ...)), so splitting
 * a metre into fifty 2 cm increments and adding their W's would shrink the
 * predicted variance fifty-fold; instead the filter keeps the belief at the
 * segment start and predicts from it with u = controlBetween(odom_start,
 * odom_now) for every message (OdometrySegmentEkf). A segment ends
 *  - at each accepted measurement update (the belief changes there), and
 *  - where the odometry path stops being rotate-translate-rotate, by the same
 *    rules as the simulator's wheel odometry (sim::OdometryOptions: path and
 *    rotation tolerances, maximal length), evaluated on the odometry poses.
 * A segment in which the base never moved forward (odometry twist |v| at most
 * turn_in_place_speed) is a turn on the spot: W and the Jacobians are taken
 * for u = (dtheta, 0, 0). Its odometry still shows a few centimetres of
 * translation (the alpha4 noise), and controlBetween would decompose such a
 * tiny translation into two arbitrary rotations (drot1 = its direction) whose
 * W is orders of magnitude too large. The mean always follows the odometry
 * displacement exactly.
 * Detections are applied at their own stamp: the odometry pose at that time is
 * interpolated from a short history, and detections that arrive before the
 * odometry of their time wait for it.
 */
#ifndef MPTP_ROS_EKF_LOCALIZATION_H
#define MPTP_ROS_EKF_LOCALIZATION_H

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Core>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

/// @brief When an odometry segment is closed (mirrors sim::OdometryOptions).
struct SegmentOptions {
  double path_tolerance = 0.1;      ///< [m] path length - straight distance
  double rotation_tolerance = 0.3;  ///< [rad] sum|dtheta| - (|drot1| + |drot2|)
  double max_segment_length = 0.0;  ///< [m]; 0 = no limit
  double max_odom_jump = 1.0;       ///< [m] a larger step between two messages is an odometry reset
  double history = 5.0;             ///< [s] of odometry kept for interpolation
  /// [m/s] a segment whose odometry |v| never exceeds this is a turn on the spot
  double turn_in_place_speed = 0.005;
};

/// @brief The outcome of one measurement.
enum class UpdateOutcome {
  kAccepted,
  kGated,     ///< rejected by the Mahalanobis gate
  kStale,     ///< older than the current segment start / the odometry history
  kFailed,    ///< the EKF refused it (degenerate geometry, not finite)
};

/**
 * @brief The ROS-independent part of the node: belief bookkeeping over
 *        odometry segments (see the file comment). Times are seconds.
 */
class OdometrySegmentEkf {
 public:
  OdometrySegmentEkf(const belief::Ekf& ekf, const SegmentOptions& options);

  /// @brief Sets the belief at the odometry pose `odom` of time t.
  void reset(const belief::Belief& belief, double t, const Eigen::Vector3d& odom);
  /// @brief Resets the belief at the latest odometry sample (needs one).
  void resetBelief(const belief::Belief& belief);
  bool initialised() const { return initialised_; }
  /// @brief Whether an odometry sample has been seen.
  bool hasOdometry() const { return have_odometry_; }

  /// @brief Adds an odometry sample with the base's forward speed v [m/s]
  ///        (t must not decrease; a jump in time backwards or in space beyond
  ///        max_odom_jump restarts the segment with the belief kept).
  void addOdometry(double t, const Eigen::Vector3d& odom, double v = 0.0);

  /// @brief The belief at the latest odometry sample.
  belief::Belief current() const;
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

  int segmentCount() const { return segments_; }
  double segmentStartTime() const { return t0_; }

 private:
  struct Sample {
    double t;
    Eigen::Vector3d odom;
    double speed;  ///< |v| [m/s]
  };
  /// Odometry pose at time t by interpolation of the history (t within it).
  Eigen::Vector3d odometryAt(double t) const;
  belief::Belief predictTo(const Eigen::Vector3d& odom) const;
  void startSegment(double t, const Eigen::Vector3d& odom, const belief::Belief& belief);
  void trimHistory();

  belief::Ekf ekf_;
  SegmentOptions options_;
  bool initialised_ = false;
  bool have_odometry_ = false;
  belief::Belief b0_;               ///< belief at the segment start
  Eigen::Vector3d o0_ = Eigen::Vector3d::Zero();  ///< odometry pose at the segment start
  double t0_ = 0.0;
  double path_length_ = 0.0;        ///< odometry path since the segment start [m]
  double rotation_sum_ = 0.0;       ///< summed |dtheta| since the segment start [rad]
  double max_speed_ = 0.0;          ///< largest |v| since the segment start [m/s]
  double latest_t_ = 0.0;
  Eigen::Vector3d latest_odom_ = Eigen::Vector3d::Zero();
  std::deque<Sample> history_;
  int segments_ = 0;
};

/// @brief Parameters of the node (config/ekf_localization.yaml documents each).
struct EkfLocalizationOptions {
  std::string world_file = "config/worlds/office.yaml";
  std::string belief_config = "config/belief.yaml";
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool use_world_start = true;        ///< start from the world's start pose and covariance
  double mahalanobis_gate = 13.82;    ///< squared Mahalanobis distance (chi^2(2) 99.9%); <= 0: off
  double motion_noise_scale = 1.0;    ///< multiplies belief.yaml's alpha1..alpha4 [-]
  double observation_noise_scale = 1.0;  ///< multiplies sigma_r0, k_r, sigma_phi [-]
  double detection_timeout = 1.0;     ///< [s] detections waiting longer for odometry are dropped
  bool publish_tf = true;             ///< broadcast map->odom
  double transform_tolerance = 0.0;   ///< [s] added to the map->odom stamp
  SegmentOptions segments;
};

/// @brief Reads EkfLocalizationOptions from a private node handle.
EkfLocalizationOptions readEkfLocalizationOptions(const ros::NodeHandle& private_nh);

/// @brief The planar belief as a 6x6 PoseWithCovariance (x, y, yaw entries;
///        z, roll and pitch rows are zero: the robot is planar).
geometry_msgs::PoseWithCovariance beliefToPoseWithCovariance(const belief::Belief& belief);
/// @brief The (x, y, yaw) belief of a PoseWithCovariance.
belief::Belief beliefFromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& msg);

/// @brief The node: odometry + tag detections in, belief and TF map->odom out
///        (see the file comment; parameters in config/ekf_localization.yaml).
class EkfLocalization {
 public:
  EkfLocalization(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~EkfLocalization();

  /// @brief Loads the world (landmark map) and belief.yaml, subscribes and advertises.
  Status start();

  /// @brief Counters of measurement outcomes since start.
  struct Statistics {
    long odometry = 0, detections = 0, accepted = 0, gated = 0, stale = 0, failed = 0,
         unknown_landmark = 0;
  };
  const Statistics& statistics() const { return stats_; }

 private:
  struct Pending {
    double t;
    Eigen::Vector2d z;
    Eigen::Vector2d landmark;
    std::string name;
  };
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onDetections(const mptp::TagDetectionArray::ConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void processPending();
  void apply(const Pending& p);
  void publish(const ros::Time& stamp);

  ros::NodeHandle nh_, private_nh_;
  EkfLocalizationOptions options_;
  world::World world_;
  std::map<std::string, Eigen::Vector2d> landmarks_by_name_;
  std::map<int, Eigen::Vector2d> landmarks_by_tag_;
  std::unique_ptr<OdometrySegmentEkf> filter_;
  std::optional<belief::Belief> initial_;  ///< waiting for the first odometry
  std::vector<Pending> pending_;
  Statistics stats_;

  ros::Subscriber odom_sub_, detections_sub_, initial_pose_sub_;
  ros::Publisher belief_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_EKF_LOCALIZATION_H
