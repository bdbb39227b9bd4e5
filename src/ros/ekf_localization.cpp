#include "mptp/ros/ekf_localization.h"

#include <cstdio>

#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/Time.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/belief/params.h"
#include "mptp/common/angles.h"
#include "mptp/common/atomic_file.h"
#include "mptp/common/random.h"
#include "mptp/common/yaml_file.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

using belief::MotionModel;
using mptp::wrapAngle;

// ---------------------------------------------------------------------------
// Conversions and options
// ---------------------------------------------------------------------------

EkfLocalizationOptions readEkfLocalizationOptions(const ros::NodeHandle& nh) {
  EkfLocalizationOptions o;
  readParam(nh, "world_file", o.world_file);
  readParam(nh, "belief_config", o.belief_config);
  readParam(nh, "map_frame", o.map_frame);
  readParam(nh, "odom_frame", o.odom_frame);
  readParam(nh, "base_frame", o.base_frame);
  readParam(nh, "use_world_start", o.use_world_start);
  readParam(nh, "start_draw_seed", o.start_draw_seed);
  readParam(nh, "mahalanobis_gate", o.mahalanobis_gate);
  readParam(nh, "inflate_after_gated", o.inflate_after_gated);
  readParam(nh, "max_inflation", o.max_inflation);
  readParam(nh, "motion_noise_scale", o.motion_noise_scale);
  readParam(nh, "observation_noise_scale", o.observation_noise_scale);
  readParam(nh, "detection_timeout", o.detection_timeout);
  readParam(nh, "envelope_only", o.envelope_only);
  readParam(nh, "publish_tf", o.publish_tf);
  readParam(nh, "transform_tolerance", o.transform_tolerance);
  readParam(nh, "sim_hold_ahead", o.sim_hold_ahead);
  readParam(nh, "state_file", o.state_file);
  readParam(nh, "state_period", o.state_period);
  readParam(nh, "segments/path_tolerance", o.segments.path_tolerance);
  readParam(nh, "segments/rotation_tolerance", o.segments.rotation_tolerance);
  readParam(nh, "segments/max_segment_length", o.segments.max_segment_length);
  readParam(nh, "segments/max_odom_jump", o.segments.max_odom_jump);
  readParam(nh, "segments/history", o.segments.history);
  readParam(nh, "segments/turn_in_place_speed", o.segments.turn_in_place_speed);
  readParam(nh, "segments/update_iterations", o.segments.update_iterations);
  readParam(nh, "segments/second_order", o.segments.second_order);
  readParam(nh, "segments/polar_update", o.segments.polar_update);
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
      "stale, %ld failed, %ld unknown landmark, %ld outside the sensing envelope; %ld covariance inflations; "
      "%d segments",
      stats_.odometry, stats_.detections, stats_.accepted, stats_.gated, stats_.stale, stats_.failed,
      stats_.unknown_landmark, stats_.outside_envelope, stats_.inflations,
      filter_ ? filter_->segmentCount() : 0);
}

Status EkfLocalization::start() {
  if (!(options_.motion_noise_scale > 0.0) || !(options_.observation_noise_scale > 0.0))
    return Status::inputError("motion_noise_scale and observation_noise_scale must be > 0");
  if (!(options_.max_inflation >= 1.0)) return Status::inputError("~max_inflation must be >= 1");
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
  q.k_r2 *= options_.observation_noise_scale;
  q.sigma_phi *= options_.observation_noise_scale;
  // The viewing-angle bias is in units of sigma_r: keep it the same in metres.
  for (double& v : q.range_bias_by_viewing) v /= options_.observation_noise_scale;
  filter_ = std::make_unique<OdometrySegmentEkf>(
      belief::Ekf(belief::MotionModel(w), belief::ObservationModel(q)), options_.segments);
  gate_watch_ = std::make_unique<belief::GatedRunWatch>(options_.inflate_after_gated, options_.max_inflation);

  for (const world::Landmark& lm : world_.landmarks()) {
    MapTag& tag = landmarks_by_name_[lm.id];
    tag.xy = Eigen::Vector2d(lm.x, lm.y);
    tag.yaw = lm.yaw;
    tag.limits = belief::limitsForTag(*params, lm.tag_size);
    landmarks_by_tag_.emplace(lm.tag_id, &tag);
  }
  if (options_.use_world_start) {
    belief::Belief start;
    start.mean = world_.robot().start;
    start.cov = world_.robot().start_covariance;
    if (options_.start_draw_seed > 0) {
      const Eigen::LLT<Eigen::Matrix3d> llt(start.cov);
      if (llt.info() != Eigen::Success)
        return Status::inputError("~start_draw_seed: the world's start covariance is not positive definite");
      mptp::Random rng(static_cast<std::uint64_t>(options_.start_draw_seed));
      const auto d = drawLastFirst<3>([&](std::size_t) { return rng.normal(); });
      const Eigen::Vector3d n(d[0], d[1], d[2]);
      start.mean += llt.matrixL() * n;
      start.mean(2) = wrapAngle(start.mean(2));
      ROS_INFO("ekf_localization: start mean drawn from the start belief (seed %d): (%.3f, %.3f, %.3f)",
               options_.start_draw_seed, start.mean(0), start.mean(1), start.mean(2));
    }
    initial_ = start;
  }

  readState();
  belief_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("belief", 20);
  if (options_.sim_hold_ahead > 0.0) {
    hold_pub_ = nh_.advertise<std_msgs::Time>("sim_hold", 10);
    first_hold_timer_ = nh_.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
      if (stats_.odometry > 0) {
        first_hold_timer_.stop();
        return;
      }
      if (ros::Time::now().isZero()) return;  // no /clock yet
      std_msgs::Time hold;
      hold.data = ros::Time::now() + ros::Duration(options_.sim_hold_ahead);
      hold_pub_.publish(hold);
    });
  }
  if (options_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  odom_sub_ = nh_.subscribe("odom", 100, &EkfLocalization::onOdometry, this);
  detections_sub_ = nh_.subscribe("tag_detections", 20, &EkfLocalization::onDetections, this);
  initial_pose_sub_ = nh_.subscribe("initialpose", 2, &EkfLocalization::onInitialPose, this);
  const std::string model = params->calibration.empty() ? "hand-set" : "calibrated (" + params->calibration + ")";
  char bias[96] = "not modelled";
  if (w.heading_bias_stddev > 0.0)
    std::snprintf(bias, sizeof(bias), "a state, prior sigma %.2e rad/s", w.heading_bias_stddev);
  ROS_INFO(
      "ekf_localization: world '%s', %zu landmarks; model %s; alphas x%.2f, Q sigmas x%.2f, gate %.2f; "
      "heading-rate bias %s; %s; %s",
      world_.name().c_str(), landmarks_by_name_.size(), model.c_str(), options_.motion_noise_scale,
      options_.observation_noise_scale, options_.mahalanobis_gate, bias,
      options_.envelope_only ? "detections inside the sensing envelope only" : "every detection",
      options_.use_world_start ? "starting from the world's start belief"
                               : "waiting for initialpose");
  return Status::ok();
}

