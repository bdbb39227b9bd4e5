#include "mptp/ros/ekf_localization.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mptp/belief/angles.h"
#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/belief/params.h"
#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

using belief::MotionModel;
using belief::wrapAngle;

// ---------------------------------------------------------------------------
// OdometrySegmentEkf
// ---------------------------------------------------------------------------

OdometrySegmentEkf::OdometrySegmentEkf(const belief::Ekf& ekf, const SegmentOptions& options)
    : ekf_(ekf), options_(options) {}

void OdometrySegmentEkf::reset(const belief::Belief& belief, double t, const Eigen::Vector3d& odom) {
  history_.clear();
  history_.push_back(Sample{t, odom, 0.0});
  latest_t_ = t;
  latest_odom_ = odom;
  have_odometry_ = true;
  startSegment(t, odom, belief);
  initialised_ = true;
}

void OdometrySegmentEkf::resetBelief(const belief::Belief& belief) {
  if (!have_odometry_) return;
  startSegment(latest_t_, latest_odom_, belief);
  initialised_ = true;
}

void OdometrySegmentEkf::startSegment(double t, const Eigen::Vector3d& odom,
                                      const belief::Belief& belief) {
  b0_ = belief;
  o0_ = odom;
  t0_ = t;
  path_length_ = 0.0;
  rotation_sum_ = 0.0;
  max_speed_ = 0.0;
  ++segments_;
}

belief::Belief OdometrySegmentEkf::predictTo(const Eigen::Vector3d& odom) const {
  const Eigen::Vector3d u = MotionModel::controlBetween(o0_, odom);
  if (max_speed_ > options_.turn_in_place_speed) return ekf_.predict(b0_, u);
  // A turn on the spot: noise and Jacobians of u = (dtheta, 0, 0), mean from
  // the odometry displacement (see the file comment).
  belief::Belief b = ekf_.predict(b0_, Eigen::Vector3d(wrapAngle(odom(2) - o0_(2)), 0.0, 0.0));
  b.mean = MotionModel::transition(b0_.mean, u);
  return b;
}

belief::Belief OdometrySegmentEkf::current() const { return predictTo(latest_odom_); }

void OdometrySegmentEkf::addOdometry(double t, const Eigen::Vector3d& odom, double v) {
  const double speed = std::abs(v);
  if (!have_odometry_) {
    history_.push_back(Sample{t, odom, speed});
    latest_t_ = t;
    latest_odom_ = odom;
    have_odometry_ = true;
    return;
  }
  const Eigen::Vector2d step = odom.head<2>() - latest_odom_.head<2>();
  const double step_rot = std::abs(wrapAngle(odom(2) - latest_odom_(2)));
  if (t < latest_t_ || step.norm() > options_.max_odom_jump) {
    // Odometry (or time) was reset: keep the belief, restart everything at the new sample.
    const belief::Belief kept = current();
    reset(kept, t, odom);
    return;
  }
  if (initialised_) {
    const Eigen::Vector3d u = MotionModel::controlBetween(o0_, odom);
    const double path = path_length_ + step.norm();
    const double rot = rotation_sum_ + step_rot;
    const bool cut =
        path - u(1) > options_.path_tolerance ||
        std::abs(rot - (std::abs(u(0)) + std::abs(u(2)))) > options_.rotation_tolerance ||
        (options_.max_segment_length > 0.0 && u(1) > options_.max_segment_length);
    if (cut && (path_length_ > 0.0 || rotation_sum_ > 0.0)) {
      // Close the segment at the previous sample; this step opens the next one.
      startSegment(latest_t_, latest_odom_, current());
      path_length_ = step.norm();
      rotation_sum_ = step_rot;
    } else {
      path_length_ = path;
      rotation_sum_ = rot;
    }
    max_speed_ = std::max(max_speed_, speed);
  }
  history_.push_back(Sample{t, odom, speed});
  latest_t_ = t;
  latest_odom_ = odom;
  trimHistory();
}

void OdometrySegmentEkf::trimHistory() {
  // Keep `history` seconds, but never the samples at or after the segment
  // start (path sums are recomputed from them) and at least two samples.
  const double keep_from =
      initialised_ ? std::min(latest_t_ - options_.history, t0_) : latest_t_ - options_.history;
  while (history_.size() > 2 && history_[1].t <= keep_from) history_.pop_front();
}

