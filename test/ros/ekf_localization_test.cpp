// rostest: ekf_localization_node against sim_node's ground truth. The robot
// drives a closed loop from the office start past the notice board and the
// lounge (open-loop twist commands). Along the run the belief must be
// consistent with the truth: the position error stays inside the 3-sigma
// ellipse of the belief's own covariance, and the normalised estimation error
// squared (NEES, 3 dof), averaged over the run, lies inside the two-sided 95%
// chi^2(3) interval. Tag detections must be used (the covariance shrinks when
// a tag is in view) and the map->odom TF must be published.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <tf2/utils.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"
#include "mptp/ros/ekf_localization.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

namespace {

std::string g_world_file;
std::string g_sim_config;
std::string g_csv;  // optional: write the samples here (t, truth, mean, covariance diagonal, NEES)

struct Sample {
  double t;
  Eigen::Vector3d truth;
  mptp::belief::Belief belief;
  bool tags_in_view;
};

struct Recorder {
  ros::NodeHandle nh;
  ros::Subscriber clock_sub, truth_sub, belief_sub, det_sub;
  ros::Publisher cmd_pub;
  ros::Time clock;
  std::map<ros::Time, Eigen::Vector3d> truth;  // by stamp
  std::map<ros::Time, mptp::belief::Belief> beliefs;
  ros::Time last_detection;
  long detection_frames = 0, detections = 0;

  Recorder() {
    clock_sub = nh.subscribe<rosgraph_msgs::Clock>(
        "/clock", 10, [this](const rosgraph_msgs::Clock::ConstPtr& m) { clock = m->clock; });
    truth_sub = nh.subscribe<nav_msgs::Odometry>(
        "/ground_truth", 200, [this](const nav_msgs::Odometry::ConstPtr& m) {
          truth[m->header.stamp] = Eigen::Vector3d(m->pose.pose.position.x, m->pose.pose.position.y,
                                                   tf2::getYaw(m->pose.pose.orientation));
        });
    belief_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "/belief", 200, [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          const mptp::belief::Belief b = mptp::ros_adapter::beliefFromPoseWithCovariance(m->pose);
          beliefs[m->header.stamp] = b;
          EXPECT_EQ(m->header.frame_id, "map");
        });
    det_sub = nh.subscribe<mptp::TagDetectionArray>(
        "/tag_detections", 20, [this](const mptp::TagDetectionArray::ConstPtr& m) {
          ++detection_frames;
          if (!m->detections.empty()) {
            last_detection = m->header.stamp;
            detections += static_cast<long>(m->detections.size());
          }
        });
    cmd_pub = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
  }

  bool waitFor(const std::function<bool()>& pred, double wall_timeout) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (pred()) return true;
      ros::WallDuration(0.002).sleep();
    }
    return pred();
  }

  bool drive(double v, double w, double seconds) {
    ros::spinOnce();
    const ros::Time end = clock + ros::Duration(seconds);
    geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    cmd.angular.z = w;
    return waitFor([&] {
      cmd_pub.publish(cmd);
      return clock >= end;
    }, 60.0);
  }

  /// Beliefs paired with the ground truth of the same stamp.
  std::vector<Sample> pairs() const {
    std::vector<Sample> out;
    for (const auto& [stamp, b] : beliefs) {
      auto it = truth.find(stamp);
      if (it == truth.end()) continue;
      out.push_back(Sample{stamp.toSec(), it->second, b, false});
    }
    return out;
  }
};

}  // namespace

