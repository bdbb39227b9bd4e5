/**
 * @file calibration_driver_server.h
 * @brief CalibrationDriverServer: drives a robot through the calibration
 *        routine (execution::CalibrationDriver) on ROS, steering on a true
 *        pose topic (`ground_truth`, nav_msgs/Odometry: the simulator's, or a
 *        motion-capture system's) and publishing `cmd_vel`; then, on the
 *        simulator, places the robot at observation stops through the
 *        simulator's set_pose service. launch/calibrate.launch records the
 *        run in a rosbag for mptp_calibrate --bag.
 *
 * Parameters (config/calibration_driver.yaml): world_file; the routine's
 * segments, min_length, max_length, on_spot_fraction, linear_speed,
 * angular_speed, settle_time, clearance, phase_timeout, seed, area; the
 * stops (stops, stop_dwell, stop_min_range, stop_max_range,
 * stop_max_viewing_angle, stop_max_bearing, set_pose_service); start_delay
 * and shutdown_when_done.
 */
#ifndef MPTP_ROS_CALIBRATION_DRIVER_SERVER_H
#define MPTP_ROS_CALIBRATION_DRIVER_SERVER_H

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <memory>
#include <optional>
#include <string>

#include "mptp/common/random.h"
#include "mptp/common/status.h"
#include "mptp/execution/calibration_driver.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

class CalibrationDriverServer {
 public:
  CalibrationDriverServer(ros::NodeHandle nh, ros::NodeHandle private_nh);
  /// @brief Reads the parameters, loads the world, starts listening; the
  ///        error says which parameter or file is wrong.
  Status start();
  bool finished() const { return phase_ == Phase::kDone; }
  /// @brief Whether the routine stopped on an error (the node then exits 1).
  bool failed() const { return failed_; }

 private:
  enum class Phase { kRoutine, kStops, kDone };
  void onTruth(const nav_msgs::Odometry::ConstPtr& msg);
  void publish(double v, double w);
  void finish(const std::string& why);

  ros::NodeHandle nh_, private_nh_;
  ros::Subscriber truth_sub_;
  ros::Publisher cmd_pub_;
  ros::ServiceClient set_pose_;
  world::World world_;
  std::optional<execution::CalibrationDriver> driver_;
  execution::ObservationStopOptions stop_options_;
  std::unique_ptr<mptp::Random> stop_rng_;
  Phase phase_ = Phase::kRoutine;
  int stops_done_ = 0;
  int stop_failures_ = 0;
  double stop_dwell_ = 0.4;  ///< [s] per stop: settle and frames
  double next_stop_time_ = -1.0;
  bool shutdown_when_done_ = true;
  bool failed_ = false;
  double start_delay_ = 2.0;  ///< [s] of truth before the routine starts (recorders subscribe)
  double first_truth_ = -1.0;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_CALIBRATION_DRIVER_SERVER_H