Eigen::Vector3d OdometrySegmentEkf::odometryAt(double t) const {
  if (history_.empty()) return latest_odom_;
  if (t <= history_.front().t) return history_.front().odom;
  for (size_t i = 1; i < history_.size(); ++i) {
    const Sample& b = history_[i];
    if (t > b.t) continue;
    const Sample& a = history_[i - 1];
    const double span = b.t - a.t;
    const double s = span > 0.0 ? (t - a.t) / span : 1.0;
    Eigen::Vector3d p = a.odom + s * (b.odom - a.odom);
    p(2) = wrapAngle(a.odom(2) + s * wrapAngle(b.odom(2) - a.odom(2)));
    return p;
  }
  return latest_odom_;
}

UpdateOutcome OdometrySegmentEkf::update(double t, const Eigen::Vector2d& z,
                                         const Eigen::Vector2d& landmark, double gate,
                                         double* mahalanobis2) {
  if (!initialised_ || t < t0_ || history_.empty() || t < history_.front().t)
    return UpdateOutcome::kStale;
  t = std::min(t, latest_t_);
  const Eigen::Vector3d odom_t = odometryAt(t);
  const belief::Belief prior = predictTo(odom_t);

  const belief::ObservationModel& obs = ekf_.observationModel();
  if (belief::ObservationModel::isDegenerate(prior.mean, landmark)) return UpdateOutcome::kFailed;
  const Eigen::Vector2d h = belief::ObservationModel::observe(prior.mean, landmark);
  Eigen::Vector2d nu = z - h;
  nu(1) = wrapAngle(nu(1));
  const Eigen::Matrix<double, 2, 3> H = belief::ObservationModel::jacobian(prior.mean, landmark);
  const Eigen::Matrix2d S = H * prior.cov * H.transpose() + obs.noiseCovariance(h(0));
  const double d2 = nu.dot(S.ldlt().solve(nu));
  if (mahalanobis2) *mahalanobis2 = d2;
  if (!std::isfinite(d2)) return UpdateOutcome::kFailed;
  if (gate > 0.0 && d2 > gate) return UpdateOutcome::kGated;

  auto posterior = ekf_.update(prior, z, landmark);
  if (!posterior) return UpdateOutcome::kFailed;

  // The measurement time starts a new segment; re-sum the odometry path after it.
  startSegment(t, odom_t, *posterior);
  Eigen::Vector3d last = odom_t;
  for (const Sample& s : history_) {
    if (s.t <= t) continue;
    path_length_ += (s.odom.head<2>() - last.head<2>()).norm();
    rotation_sum_ += std::abs(wrapAngle(s.odom(2) - last(2)));
    max_speed_ = std::max(max_speed_, s.speed);
    last = s.odom;
  }
  return UpdateOutcome::kAccepted;
}

// ---------------------------------------------------------------------------
// Conversions and options
// ---------------------------------------------------------------------------

geometry_msgs::PoseWithCovariance beliefToPoseWithCovariance(const belief::Belief& b) {
  geometry_msgs::PoseWithCovariance out;
  out.pose.position.x = b.mean(0);
  out.pose.position.y = b.mean(1);
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, b.mean(2));
  out.pose.orientation.x = q.x();
  out.pose.orientation.y = q.y();
  out.pose.orientation.z = q.z();
  out.pose.orientation.w = q.w();
  const int index[3] = {0, 1, 5};  // x, y, yaw in (x, y, z, roll, pitch, yaw)
  for (double& c : out.covariance) c = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.covariance[index[r] * 6 + index[c]] = b.cov(r, c);
  return out;
}

belief::Belief beliefFromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& msg) {
  belief::Belief b;
  b.mean = Eigen::Vector3d(msg.pose.position.x, msg.pose.position.y,
                           wrapAngle(tf2::getYaw(msg.pose.orientation)));
  const int index[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) b.cov(r, c) = msg.covariance[index[r] * 6 + index[c]];
  b.cov = belief::symmetrise(b.cov);
  return b;
}

