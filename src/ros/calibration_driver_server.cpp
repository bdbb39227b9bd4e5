#include "mptp/ros/calibration_driver_server.h"

#include <geometry_msgs/Twist.h>
#include <mptp/SetPose.h>
#include <tf2/utils.h>

#include <vector>

#include "mptp/ros/params.h"
#include "mptp/ros/sensor_conversions.h"

namespace mptp {
namespace ros_adapter {

CalibrationDriverServer::CalibrationDriverServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(std::move(nh)), private_nh_(std::move(private_nh)) {}

Status CalibrationDriverServer::start() {
  const ros::NodeHandle& p = private_nh_;
  std::string world_file = "config/worlds/office.yaml";
  readParam(p, "world_file", world_file);
  auto world = world::World::load(resolvePackagePath(world_file));
  if (!world) return world.status();
  world_ = std::move(world).value();

  execution::CalibrationRoutineOptions o;
  int seed = static_cast<int>(o.seed);
  readParam(p, "segments", o.segments);
  readParam(p, "min_length", o.min_length);
  readParam(p, "max_length", o.max_length);
  readParam(p, "on_spot_fraction", o.on_spot_fraction);
  readParam(p, "linear_speed", o.linear_speed);
  readParam(p, "angular_speed", o.angular_speed);
  readParam(p, "settle_time", o.settle_time);
  readParam(p, "clearance", o.clearance);
  readParam(p, "phase_timeout", o.phase_timeout);
  readParam(p, "seed", seed);
  if (seed < 0) return Status::inputError("~seed must be >= 0, found " + std::to_string(seed));
  o.seed = static_cast<std::uint64_t>(seed);
  std::vector<double> area;
  readParam(p, "area", area);
  if (!area.empty()) {
    if (area.size() != 4) return Status::inputError("~area needs [x0, y0, x1, y1], found " +
                                                    std::to_string(area.size()) + " values");
    o.area << area[0], area[1], area[2], area[3];
  }
  auto driver = execution::CalibrationDriver::create(world_, o);
  if (!driver) return driver.status();
  driver_.emplace(std::move(driver).value());

  readParam(p, "stops", stop_options_.stops);
  readParam(p, "stop_dwell", stop_dwell_);
  readParam(p, "stop_min_range", stop_options_.min_range);
  readParam(p, "stop_max_range", stop_options_.max_range);
  readParam(p, "stop_max_viewing_angle", stop_options_.max_viewing_angle);
  readParam(p, "stop_max_bearing", stop_options_.max_bearing);
  stop_options_.clearance = o.clearance;
  if (stop_options_.stops < 0 || !(stop_dwell_ > 0.0) || !(stop_options_.max_range > stop_options_.min_range) ||
      !(stop_options_.min_range > 0.0))
    return Status::inputError("~stops must be >= 0, ~stop_dwell > 0 and 0 < ~stop_min_range < ~stop_max_range");
  stop_rng_ = std::make_unique<mptp::Random>(o.seed * 104729 + 3);
  std::string set_pose_service = "sim/set_pose";
  readParam(p, "set_pose_service", set_pose_service);
  readParam(p, "shutdown_when_done", shutdown_when_done_);
  readParam(p, "start_delay", start_delay_);
  if (stop_options_.stops > 0) set_pose_ = nh_.serviceClient<mptp::SetPose>(set_pose_service);

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  truth_sub_ = nh_.subscribe("ground_truth", 50, &CalibrationDriverServer::onTruth, this);
  ROS_INFO("calibration_driver: world '%s', %d segments of %.2f-%.2f m (seed %d), then %d observation stops",
           world_.name().c_str(), o.segments, o.min_length, o.max_length, seed, stop_options_.stops);
  return Status::ok();
}

void CalibrationDriverServer::publish(double v, double w) {
  geometry_msgs::Twist cmd;
  cmd.linear.x = v;
  cmd.angular.z = w;
  cmd_pub_.publish(cmd);
}

void CalibrationDriverServer::finish(const std::string& why) {
  publish(0.0, 0.0);
  phase_ = Phase::kDone;
  ROS_INFO("calibration_driver: %s", why.c_str());
  if (shutdown_when_done_) ros::shutdown();
}

void CalibrationDriverServer::onTruth(const nav_msgs::Odometry::ConstPtr& msg) {
  if (phase_ == Phase::kDone) return;
  const Eigen::Vector3d pose(msg->pose.pose.position.x, msg->pose.pose.position.y,
                             tf2::getYaw(msg->pose.pose.orientation));
  const double now = msg->header.stamp.toSec();
  if (first_truth_ < 0.0) first_truth_ = now;
  if (now - first_truth_ < start_delay_) {  // let the recorder subscribe first
    publish(0.0, 0.0);
    return;
  }
  if (phase_ == Phase::kRoutine) {
    const execution::CalibrationStep step = driver_->update(pose, now, msg->twist.twist.angular.z);
    if (step.segment_ends && driver_->segmentsDone() % 10 == 0)
      ROS_INFO("calibration_driver: %d of %d segments", driver_->segmentsDone(), driver_->options().segments);
    if (!step.status) {
      // Keep what was recorded: the stops can still run.
      ROS_ERROR("calibration_driver: %s; the recording is partial", step.status.message().c_str());
      failed_ = true;
    }
    if (!step.finished && step.status) {
      publish(step.command(0), step.command(1));
      return;
    }
    publish(0.0, 0.0);
    if (stop_options_.stops == 0) return finish(failed_ ? "routine stopped early, no stops" : "routine done, no stops");
    phase_ = Phase::kStops;
    next_stop_time_ = now;
  }
  // Stops: one every stop_dwell seconds of (sim) time.
  if (now < next_stop_time_) return;
  if (stops_done_ >= stop_options_.stops)
    return finish("done: " + std::to_string(driver_->segmentsDone()) + " segments, " + std::to_string(stops_done_) +
                  " observation stops (" + std::to_string(stop_failures_) + " not placed)");
  ++stops_done_;
  next_stop_time_ = now + stop_dwell_;
  auto stop = execution::drawObservationStop(world_, stop_options_, *stop_rng_);
  if (!stop) {
    ++stop_failures_;
    return;
  }
  mptp::SetPose srv;
  srv.request.pose.position.x = (*stop)(0);
  srv.request.pose.position.y = (*stop)(1);
  srv.request.pose.orientation = yawToQuaternion((*stop)(2));
  if (!set_pose_.call(srv)) {
    ++stop_failures_;
    ROS_WARN_THROTTLE(5.0, "calibration_driver: the call to %s failed (is the simulator running?)",
                      set_pose_.getService().c_str());
  } else if (!srv.response.success) {
    ++stop_failures_;
    ROS_WARN_THROTTLE(5.0, "calibration_driver: %s refused the stop: %s", set_pose_.getService().c_str(),
                      srv.response.message.c_str());
  }
}

}  // namespace ros_adapter
}  // namespace mptp