void EkfLocalization::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  ++stats_.odometry;
  const double t = msg->header.stamp.toSec();
  const Eigen::Vector3d odom(msg->pose.pose.position.x, msg->pose.pose.position.y,
                             wrapAngle(tf2::getYaw(msg->pose.pose.orientation)));
  if (!filter_->initialised() && resume_) {
    // Where the node that died left off; the odometry since then (the robot
    // kept moving until its command timeout) is one more increment.
    if (t >= resume_->t) {
      filter_->reset(resume_->belief, resume_->t, resume_->odom);
      filter_->addOdometry(t, odom, msg->twist.twist.linear.x);
    } else {
      filter_->reset(resume_->belief, t, odom);  // the clock went back (a new simulation): no increment
    }
    const belief::Belief b = filter_->current();
    ROS_WARN("ekf_localization: resumed at (%.3f, %.3f, %.3f), trace %.4f, from %s", b.mean(0), b.mean(1), b.mean(2),
             b.cov.trace(), state_path_.c_str());
    resume_.reset();
    initial_.reset();
  } else if (!filter_->initialised() && initial_) {
    filter_->reset(*initial_, t, odom);
    initial_.reset();
  } else {
    filter_->addOdometry(t, odom, msg->twist.twist.linear.x);
  }
  processPending();
  if (filter_->initialised()) publish(msg->header.stamp);
  if (options_.sim_hold_ahead > 0.0) {
    std_msgs::Time hold;
    hold.data = msg->header.stamp + ros::Duration(options_.sim_hold_ahead);
    hold_pub_.publish(hold);
  }
}