EkfLocalizationOptions readEkfLocalizationOptions(const ros::NodeHandle& nh) {
  EkfLocalizationOptions o;
  readParam(nh, "world_file", o.world_file);
  readParam(nh, "belief_config", o.belief_config);
  readParam(nh, "map_frame", o.map_frame);
  readParam(nh, "odom_frame", o.odom_frame);
  readParam(nh, "base_frame", o.base_frame);
  readParam(nh, "use_world_start", o.use_world_start);
  readParam(nh, "mahalanobis_gate", o.mahalanobis_gate);
  readParam(nh, "motion_noise_scale", o.motion_noise_scale);
  readParam(nh, "observation_noise_scale", o.observation_noise_scale);
  readParam(nh, "detection_timeout", o.detection_timeout);
  readParam(nh, "publish_tf", o.publish_tf);
  readParam(nh, "transform_tolerance", o.transform_tolerance);
  readParam(nh, "segments/path_tolerance", o.segments.path_tolerance);
  readParam(nh, "segments/rotation_tolerance", o.segments.rotation_tolerance);
  readParam(nh, "segments/max_segment_length", o.segments.max_segment_length);
  readParam(nh, "segments/max_odom_jump", o.segments.max_odom_jump);
  readParam(nh, "segments/history", o.segments.history);
  readParam(nh, "segments/turn_in_place_speed", o.segments.turn_in_place_speed);
  return o;
}

// ---------------------------------------------------------------------------
// EkfLocalization
// ---------------------------------------------------------------------------

EkfLocalization::EkfLocalization(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), options_(readEkfLocalizationOptions(private_nh)) {}

EkfLocalization::~EkfLocalization() {
  ROS_INFO(
      "ekf_localization: %ld odometry messages, %ld detections: %ld accepted, %ld gated, %ld "
      "stale, %ld failed, %ld unknown landmark; %d segments",
      stats_.odometry, stats_.detections, stats_.accepted, stats_.gated, stats_.stale,
      stats_.failed, stats_.unknown_landmark, filter_ ? filter_->segmentCount() : 0);
}

Status EkfLocalization::start() {
  if (!(options_.motion_noise_scale > 0.0) || !(options_.observation_noise_scale > 0.0))
    return Status::inputError("motion_noise_scale and observation_noise_scale must be > 0");
  auto world = world::World::load(resolvePackagePath(options_.world_file));
  if (!world) return world.status();
  world_ = std::move(world).value();
  auto params = belief::loadBeliefParams(resolvePackagePath(options_.belief_config));
  if (!params) return params.status();

  belief::MotionNoise w = params->motion;
  w.alpha1 *= options_.motion_noise_scale;
  w.alpha2 *= options_.motion_noise_scale;
  w.alpha3 *= options_.motion_noise_scale;
  w.alpha4 *= options_.motion_noise_scale;
  belief::ObservationNoise q = params->observation;
  q.sigma_r0 *= options_.observation_noise_scale;
  q.k_r *= options_.observation_noise_scale;
  q.sigma_phi *= options_.observation_noise_scale;
  filter_ = std::make_unique<OdometrySegmentEkf>(
      belief::Ekf(belief::MotionModel(w), belief::ObservationModel(q)), options_.segments);

  for (const world::Landmark& lm : world_.landmarks()) {
    landmarks_by_name_[lm.id] = Eigen::Vector2d(lm.x, lm.y);
    landmarks_by_tag_.emplace(lm.tag_id, Eigen::Vector2d(lm.x, lm.y));
  }
  if (options_.use_world_start) {
    belief::Belief start;
    start.mean = world_.robot().start;
    start.cov = world_.robot().start_covariance;
    initial_ = start;
  }

  belief_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("belief", 20);
  if (options_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  odom_sub_ = nh_.subscribe("odom", 100, &EkfLocalization::onOdometry, this);
  detections_sub_ = nh_.subscribe("tag_detections", 20, &EkfLocalization::onDetections, this);
  initial_pose_sub_ = nh_.subscribe("initialpose", 2, &EkfLocalization::onInitialPose, this);
  ROS_INFO(
      "ekf_localization: world '%s', %zu landmarks; alphas x%.2f, Q sigmas x%.2f, gate %.2f; %s",
      world_.name().c_str(), landmarks_by_name_.size(), options_.motion_noise_scale,
      options_.observation_noise_scale, options_.mahalanobis_gate,
      options_.use_world_start ? "starting from the world's start belief"
                               : "waiting for initialpose");
  return Status::ok();
}

void EkfLocalization::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  ++stats_.odometry;
  const double t = msg->header.stamp.toSec();
  const Eigen::Vector3d odom(msg->pose.pose.position.x, msg->pose.pose.position.y,
                             wrapAngle(tf2::getYaw(msg->pose.pose.orientation)));
  if (!filter_->initialised() && initial_) {
    filter_->reset(*initial_, t, odom);
    initial_.reset();
  } else {
    filter_->addOdometry(t, odom, msg->twist.twist.linear.x);
  }
  processPending();
  if (filter_->initialised()) publish(msg->header.stamp);
}