TEST(EkfLocalization, BeliefStaysConsistentWithGroundTruthAroundALoop) {
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk()) << world.status().toString();
  Recorder rec;
  ASSERT_TRUE(rec.waitFor([&] { return !rec.clock.isZero() && !rec.beliefs.empty(); }, 30.0))
      << "no clock or belief";
  // The filter starts from the world's start belief.
  {
    const mptp::belief::Belief& b0 = rec.beliefs.begin()->second;
    EXPECT_TRUE(b0.mean.isApprox(world->robot().start, 1e-3)) << b0.mean.transpose();
    EXPECT_TRUE(b0.cov.isApprox(world->robot().start_covariance, 1e-3));
  }
  const double t_start = rec.clock.toSec();

  // The loop (commands; the actual path differs slightly: acceleration limits).
  // Start (2, 12.5) facing east; the notice board (7.92, 12.5) faces west.
  const double v = 0.3, w = 0.5, quarter = 0.5 * mptp::kPi / w;
  struct Leg { double v, w, seconds; };
  const std::vector<Leg> legs = {
      {v, 0.0, 11.0},      // east towards the notice board (in view from x ~ 4.4)
      {0.0, -w, quarter},  // right: south
      {v, 0.0, 8.0},       // south to y ~ 10
      {0.0, -w, quarter},  // right: west
      {v, 0.0, 8.0},       // west to x ~ 3
      {0.0, w, quarter},   // left: south, facing the lounge (3, 7.3), which faces north
      {0.0, 0.0, 3.0},     // look at it
      {0.0, w, 2 * quarter},  // half turn: north
      {v, 0.0, 7.0},       // north, back towards the start
      {0.0, -w, quarter},  // right: east
      {v, 0.0, 5.0},       // east: the notice board again
      {0.0, 0.0, 2.0},
  };
  for (const Leg& leg : legs) ASSERT_TRUE(rec.drive(leg.v, leg.w, leg.seconds));
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  EXPECT_TRUE(rec.waitFor([&] { return buffer.canTransform("map", "odom", ros::Time(0)); }, 10.0))
      << "no map -> odom TF";

  std::vector<Sample> samples = rec.pairs();
  ASSERT_GT(samples.size(), 500u) << "too few belief/ground-truth pairs";
  EXPECT_GT(rec.detections, 20) << "the route must see tags";

  // Statistics over the run.
  double nees_sum = 0.0, max_err = 0.0, err_sum = 0.0, max_sigma_ratio = 0.0;
  int inside_3sigma = 0, nees_inside = 0, n = 0;
  double trace_max = 0.0;
  const mptp::belief::ChiSquareBounds chi3 = mptp::belief::chiSquare95(3);
  for (const Sample& s : samples) {
    if (s.t < t_start) continue;
    auto nees = mptp::belief::nees(s.truth, s.belief);
    ASSERT_TRUE(nees.isOk()) << "covariance not positive definite at t = " << s.t;
    ++n;
    nees_sum += *nees;
    if (*nees <= chi3.upper) ++nees_inside;
    const Eigen::Vector2d e = s.truth.head<2>() - s.belief.mean.head<2>();
    const Eigen::Matrix2d pxy = s.belief.cov.topLeftCorner<2, 2>();
    // 3-sigma in position: e^T Pxy^-1 e <= 11.83 (chi^2(2), 99.73%).
    const double d2 = e.dot(pxy.ldlt().solve(e));
    if (d2 <= 11.83) ++inside_3sigma;
    const double sigma_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(pxy)
                                           .eigenvalues()
                                           .maxCoeff());
    max_sigma_ratio = std::max(max_sigma_ratio, e.norm() / sigma_max);
    max_err = std::max(max_err, e.norm());
    err_sum += e.norm();
    trace_max = std::max(trace_max, s.belief.cov.trace());
  }
  ASSERT_GT(n, 500);
  if (!g_csv.empty()) {
    if (FILE* f = std::fopen(g_csv.c_str(), "w")) {
      std::fprintf(f, "t,x,y,theta,mx,my,mtheta,sxx,syy,stt,sxy,sxt,syt,nees\n");
      for (const Sample& s : samples) {
        auto e = mptp::belief::nees(s.truth, s.belief);
        const Eigen::Matrix3d& c = s.belief.cov;
        std::fprintf(f, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4f\n", s.t,
                     s.truth.x(), s.truth.y(), s.truth.z(), s.belief.mean.x(), s.belief.mean.y(),
                     s.belief.mean.z(), c(0, 0), c(1, 1), c(2, 2), c(0, 1), c(0, 2), c(1, 2),
                     e.isOk() ? *e : -1.0);
      }
      std::fclose(f);
    }
  }
  const double nees_avg = nees_sum / n;
  const mptp::belief::ChiSquareBounds naive = mptp::belief::averageNees95(3, n);
  std::printf(
      "ekf_localization: %d samples over %.1f s sim; %ld detections in %ld frames\n"
      "  position error: mean %.3f m, max %.3f m; max |e| / sigma_max = %.2f\n"
      "  inside 3-sigma position ellipse: %.1f %%\n"
      "  NEES: average %.3f (chi2(3) 95%%: [%.4f, %.4f]; independent-sample bound for n = %d: "
      "[%.3f, %.3f], not applicable: samples are correlated); %.1f %% of samples <= %.3f\n"
      "  max tr(Sigma) %.4f\n",
      n, samples.back().t - t_start, rec.detections, rec.detection_frames, err_sum / n, max_err,
      max_sigma_ratio, 100.0 * inside_3sigma / n, nees_avg, chi3.lower, chi3.upper, n, naive.lower,
      naive.upper, 100.0 * nees_inside / n, chi3.upper, trace_max);

  // A consistent filter leaves the 3-sigma ellipse in 0.27 % of the samples;
  // allow 5 % (samples along one run are strongly correlated).
  EXPECT_GE(static_cast<double>(inside_3sigma) / n, 0.95);
  EXPECT_GE(nees_avg, chi3.lower);
  EXPECT_LE(nees_avg, chi3.upper);
  // Localised, not lost: the landmarks keep the error small.
  EXPECT_LT(max_err, 0.5);
}

