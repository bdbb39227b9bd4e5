#include "mptp/ros/sim_server.h"

#include <geometry_msgs/TransformStamped.h>
#include <mptp/Collision.h>
#include <mptp/DoorStateArray.h>
#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mptp/ros/markers.h"
#include "mptp/ros/sensor_conversions.h"
#include "mptp/ros/params.h"
#include "mptp/sim/sim_clock.h"
#include "mptp/sim/sim_hold.h"

namespace mptp {
namespace ros_adapter {

namespace {

template <typename T>
void readOptional(const ros::NodeHandle& nh, const std::string& key, std::optional<T>& out) {
  T value;
  if (nh.getParam(key, value)) out = value;
}

}  // namespace

SimServerOptions readSimServerOptions(const ros::NodeHandle& nh) {
  SimServerOptions o;
  readParam(nh, "world_file", o.world_file);
  readParam(nh, "sim_config", o.sim_config);
  readParam(nh, "camera_config", o.camera_config);
  readOptional(nh, "real_time_factor", o.real_time_factor);
  readOptional(nh, "seed", o.seed);
  readOptional(nh, "dynamic_obstacles", o.dynamic_obstacles);
  readParam(nh, "camera_seed", o.camera_seed);
  readParam(nh, "map_frame", o.map_frame);
  readParam(nh, "odom_frame", o.odom_frame);
  readParam(nh, "base_frame", o.base_frame);
  readParam(nh, "camera_frame", o.camera_frame);
  readParam(nh, "clock_rate", o.clock_rate);
  readParam(nh, "odom_rate", o.odom_rate);
  readParam(nh, "camera_rate", o.camera_rate);
  readParam(nh, "scan_rate", o.scan_rate);
  readParam(nh, "marker_rate", o.marker_rate);
  readParam(nh, "publish_tf", o.publish_tf);
  readParam(nh, "publish_image", o.publish_image);
  readParam(nh, "scan_rays", o.scan_rays);
  readParam(nh, "scan_fov", o.scan_fov);
  readParam(nh, "scan_range", o.scan_range);
  readParam(nh, "scan_height", o.scan_height);
  readParam(nh, "lockstep", o.lockstep);
  readParam(nh, "lockstep_timeout", o.lockstep_timeout);
  return o;
}

int stepsPerPublication(double rate, double time_step) {
  if (!(rate > 0.0) || !(time_step > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate * time_step))));
}

SimServer::SimServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), options_(readSimServerOptions(private_nh)) {}

SimServer::~SimServer() = default;

Status SimServer::start() {
  auto world = world::World::load(resolvePackagePath(options_.world_file));
  if (!world) return world.status();
  world_ = std::move(world).value();

  auto sim_options = sim::loadSimOptions(resolvePackagePath(options_.sim_config));
  if (!sim_options) return sim_options.status();
  sim_options_ = *sim_options;
  if (options_.real_time_factor) sim_options_.real_time_factor = *options_.real_time_factor;
  if (options_.seed) sim_options_.seed = static_cast<std::uint64_t>(*options_.seed);
  if (options_.dynamic_obstacles) sim_options_.dynamic_obstacles = *options_.dynamic_obstacles;

  holds_ = sim::SimHolds(options_.lockstep_timeout);
  auto sim = sim::BulletWorld::create(world_, sim_options_);
  if (!sim) return sim.status();
  sim_ = std::move(sim).value();

  if (options_.camera_rate > 0.0) {
    auto camera_config = sim::loadCameraConfig(resolvePackagePath(options_.camera_config));
    if (!camera_config) return camera_config.status();
    auto camera = sim::AprilTagCamera::create(*camera_config);
    if (!camera) return camera.status();
    camera_.emplace(std::move(camera).value());
    camera_->setLineOfSightTest(sim_->lineOfSightTest(camera_config->tag_clearance));
    camera_rng_ = std::make_unique<mptp::Random>(static_cast<std::uint64_t>(options_.camera_seed));
  }

  const double dt = sim_options_.time_step;
  clock_every_ = std::max(1, stepsPerPublication(options_.clock_rate, dt));
  odom_every_ = stepsPerPublication(options_.odom_rate, dt);
  camera_every_ = camera_ ? stepsPerPublication(options_.camera_rate, dt) : 0;
  scan_every_ = stepsPerPublication(options_.scan_rate, dt);
  marker_every_ = stepsPerPublication(options_.marker_rate, dt);

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", 50);
  joints_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 50);
  detections_pub_ = nh_.advertise<mptp::TagDetectionArray>("tag_detections", 10);
  if (options_.publish_image) image_pub_ = nh_.advertise<sensor_msgs::Image>("camera/image", 2);
  if (scan_every_ > 0) scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  collision_pub_ = nh_.advertise<mptp::Collision>("collisions", 100);
  doors_pub_ = nh_.advertise<mptp::DoorStateArray>("door_states", 1, /*latch=*/true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("sim_markers", 2);
  if (options_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();

  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimServer::onCmdVel, this);
  drop_sub_ = private_nh_.subscribe("drop_detections", 10, &SimServer::onDropDetections, this);
  set_pose_srv_ = private_nh_.advertiseService("set_pose", &SimServer::onSetPose, this);
  if (options_.lockstep) hold_sub_ = nh_.subscribe("sim_hold", 100, &SimServer::onHold, this);

  publishDoorsIfChanged(/*force=*/true);
  ROS_INFO(
      "sim_node: world '%s', %d wall boxes, %zu doors, %zu other robots; dt %.3f s, real-time "
      "factor %.2f, gyro seed %llu; camera %s at %.1f Hz",
      world_.name().c_str(), sim_->wallBoxCount(), sim_->doorStates().size(),
      sim_->obstacleStates().size(), dt, sim_options_.real_time_factor,
      static_cast<unsigned long long>(sim_options_.seed), camera_ ? "on" : "off",
      options_.camera_rate);
  return Status::ok();
}

