/**
 * @file ekf_localization.h
 * @brief EkfLocalization (issue 7, item 2): the paper's EKF (belief::Ekf,
 *        eq:predict and eq:update) run on wheel odometry and AprilTag
 *        range-bearing detections, publishing the belief as
 *        geometry_msgs/PoseWithCovarianceStamped and TF map->odom.
 *
 * The filter is belief::OdometrySegmentEkf (mptp/belief/segment_ekf.h): one
 * straight-line control per odometry segment, W for the whole segment, and
 * the segment's noise draw estimated along with the pose, so measurements
 * inside a segment do not restart the odometry error (the simulator's and the
 * planner's model). Detections are applied at their own stamp (the odometry
 * pose of that time is interpolated); those that arrive before the odometry
 * of their time wait for it.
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
#include "mptp/belief/segment_ekf.h"
#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

// The filter itself is ROS-free (mptp/belief/segment_ekf.h).
using belief::OdometrySegmentEkf;
using belief::SegmentOptions;
using belief::UpdateOutcome;

/// @brief Parameters of the node (config/ekf_localization.yaml documents each).
struct EkfLocalizationOptions {
  std::string world_file = "config/worlds/office.yaml";
  std::string belief_config = "config/belief.yaml";
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool use_world_start = true;        ///< start from the world's start pose and covariance
  /// > 0: the start belief's mean is drawn from N(world start, start
  /// covariance) with this seed (the simulator puts the robot at the world's
  /// start), so that the initial error is a sample of the prior, as a NEES
  /// measurement needs (Bar-Shalom et al. 2001, Sec. 5.4). 0: the world's start.
  int start_draw_seed = 0;
  double mahalanobis_gate = 13.82;    ///< squared Mahalanobis distance (chi^2(2) 99.9%); <= 0: off
  /// This many detections gated in a row (none accepted between) mean the
  /// belief, not the tags, is wrong (an overconfident filter after a long
  /// landmark-free stretch; the tags' ids are unique): the covariance is
  /// scaled by (largest d^2 of the run) / chi^2(2) 95 % (5.99), at most
  /// max_inflation, so that the next detections correct it. 0: never.
  int inflate_after_gated = 3;
  double max_inflation = 25.0;
  double motion_noise_scale = 1.0;    ///< multiplies belief.yaml's alpha1..alpha4 [-]
  double observation_noise_scale = 1.0;  ///< multiplies sigma_r0, k_r, sigma_phi [-]
  double detection_timeout = 1.0;     ///< [s] detections waiting longer for odometry are dropped
  /// Use only detections inside belief.yaml's sensing limits (for the tag's
  /// size, viewing angle from the estimate): Q and the bias are measured
  /// inside that envelope and the planner counts on no other detection.
  bool envelope_only = true;
  bool publish_tf = true;             ///< broadcast map->odom
  double transform_tolerance = 0.0;   ///< [s] added to the map->odom stamp
  SegmentOptions segments;
  /// Lockstep with sim_node: after each odometry message, publish `sim_hold`
  /// (std_msgs/Time) at its stamp + this [s], so that the simulator waits for
  /// the filter on a slow or loaded machine; <= 0 publishes no hold.
  double sim_hold_ahead = 0.25;
  /// Where the filter keeps its latest belief, with the odometry pose and
  /// time it belongs to and the launch's /run_id, so that a respawned node
  /// of the same launch resumes from it (the odometry since is integrated
  /// from the recorded pose) instead of from the world's start. "" =
  /// $ROS_HOME/mptp_ekf/<run_id>/<node name>.yaml; "none" keeps no state.
  std::string state_file;
  double state_period = 0.5;  ///< [s, wall time] between writes of the state file
};

/// @brief Reads EkfLocalizationOptions from a private node handle.
EkfLocalizationOptions readEkfLocalizationOptions(const ros::NodeHandle& private_nh);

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
         unknown_landmark = 0, inflations = 0, outside_envelope = 0;
  };
  const Statistics& statistics() const { return stats_; }

 private:
  /// A landmark of the map as the filter uses it.
  struct MapTag {
    Eigen::Vector2d xy;
    double yaw = 0.0;
    belief::SensingLimits limits;  ///< for its tag size
  };
  struct Pending {
    double t;
    Eigen::Vector2d z;
    const MapTag* tag;
    std::string name;
  };
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onDetections(const mptp::TagDetectionArray::ConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void processPending();
  void apply(const Pending& p);
  void publish(const ros::Time& stamp);
  /// The state file of an earlier node of this launch (same /run_id), if any.
  void readState();
  void writeState();

  ros::NodeHandle nh_, private_nh_;
  EkfLocalizationOptions options_;
  world::World world_;
  std::map<std::string, MapTag> landmarks_by_name_;
  std::map<int, const MapTag*> landmarks_by_tag_;
  std::unique_ptr<OdometrySegmentEkf> filter_;
  std::optional<belief::Belief> initial_;  ///< waiting for the first odometry
  /// From the state file of a node that died: the belief at odometry pose
  /// `odom` and time `t`, waiting for the first odometry.
  struct Resume {
    belief::Belief belief;
    double t = 0.0;
    Eigen::Vector3d odom = Eigen::Vector3d::Zero();
  };
  std::optional<Resume> resume_;
  std::string state_path_, run_id_;
  ros::WallTime last_state_write_;
  std::vector<Pending> pending_;
  Statistics stats_;
  std::unique_ptr<belief::GatedRunWatch> gate_watch_;

  ros::Subscriber odom_sub_, detections_sub_, initial_pose_sub_;
  /// Until the first odometry: holds the simulator at now + sim_hold_ahead,
  /// so that a respawned node renews the hold its predecessor left (the
  /// simulator, waiting for it, would send no odometry).
  ros::WallTimer first_hold_timer_;
  ros::Publisher belief_pub_, hold_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_EKF_LOCALIZATION_H
