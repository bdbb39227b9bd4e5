/**
 * @file sim_server.h
 * @brief SimServer, the ROS adapter of the simulator core (issue 7, item 1):
 *        steps a sim::BulletWorld at a configurable real-time factor, publishes
 *        /clock, wheel odometry, ground truth, TF odom->base_link, AprilTag
 *        detections (sim::AprilTagCamera with Bullet ray-test occlusion), a
 *        laser-like scan, collisions, door states and markers; listens to
 *        cmd_vel and offers ~set_pose and ~drop_detections for tests.
 *
 * All stamps are the simulator's own time (sim::BulletWorld::time()); the node
 * never reads ros::Time::now(), so it works with or without /use_sim_time.
 * Parameters: config/sim_node.yaml.
 */
#ifndef MPTP_ROS_SIM_SERVER_H
#define MPTP_ROS_SIM_SERVER_H

#include <geometry_msgs/Twist.h>
#include <mptp/SetPose.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Time.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mptp/common/random.h"
#include "mptp/common/status.h"
#include "mptp/sim/apriltag_camera.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/sim/sim_hold.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

/// @brief Parameters of the sim node (config/sim_node.yaml documents each).
struct SimServerOptions {
  std::string world_file = "config/worlds/office.yaml";
  std::string sim_config = "config/sim.yaml";
  std::string camera_config = "config/camera.yaml";
  /// Overrides sim.yaml's real_time_factor when set; <= 0 runs as fast as possible.
  std::optional<double> real_time_factor;
  /// Overrides sim.yaml's seed (gyro noise and bias) when set.
  std::optional<int> seed;
  /// Overrides sim.yaml's dynamic_obstacles when set.
  std::optional<bool> dynamic_obstacles;
  int camera_seed = 1;  ///< image noise seed of the camera [-]

  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string camera_frame = "camera_optical_frame";  ///< frame of camera/image

  double clock_rate = 100.0;   ///< /clock publications per sim second [Hz]; >= 1/time_step: every step
  double odom_rate = 50.0;     ///< odom, ground_truth and TF [Hz, sim time]
  double camera_rate = 5.0;    ///< tag_detections [Hz, sim time]; 0 = camera off
  double scan_rate = 10.0;     ///< scan [Hz, sim time]; 0 = off
  double marker_rate = 2.0;    ///< sim_markers [Hz, sim time]; 0 = off
  bool publish_tf = true;      ///< broadcast odom->base_link
  bool publish_image = false;  ///< also publish camera/image (mono8)

  int scan_rays = 181;          ///< [-]
  double scan_fov = 3.14159265358979;  ///< [rad], centred ahead
  double scan_range = 4.0;      ///< [m]
  double scan_height = 0.3;     ///< [m] above the floor
  /// Lockstep: the simulator does not step past the sim time that any node
  /// holding it (`sim_hold`, std_msgs/Time: "you may run until t"; t = 0
  /// releases) has allowed. The executor and the EKF hold it a little ahead
  /// of what they have processed, so their view of the robot does not depend
  /// on the machine's speed or load. false ignores the holds.
  bool lockstep = true;
  /// [s, wall time] a hold not renewed for this long is dropped (a node that
  /// died), with a warning.
  double lockstep_timeout = 120.0;
};

/// @brief Reads SimServerOptions from a private node handle (defaults kept for unset keys).
SimServerOptions readSimServerOptions(const ros::NodeHandle& private_nh);

/// @brief Number of physics steps between publications at `rate` [Hz] (>= 1;
///        0 for a non-positive rate, meaning "never").
int stepsPerPublication(double rate, double time_step);

/// @brief The sim node: owns the BulletWorld and the camera, steps them at the
///        real-time factor and publishes their outputs (see the file comment).
class SimServer {
 public:
  SimServer(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~SimServer();

  /// @brief Loads the world and the configs, builds the simulator and the
  ///        camera and advertises everything; the error says what and where.
  Status start();
  /// @brief The simulation loop: steps the world against the wall clock
  ///        (SimClock) and serves callbacks until ros::ok() is false.
  void spin();

  const sim::BulletWorld& world() const { return *sim_; }

 private:
  void stepOnce();
  void publishClock();
  void publishOdometry();
  void publishCamera();
  void publishScan();
  void publishContacts();
  void publishDoorsIfChanged(bool force);
  void publishMarkers();

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void onDropDetections(const std_msgs::Float64::ConstPtr& msg);
  bool onSetPose(mptp::SetPose::Request& req, mptp::SetPose::Response& res);
  void onHold(const ros::MessageEvent<std_msgs::Time const>& event);
  /// @brief True if every live hold allows sim time t (drops stale holds).
  bool holdsAllow(double t);

  ros::Time stamp() const;

  ros::NodeHandle nh_, private_nh_;
  SimServerOptions options_;
  world::World world_;
  sim::SimOptions sim_options_;
  std::unique_ptr<sim::BulletWorld> sim_;
  std::optional<sim::AprilTagCamera> camera_;
  std::unique_ptr<mptp::Random> camera_rng_;

  long step_count_ = 0;
  int clock_every_ = 1, odom_every_ = 0, camera_every_ = 0, scan_every_ = 0, marker_every_ = 0;
  double drop_detections_until_ = -1.0;  ///< sim time [s] until which detections are suppressed
  std::vector<sim::DoorStatus> last_doors_;

  ros::WallTime last_held_clock_;  ///< /clock told while held (spin)
  ros::Publisher clock_pub_, odom_pub_, truth_pub_, detections_pub_, image_pub_, scan_pub_,
      collision_pub_, doors_pub_, markers_pub_, joints_pub_;
  ros::Subscriber cmd_sub_, drop_sub_, hold_sub_;
  sim::SimHolds holds_;  ///< the lockstep holds (sim_hold), by the holding node
  ros::ServiceServer set_pose_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_SIM_SERVER_H