void EkfLocalization::onDetections(const mptp::TagDetectionArray::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  for (const mptp::TagDetection& d : msg->detections) {
    ++stats_.detections;
    auto it = landmarks_by_name_.find(d.landmark);
    const MapTag* lm = nullptr;
    if (it != landmarks_by_name_.end()) {
      lm = &it->second;
    } else {
      auto jt = landmarks_by_tag_.find(d.tag_id);
      if (jt != landmarks_by_tag_.end()) lm = jt->second;
    }
    if (!lm) {
      ++stats_.unknown_landmark;
      ROS_WARN_THROTTLE(5.0, "ekf_localization: tag %d ('%s') is no landmark of the world",
                        d.tag_id, d.landmark.c_str());
      continue;
    }
    pending_.push_back(Pending{t, Eigen::Vector2d(d.range, d.bearing), lm, d.landmark});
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
  resume_.reset();  // an explicit initial pose wins over the state file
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
  if (options_.envelope_only) {
    // The measured range and bearing, the viewing angle from the estimate.
    const double psi = belief::viewingAngle(filter_->current().mean.head<2>(), p.tag->xy, p.tag->yaw);
    if (!p.tag->limits.canDetect(p.z(0), p.z(1), psi)) {
      ++stats_.outside_envelope;
      return;
    }
  }
  double d2 = 0.0;
  switch (filter_->update(p.t, p.z, p.tag->xy, p.tag->yaw, options_.mahalanobis_gate, &d2)) {
    case UpdateOutcome::kAccepted:
      ++stats_.accepted;
      gate_watch_->accepted();
      break;
    case UpdateOutcome::kGated:
      ++stats_.gated;
      ROS_INFO_THROTTLE(2.0, "ekf_localization: t = %.2f: detection of '%s' gated (d^2 = %.1f > %.2f)", p.t,
                        p.name.c_str(), d2, options_.mahalanobis_gate);
      if (const double k = gate_watch_->gated(d2); k > 1.0) {
        // The tags are unique: a run of rejected detections says the belief
        // is overconfident. Widen it so that the next ones correct it.
        belief::Belief b = filter_->current();
        b.cov *= k;
        filter_->resetBelief(b);
        ++stats_.inflations;
        ROS_WARN("ekf_localization: t = %.2f: %d detections in a row gated (last '%s', d^2 %.1f): the belief is "
                 "overconfident; covariance scaled by %.1f",
                 p.t, options_.inflate_after_gated, p.name.c_str(), d2, k);
      }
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
  if (!state_path_.empty() && (ros::WallTime::now() - last_state_write_).toSec() >= options_.state_period) writeState();
  if (filter_->headingBiasStddev() > 0.0)
    ROS_INFO_THROTTLE(30.0, "ekf_localization: heading-rate bias estimate %.2e +- %.1e rad/s",
                      filter_->headingBias(), filter_->headingBiasStddev());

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

void EkfLocalization::readState() {
  if (options_.state_file == "none") return;
  ros::param::get("/run_id", run_id_);
  if (options_.state_file.empty()) {
    std::string name = ros::this_node::getName();
    for (char& c : name)
      if (c == '/') c = '_';
    // One folder per launch (/run_id), as ROS keeps its logs: two graphs on
    // one machine (e.g. a rostest beside a bench) must not read or overwrite
    // each other's state.
    state_path_ = rosHome() + "/mptp_ekf/" + (run_id_.empty() ? std::string() : run_id_ + "/") + name + ".yaml";
  } else {
    state_path_ = resolvePackagePath(options_.state_file);
  }
  std::error_code ec;
  if (!std::filesystem::exists(state_path_, ec)) return;
  auto doc = loadYamlFile(state_path_, "EKF state");
  if (!doc) {
    ROS_WARN("ekf_localization: %s; starting afresh", doc.status().message().c_str());
    return;
  }
  try {
    const YAML::Node& n = *doc;
    if (run_id_.empty() || n["run_id"].as<std::string>() != run_id_) return;  // another launch's
    Resume r;
    r.t = n["t"].as<double>();
    const auto mean = n["mean"].as<std::vector<double>>();
    const auto cov = n["cov"].as<std::vector<double>>();
    const auto odom = n["odom"].as<std::vector<double>>();
    if (mean.size() != 3 || cov.size() != 9 || odom.size() != 3) throw YAML::Exception(YAML::Mark(), "wrong sizes");
    r.belief.mean = Eigen::Vector3d(mean[0], mean[1], mean[2]);
    for (int i = 0; i < 9; ++i) r.belief.cov(i / 3, i % 3) = cov[static_cast<size_t>(i)];
    r.odom = Eigen::Vector3d(odom[0], odom[1], odom[2]);
    if (!belief::isSymmetricPositiveDefinite(r.belief.cov) || !r.belief.mean.allFinite() || !r.odom.allFinite())
      throw YAML::Exception(YAML::Mark(), "not a belief");
    resume_ = r;
    ROS_WARN("ekf_localization: %s is this launch's (run %s): resuming from its belief (%.3f, %.3f, %.3f) at t = %.2f",
             state_path_.c_str(), run_id_.c_str(), r.belief.mean(0), r.belief.mean(1), r.belief.mean(2), r.t);
  } catch (const YAML::Exception& e) {
    ROS_WARN("ekf_localization: %s is malformed (%s); starting afresh", state_path_.c_str(), e.what());
  }
}

void EkfLocalization::writeState() {
  last_state_write_ = ros::WallTime::now();
  const belief::Belief b = filter_->current();
  const Eigen::Vector3d& o = filter_->latestOdometry();
  std::ostringstream os;
  os.precision(17);
  os << "# ekf_localization state (ros/ekf_localization.h state_file): a respawned node of run_id resumes here\n"
     << "run_id: \"" << run_id_ << "\"\n"
     << "t: " << filter_->latestTime() << "\n"
     << "mean: [" << b.mean(0) << ", " << b.mean(1) << ", " << b.mean(2) << "]\n"
     << "cov: [";
  for (int i = 0; i < 9; ++i) os << (i ? ", " : "") << b.cov(i / 3, i % 3);
  os << "]\nodom: [" << o(0) << ", " << o(1) << ", " << o(2) << "]\n";
  Status s = writeFileAtomically(state_path_, os.str(), "EKF state");
  if (!s) ROS_WARN_THROTTLE(60.0, "ekf_localization: %s", s.message().c_str());
}

}  // namespace ros_adapter
}  // namespace mptp