void SimServer::spin() {
  const double rtf = sim_options_.real_time_factor;
  // Free-running: small batches, so callbacks (cmd_vel) are served often.
  sim::SimClock clock(sim_options_.time_step, rtf, rtf > 0.0 ? 100 : 10);
  clock.start(ros::WallTime::now().toSec());
  while (ros::ok()) {
    ros::spinOnce();
    const int due = clock.stepsDue(ros::WallTime::now().toSec());
    bool held = false;
    for (int i = 0; i < due && ros::ok(); ++i) {
      if (!holdsAllow(sim_->time() + sim_options_.time_step)) {
        held = true;
        break;
      }
      stepOnce();
      if (i % 10 == 9) ros::spinOnce();
    }
    if (held) {
      // Wait for the holding nodes; the wall clock does not owe us the
      // steps we missed meanwhile. The time is still told: a node that has
      // just (re)started learns it from /clock and can renew its hold
      // (otherwise it would wait for a clock that waits for it).
      if ((ros::WallTime::now() - last_held_clock_).toSec() >= 0.05) {
        last_held_clock_ = ros::WallTime::now();
        publishClock();
      }
      ros::WallDuration(0.0005).sleep();
      clock.start(ros::WallTime::now().toSec());
      continue;
    }
    if (rtf > 0.0) {
      const double wait = clock.nextStepWallTime() - ros::WallTime::now().toSec();
      if (wait > 0.0) ros::WallDuration(std::min(wait, 0.005)).sleep();
    }
  }
}

ros::Time SimServer::stamp() const { return ros::Time(sim_->time()); }

void SimServer::stepOnce() {
  sim_->step(sim_options_.time_step);
  ++step_count_;
  publishContacts();
  publishDoorsIfChanged(/*force=*/false);
  if (odom_every_ > 0 && step_count_ % odom_every_ == 0) publishOdometry();
  if (camera_every_ > 0 && step_count_ % camera_every_ == 0) publishCamera();
  if (scan_every_ > 0 && step_count_ % scan_every_ == 0) publishScan();
  if (marker_every_ > 0 && step_count_ % marker_every_ == 0) publishMarkers();
  // Last: the data stamped with this time is out before the clock reaches it.
  if (step_count_ % clock_every_ == 0) publishClock();
}

void SimServer::publishClock() {
  rosgraph_msgs::Clock msg;
  msg.clock = stamp();
  clock_pub_.publish(msg);
}

void SimServer::publishOdometry() {
  const ros::Time t = stamp();
  const nav_msgs::Odometry msg =
      toOdometry(sim_->odometry(), sim_->velocity().v, sim_->velocity().w, t, options_.odom_frame, options_.base_frame);
  odom_pub_.publish(msg);
  truth_pub_.publish(
      toOdometry(sim_->groundTruth(), sim_->velocity().v, sim_->velocity().w, t, options_.map_frame, options_.base_frame));
  // The drive wheels (urdf/turtlebot.urdf's continuous joints), for
  // robot_state_publisher: angle [rad], rate [rad/s], motor torque [N m].
  sensor_msgs::JointState joints;
  joints.header.stamp = t;
  joints.name = {"wheel_left_joint", "wheel_right_joint"};
  const sim::WheelBase& wheels = sim_->wheels();
  joints.position = {wheels.left().angle, wheels.right().angle};
  joints.velocity = {wheels.left().rate, wheels.right().rate};
  joints.effort = {wheels.left().torque, wheels.right().torque};
  joints_pub_.publish(joints);
  if (tf_) {
    geometry_msgs::TransformStamped tf;
    tf.header = msg.header;
    tf.child_frame_id = options_.base_frame;
    tf.transform.translation.x = msg.pose.pose.position.x;
    tf.transform.translation.y = msg.pose.pose.position.y;
    tf.transform.rotation = msg.pose.pose.orientation;
    tf_->sendTransform(tf);
  }
}