namespace {
/// The newest belief published after `after` (sim time).
bool latestBeliefAfter(Recorder& rec, const ros::Time& after, mptp::belief::Belief* out) {
  const bool ok = rec.waitFor(
      [&] { return !rec.beliefs.empty() && rec.beliefs.rbegin()->first > after; }, 20.0);
  if (ok) *out = rec.beliefs.rbegin()->second;
  return ok;
}

/// [rad] How far the odometry heading of a robot standing still may drift in
/// `seconds`: its gyro's bias (4 sigma of sim.yaml's residual bias) and the
/// base's heading unit. Its position does not move: the wheels stand.
double stillHeadingDrift(double seconds) {
  auto sim = mptp::sim::loadSimOptions(g_sim_config);
  EXPECT_TRUE(sim.isOk()) << sim.status().toString();
  if (!sim.isOk()) return 0.0;
  return 4.0 * sim->encoders.gyro_bias_stddev * seconds + 4.0 * sim->encoders.heading_resolution + 1e-6;
}
}  // namespace

// Runs after the loop: the robot stands still. With the sim's detections
// suppressed (~drop_detections) the belief is constant; an injected outlier is
// rejected by the Mahalanobis gate, a measurement that agrees with the belief
// is fused (the covariance shrinks).
TEST(EkfLocalization, GatesOutliersAndFusesPlausibleDetections) {
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk());
  const mptp::world::Landmark* board = world->findLandmark("notice_board");
  ASSERT_NE(board, nullptr);
  Recorder rec;
  ros::NodeHandle nh;
  ros::Publisher drop = nh.advertise<std_msgs::Float64>("/sim/drop_detections", 1, true);
  ros::Publisher inject = nh.advertise<mptp::TagDetectionArray>("/tag_detections", 10);
  ASSERT_TRUE(rec.waitFor([&] {
    return !rec.clock.isZero() && drop.getNumSubscribers() > 0 && inject.getNumSubscribers() > 0;
  }, 20.0));
  std_msgs::Float64 window;
  window.data = 30.0;
  drop.publish(window);
  ASSERT_TRUE(rec.drive(0.0, 0.0, 1.0));  // let pending real detections pass

  mptp::belief::Belief before;
  ASSERT_TRUE(latestBeliefAfter(rec, rec.clock, &before));
  const Eigen::Vector2d lm(board->x, board->y);
  const Eigen::Vector2d h = mptp::belief::ObservationModel::observe(before.mean, lm);

  auto send = [&](double range, double bearing) {
    mptp::TagDetectionArray msg;
    msg.header.stamp = rec.clock;
    msg.header.frame_id = "base_link";
    mptp::TagDetection d;
    d.tag_id = board->tag_id;
    d.landmark = board->id;
    d.range = range;
    d.bearing = bearing;
    msg.detections.push_back(d);
    inject.publish(msg);
  };
  // An outlier: 3 m too far.
  send(h(0) + 3.0, h(1));
  ASSERT_TRUE(rec.drive(0.0, 0.0, 1.0));
  mptp::belief::Belief after_outlier;
  ASSERT_TRUE(latestBeliefAfter(rec, rec.clock, &after_outlier));
  // Rejected: only the odometry moved it (its gyro heading, the robot standing).
  // (no encoder tick: one moves it 85 um; an outlier fused, centimetres)
  EXPECT_LT((after_outlier.mean - before.mean).head<2>().norm(), 1e-6);
  EXPECT_NEAR(mptp::wrapAngle(after_outlier.mean(2) - before.mean(2)), 0.0, stillHeadingDrift(1.5));
  // Not fused: Sigma did not shrink; it grew only by the drift's motion noise
  // (a base standing still turns: only its heading variance grows).
  const double pos_before = before.cov.topLeftCorner<2, 2>().trace();
  EXPECT_GE(after_outlier.cov.trace(), before.cov.trace() - 1e-12);
  EXPECT_LT(after_outlier.cov.trace() - before.cov.trace(), 1e-6);
  const double pos_outlier = after_outlier.cov.topLeftCorner<2, 2>().trace();
  EXPECT_NEAR(pos_outlier, pos_before, 1e-3 * pos_before);

  // A measurement equal to the prediction: fused, the mean stays, Sigma shrinks.
  send(h(0), h(1));
  ASSERT_TRUE(rec.drive(0.0, 0.0, 1.0));
  mptp::belief::Belief after_fused;
  ASSERT_TRUE(latestBeliefAfter(rec, rec.clock, &after_fused));
  // The prediction was computed before the gyro drifted on: the innovation is
  // that drift (a milliradian), which moves the mean by millimetres at most.
  EXPECT_LT((after_fused.mean - before.mean).head<2>().norm(), 0.01);
  EXPECT_NEAR(mptp::wrapAngle(after_fused.mean(2) - before.mean(2)), 0.0, stillHeadingDrift(3.0));
  // Fused: the position variance shrinks (the heading's may still grow with
  // the drift: a repeat of a view the filter has fused adds only the part of
  // the error each frame draws afresh, ObservationNoise's shared components).
  const double pos_fused = after_fused.cov.topLeftCorner<2, 2>().trace();
  EXPECT_LT(pos_fused, pos_before);
  std::printf("gate test: position variance %.4e -> %.4e m^2 after one fused detection (tr(Sigma) %.4e -> %.4e)\n",
              pos_before, pos_fused, before.cov.trace(), after_fused.cov.trace());
}