void EkfLocalization::onDetections(const mptp::TagDetectionArray::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  for (const mptp::TagDetection& d : msg->detections) {
    ++stats_.detections;
    auto it = landmarks_by_name_.find(d.landmark);
    const Eigen::Vector2d* lm = nullptr;
    if (it != landmarks_by_name_.end()) {
      lm = &it->second;
    } else {
      auto jt = landmarks_by_tag_.find(d.tag_id);
      if (jt != landmarks_by_tag_.end()) lm = &jt->second;
    }
    if (!lm) {
      ++stats_.unknown_landmark;
      ROS_WARN_THROTTLE(5.0, "ekf_localization: tag %d ('%s') is no landmark of the world",
                        d.tag_id, d.landmark.c_str());
      continue;
    }
    pending_.push_back(Pending{t, Eigen::Vector2d(d.range, d.bearing), *lm, d.landmark});
  }
  processPending();
}

void EkfLocalization::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  const belief::Belief b = beliefFromPoseWithCovariance(msg->pose);
  if (!belief::isSymmetricPositiveDefinite(b.cov)) {
    ROS_WARN("ekf_localization: initialpose ignored: its (x, y, yaw) covariance is not positive definite");
    return;
  }
  pending_.clear();
  if (filter_->hasOdometry()) {
    filter_->resetBelief(b);
  } else {
    initial_ = b;
  }
  ROS_INFO("ekf_localization: belief reset to (%.3f, %.3f, %.3f)", b.mean(0), b.mean(1), b.mean(2));
  if (filter_->initialised()) publish(ros::Time(filter_->latestTime()));
}

void EkfLocalization::processPending() {
  if (!filter_->initialised() || pending_.empty()) return;
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Pending& a, const Pending& b) { return a.t < b.t; });
  std::vector<Pending> waiting;
  for (const Pending& p : pending_) {
    if (p.t <= filter_->latestTime()) {
      apply(p);
    } else if (p.t - filter_->latestTime() <= options_.detection_timeout) {
      waiting.push_back(p);  // the odometry of its time has not arrived yet
    } else {
      ++stats_.stale;
    }
  }
  pending_ = std::move(waiting);
}

void EkfLocalization::apply(const Pending& p) {
  double d2 = 0.0;
  switch (filter_->update(p.t, p.z, p.landmark, options_.mahalanobis_gate, &d2)) {
    case UpdateOutcome::kAccepted: ++stats_.accepted; break;
    case UpdateOutcome::kGated:
      ++stats_.gated;
      ROS_DEBUG("ekf_localization: t = %.2f: '%s' gated (d^2 = %.1f)", p.t, p.name.c_str(), d2);
      break;
    case UpdateOutcome::kStale: ++stats_.stale; break;
    case UpdateOutcome::kFailed: ++stats_.failed; break;
  }
}

void EkfLocalization::publish(const ros::Time& stamp) {
  const belief::Belief b = filter_->current();
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = options_.map_frame;
  msg.pose = beliefToPoseWithCovariance(b);
  belief_pub_.publish(msg);

  if (tf_) {
    // map->odom = (map->base_link estimate) * (odom->base_link)^-1 (REP-105).
    tf2::Transform map_base, odom_base;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, b.mean(2));
    map_base.setOrigin(tf2::Vector3(b.mean(0), b.mean(1), 0.0));
    map_base.setRotation(q);
    const Eigen::Vector3d& o = filter_->latestOdometry();
    q.setRPY(0.0, 0.0, o(2));
    odom_base.setOrigin(tf2::Vector3(o(0), o(1), 0.0));
    odom_base.setRotation(q);
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = stamp + ros::Duration(options_.transform_tolerance);
    tf.header.frame_id = options_.map_frame;
    tf.child_frame_id = options_.odom_frame;
    tf.transform = tf2::toMsg(map_base * odom_base.inverse());
    tf_->sendTransform(tf);
  }
}

}  // namespace ros_adapter
}  // namespace mptp