void SimServer::publishCamera() {
  const bool want_image = options_.publish_image && image_pub_.getNumSubscribers() > 0;
  cv::Mat image;
  const std::vector<sim::Detection> detections =
      camera_->capture(sim_->groundTruth(), world_, *camera_rng_, want_image ? &image : nullptr,
                       sim_->velocity().w);
  mptp::TagDetectionArray msg;
  msg.header.stamp = stamp();
  msg.header.frame_id = options_.base_frame;
  if (sim_->time() >= drop_detections_until_)
    for (const sim::Detection& d : detections) msg.detections.push_back(toMessage(d));
  detections_pub_.publish(msg);
  if (want_image && !image.empty()) {
    std_msgs::Header header = msg.header;
    header.frame_id = options_.camera_frame;
    image_pub_.publish(toImage(image, header));
  }
}

void SimServer::publishScan() {
  const int rays = std::max(1, options_.scan_rays);
  const double fov = options_.scan_fov;
  sensor_msgs::LaserScan scan;
  scan.header.stamp = stamp();
  scan.header.frame_id = options_.base_frame;
  scan.angle_min = static_cast<float>(rays == 1 ? 0.0 : -0.5 * fov);
  scan.angle_max = static_cast<float>(rays == 1 ? 0.0 : 0.5 * fov);
  scan.angle_increment = static_cast<float>(rays == 1 ? 0.0 : fov / (rays - 1));
  scan.time_increment = 0.0f;
  scan.scan_time = static_cast<float>(scan_every_ * sim_options_.time_step);
  scan.range_min = 0.0f;
  scan.range_max = static_cast<float>(options_.scan_range);
  scan.ranges = sim::scanRanges(sim_->scan(rays, fov, options_.scan_range, options_.scan_height), rays, fov);
  scan_pub_.publish(scan);
}

void SimServer::publishContacts() {
  for (const sim::ContactEvent& c : sim_->takeContacts()) collision_pub_.publish(toMessage(c, options_.map_frame));
}

void SimServer::publishDoorsIfChanged(bool force) {
  std::vector<sim::DoorStatus> doors = sim_->doorStates();
  bool changed = force || doors.size() != last_doors_.size();
  for (size_t i = 0; !changed && i < doors.size(); ++i)
    changed = doors[i].open != last_doors_[i].open || doors[i].override_mode != last_doors_[i].override_mode;
  if (!changed) return;
  doors_pub_.publish(toMessage(doors, stamp(), options_.map_frame));
  if (!force) {
    for (size_t i = 0; i < doors.size(); ++i)
      if (i >= last_doors_.size() || doors[i].open != last_doors_[i].open)
        ROS_INFO("sim_node: t = %.2f s: door '%s' %s", sim_->time(), doors[i].name.c_str(),
                 doors[i].open ? "opened" : "closed");
  }
  last_doors_ = std::move(doors);
}

void SimServer::publishMarkers() {
  markers_pub_.publish(simMarkers(world_, sim_->doorStates(), sim_->obstacleStates(), sim_->groundTruth(), stamp(),
                                  options_.map_frame, sim_options_.wall_height, sim_options_.obstacle_height));
}

void SimServer::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  sim_->setCommand(sim::Twist{msg->linear.x, msg->angular.z});
}

void SimServer::onDropDetections(const std_msgs::Float64::ConstPtr& msg) {
  drop_detections_until_ = sim_->time() + std::max(0.0, msg->data);
  ROS_INFO("sim_node: t = %.2f s: dropping tag detections until t = %.2f s", sim_->time(),
           drop_detections_until_);
}

void SimServer::onHold(const ros::MessageEvent<std_msgs::Time const>& event) {
  const std::string who = event.getPublisherName();
  if (holds_.hold(who, event.getMessage()->data.toSec(), ros::WallTime::now().toSec()))
    ROS_INFO("sim_node: %s holds the simulation (lockstep) from t = %.2f s", who.c_str(), sim_->time());
}

bool SimServer::holdsAllow(double t) {
  std::vector<std::string> dropped;
  const bool allowed = holds_.allows(t, ros::WallTime::now().toSec(), &dropped);
  for (const auto& who : dropped)
    ROS_WARN("sim_node: %s has not renewed its hold for %.0f s (wall time); running without it", who.c_str(),
             holds_.timeout());
  return allowed;
}

bool SimServer::onSetPose(mptp::SetPose::Request& req, mptp::SetPose::Response& res) {
  const Eigen::Vector3d pose(req.pose.position.x, req.pose.position.y,
                             tf2::getYaw(req.pose.orientation));
  const Status status = sim_->setRobotPose(pose);
  res.success = status.isOk();
  res.message = status.isOk() ? "" : status.toString();
  if (status) {
    ROS_INFO("sim_node: t = %.2f s: robot teleported to (%.3f, %.3f, %.3f); odometry restarted",
             sim_->time(), pose.x(), pose.y(), pose.z());
  } else {
    ROS_WARN("sim_node: set_pose failed: %s", res.message.c_str());
  }
  return true;
}

}  // namespace ros_adapter
}  // namespace mptp