// With detections suppressed, initialpose replaces the belief exactly.
TEST(EkfLocalization, InitialPoseResetsTheBelief) {
  Recorder rec;
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("/initialpose", 1, true);
  // No real detections (they would rightly pull the belief towards the truth).
  ros::Publisher drop = nh.advertise<std_msgs::Float64>("/sim/drop_detections", 1, true);
  ASSERT_TRUE(rec.waitFor([&] {
    return !rec.clock.isZero() && pub.getNumSubscribers() > 0 && drop.getNumSubscribers() > 0;
  }, 20.0));
  std_msgs::Float64 window;
  window.data = 30.0;
  drop.publish(window);
  ASSERT_TRUE(rec.drive(0.0, 0.0, 1.0));
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.frame_id = "map";
  msg.header.stamp = rec.clock;
  msg.pose.pose.position.x = 4.0;
  msg.pose.pose.position.y = 12.0;
  msg.pose.pose.orientation.z = std::sin(0.25);
  msg.pose.pose.orientation.w = std::cos(0.25);  // yaw 0.5
  msg.pose.covariance[0] = 0.04;
  msg.pose.covariance[7] = 0.09;
  msg.pose.covariance[35] = 0.01;
  pub.publish(msg);
  ASSERT_TRUE(rec.drive(0.0, 0.0, 0.5));
  mptp::belief::Belief b;
  ASSERT_TRUE(latestBeliefAfter(rec, rec.clock, &b));
  EXPECT_NEAR(b.mean(0), 4.0, 1e-6);
  EXPECT_NEAR(b.mean(1), 12.0, 1e-6);
  EXPECT_NEAR(b.mean(2), 0.5, stillHeadingDrift(1.0));  // the gyro's drift since the reset
  EXPECT_NEAR(b.cov(0, 0), 0.04, 1e-9);
  EXPECT_NEAR(b.cov(1, 1), 0.09, 1e-9);
  // The heading variance may grow by the motion noise of the gyro's drift in
  // the predictions since the reset (a base standing still turns a little),
  // as in GatesOutliersAndFusesPlausibleDetections: by less than 1e-6.
  EXPECT_GE(b.cov(2, 2), 0.01 - 1e-12);
  EXPECT_LT(b.cov(2, 2) - 0.01, 1e-6);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "ekf_localization_test");
  ros::NodeHandle pnh("~");
  pnh.getParam("world_file", g_world_file);
  pnh.getParam("csv", g_csv);
  pnh.getParam("sim_config", g_sim_config);
  return RUN_ALL_TESTS();
}
