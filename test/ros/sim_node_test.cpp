// rostest: sim_node on sim time. /clock advances; cmd_vel moves the robot and
// the odometry follows within the noise model; driving into a wall produces
// collision messages and the robot stays outside the wall; a pose facing a
// landmark sees its tag (and ~drop_detections suppresses it for a while); the
// scan sees the wall ahead; the URDF's camera matches camera.yaml's mount; a
// sim_hold stops the clock until it is released (lockstep).
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <mptp/Collision.h>
#include <mptp/DoorStateArray.h>
#include <mptp/SetPose.h>
#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Time.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/angles.h"
#include "mptp/sim/apriltag_camera.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

namespace {

std::string g_world_file, g_camera_config, g_sim_config;

/// Subscriptions shared by the tests (callbacks run in spinOnce of the waits).
struct Probe {
  ros::NodeHandle nh;
  ros::Subscriber clock_sub, odom_sub, truth_sub, det_sub, col_sub, scan_sub, door_sub;
  ros::Publisher cmd_pub, drop_pub;
  ros::ServiceClient set_pose;
  ros::Time clock;
  nav_msgs::Odometry::ConstPtr odom, truth;
  mptp::TagDetectionArray::ConstPtr detections;
  sensor_msgs::LaserScan::ConstPtr scan;
  mptp::DoorStateArray::ConstPtr doors;
  std::vector<mptp::Collision> collisions;

  Probe() {
    clock_sub = nh.subscribe<rosgraph_msgs::Clock>(
        "/clock", 10, [this](const rosgraph_msgs::Clock::ConstPtr& m) { clock = m->clock; });
    odom_sub = nh.subscribe<nav_msgs::Odometry>(
        "/odom", 10, [this](const nav_msgs::Odometry::ConstPtr& m) { odom = m; });
    truth_sub = nh.subscribe<nav_msgs::Odometry>(
        "/ground_truth", 10, [this](const nav_msgs::Odometry::ConstPtr& m) { truth = m; });
    det_sub = nh.subscribe<mptp::TagDetectionArray>(
        "/tag_detections", 10,
        [this](const mptp::TagDetectionArray::ConstPtr& m) { detections = m; });
    col_sub = nh.subscribe<mptp::Collision>(
        "/collisions", 1000, [this](const mptp::Collision::ConstPtr& m) { collisions.push_back(*m); });
    scan_sub = nh.subscribe<sensor_msgs::LaserScan>(
        "/scan", 10, [this](const sensor_msgs::LaserScan::ConstPtr& m) { scan = m; });
    door_sub = nh.subscribe<mptp::DoorStateArray>(
        "/door_states", 1, [this](const mptp::DoorStateArray::ConstPtr& m) { doors = m; });
    cmd_pub = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
    drop_pub = nh.advertise<std_msgs::Float64>("/sim/drop_detections", 1, true);
    set_pose = nh.serviceClient<mptp::SetPose>("/sim/set_pose");
  }

  /// Spins until pred() holds or `wall_timeout` wall seconds passed.
  bool waitFor(const std::function<bool()>& pred, double wall_timeout = 30.0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (pred()) return true;
      ros::WallDuration(0.002).sleep();
    }
    return pred();
  }

  /// Lets `seconds` of sim time pass, re-sending the twist (v, w) throughout.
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
  bool waitSim(double seconds) { return drive(0.0, 0.0, seconds); }

  /// Teleports and waits for ground truth at the new pose and odometry
  /// stamped no earlier; `teleported` is that ground truth's stamp. (The
  /// /clock seen here may lag the simulator on a loaded machine, so "after
  /// the teleport" is judged by the messages' own stamps, not by `clock`.)
  bool teleport(double x, double y, double yaw) {
    mptp::SetPose srv;
    srv.request.pose.position.x = x;
    srv.request.pose.position.y = y;
    tf2::Quaternion q;
    q.setRPY(0, 0, yaw);
    srv.request.pose.orientation.w = q.w();
    srv.request.pose.orientation.z = q.z();
    if (!set_pose.call(srv) || !srv.response.success) return false;
    const bool there = waitFor([&] {
      return truth && std::hypot(truth->pose.pose.position.x - x, truth->pose.pose.position.y - y) < 1e-3;
    });
    if (!there) return false;
    teleported = truth->header.stamp;
    return waitFor([&] { return odom && odom->header.stamp >= teleported; });
  }
  ros::Time teleported;
};

std::unique_ptr<Probe> g_probe;

Eigen::Vector3d poseOf(const nav_msgs::Odometry& m) {
  return Eigen::Vector3d(m.pose.pose.position.x, m.pose.pose.position.y,
                         tf2::getYaw(m.pose.pose.orientation));
}

}  // namespace

TEST(SimNode, ClockAdvances) {
  Probe& p = *g_probe;
  ASSERT_TRUE(p.waitFor([&] { return !p.clock.isZero(); })) << "no /clock";
  const ros::Time t1 = p.clock;
  ASSERT_TRUE(p.waitFor([&] { return p.clock > t1 + ros::Duration(1.0); }));
  // The test node itself runs on sim time.
  EXPECT_GE(ros::Time::now(), t1);
}

TEST(SimNode, UrdfCameraLinkMatchesTheCameraMount) {
  auto config = mptp::sim::loadCameraConfig(g_camera_config);
  ASSERT_TRUE(config.isOk()) << config.status().toString();
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped tf;
  // robot_state_publisher parsed the URDF and publishes its fixed joints.
  ASSERT_TRUE(g_probe->waitFor([&] {
    return buffer.canTransform("base_link", "camera_link", ros::Time(0));
  })) << "no TF base_link -> camera_link from robot_state_publisher";
  tf = buffer.lookupTransform("base_link", "camera_link", ros::Time(0));
  const auto& mount = config->mount;
  EXPECT_NEAR(tf.transform.translation.x, mount.x, 1e-6);
  EXPECT_NEAR(tf.transform.translation.y, mount.y, 1e-6);
  EXPECT_NEAR(tf.transform.translation.z, mount.z, 1e-6);
  tf2::Quaternion q;
  tf2::fromMsg(tf.transform.rotation, q);
  double yaw, pitch, roll;
  tf2::Matrix3x3(q).getEulerYPR(yaw, pitch, roll);
  EXPECT_NEAR(yaw, mount.yaw, 1e-6);
  EXPECT_NEAR(pitch, mount.pitch, 1e-6);
  EXPECT_NEAR(roll, 0.0, 1e-6);
  EXPECT_TRUE(buffer.canTransform("base_link", "camera_optical_frame", ros::Time(0)));
}

TEST(SimNode, ForwardCommandMovesTheRobotAndOdometryFollows) {
  Probe& p = *g_probe;
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk());
  auto sim = mptp::sim::loadSimOptions(g_sim_config);
  ASSERT_TRUE(sim.isOk()) << sim.status().toString();
  const Eigen::Vector3d start = world->robot().start;
  ASSERT_TRUE(p.teleport(start.x(), start.y(), start.z()));
  const double t0 = ros::Time::now().toSec();
  const Eigen::Vector3d truth0 = poseOf(*p.truth), odom0 = poseOf(*p.odom);
  EXPECT_EQ(p.odom->header.frame_id, "odom");
  EXPECT_EQ(p.odom->child_frame_id, "base_link");
  EXPECT_EQ(p.truth->header.frame_id, "map");
  EXPECT_NEAR(truth0.x(), start.x(), 1e-6);
  EXPECT_NEAR(odom0.head<2>().norm(), 0.0, 1e-6) << "odometry restarts at the odom origin";
  // Its heading is the gyro's: it drifts at the gyro's bias from the restart.
  EXPECT_NEAR(mptp::wrapAngle(odom0.z()), 0.0, 0.01);

  ASSERT_TRUE(p.drive(0.3, 0.0, 4.0));
  ASSERT_TRUE(p.waitSim(1.0));  // stop (command timeout and braking)
  const Eigen::Vector3d truth1 = poseOf(*p.truth), odom1 = poseOf(*p.odom);
  const double elapsed = ros::Time::now().toSec() - t0;
  const double moved = (truth1 - truth0).head<2>().norm();
  EXPECT_GT(truth1.x() - truth0.x(), 0.8) << "ground truth x must increase (about 1.1 m commanded)";
  // Open loop, the true wheels' calibration error curves the drive: yaw
  // change = distance x (right - left radius error) / true separation.
  const auto& b = sim->base;
  const double curve =
      moved * (b.right_radius_error - b.left_radius_error) / (b.wheel_separation * (1.0 + b.separation_error));
  EXPECT_NEAR(mptp::wrapAngle(truth1.z() - truth0.z()), curve, 0.3 * std::abs(curve) + 2e-3);
  // The odometry follows: its distance is the encoders' (the radius errors'
  // mean is its scale error, plus slip and ticks), its heading the gyro's
  // (its bias over the elapsed time, 4 sigma, plus the 0.01 deg unit).
  const double scale = 0.5 * (b.left_radius_error + b.right_radius_error);
  EXPECT_NEAR((odom1 - odom0).head<2>().norm(), moved / (1.0 + scale), 0.005 * moved + 1e-3);
  const double gyro = 4.0 * sim->encoders.gyro_bias_stddev * elapsed + 2e-3;
  EXPECT_NEAR(mptp::wrapAngle((odom1.z() - odom0.z()) - (truth1.z() - truth0.z())), 0.0, gyro);
  EXPECT_GT(odom1.x() - odom0.x(), 0.0);
}

TEST(SimNode, DrivingIntoAWallReportsCollisionsAndDoesNotPassThrough) {
  Probe& p = *g_probe;
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk());
  const double radius = world->robot().radius;
  // West face of the office island (x = 8 m), 0.8 m ahead.
  ASSERT_TRUE(p.teleport(7.0, 12.0, 0.0));
  p.collisions.clear();
  ASSERT_TRUE(p.drive(0.3, 0.0, 6.0));
  ASSERT_TRUE(p.waitSim(0.5));
  ASSERT_FALSE(p.collisions.empty()) << "no collision message";
  bool wall = false, blocked = false;
  for (const auto& c : p.collisions) {
    EXPECT_EQ(c.header.frame_id, "map");
    wall = wall || c.kind == mptp::Collision::KIND_WALL;
    blocked = blocked || c.blocked;
    EXPECT_GT(c.distance, -0.002) << "penetration beyond tolerance";
  }
  EXPECT_TRUE(wall);
  EXPECT_TRUE(blocked) << "the bumper stop must cut the motion short";
  const Eigen::Vector3d truth = poseOf(*p.truth);
  EXPECT_LT(truth.x(), 8.0 - radius + 0.002) << "the robot passed into the wall";
  EXPECT_GT(truth.x(), 8.0 - radius - 0.05) << "the robot stopped before the wall";
}

TEST(SimNode, FacingALandmarkDetectsItsTag) {
  Probe& p = *g_probe;
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk());
  const mptp::world::Landmark* board = world->findLandmark("notice_board");
  ASSERT_NE(board, nullptr);
  // In front of the notice board (it faces west, towards the start area).
  const double x = board->x - 2.4, y = board->y;
  ASSERT_TRUE(p.teleport(x, y, 0.0));
  const ros::Time after = p.teleported;
  ASSERT_TRUE(p.waitFor([&] {
    return p.detections && p.detections->header.stamp > after + ros::Duration(0.3);
  }));
  const auto& dets = *p.detections;
  EXPECT_EQ(dets.header.frame_id, "base_link");
  ASSERT_FALSE(dets.detections.empty()) << "no tag seen facing the notice board";
  bool found = false;
  for (const auto& d : dets.detections) {
    if (d.landmark != "notice_board") continue;
    found = true;
    EXPECT_EQ(d.tag_id, board->tag_id);
    EXPECT_NEAR(d.range, 2.4, 0.2);
    EXPECT_NEAR(d.bearing, 0.0, 0.05);
    EXPECT_GT(d.decision_margin, 0.0);
  }
  EXPECT_TRUE(found);

  // Facing away: not seen.
  ASSERT_TRUE(p.teleport(x, y, mptp::kPi));
  const ros::Time away = p.teleported;
  ASSERT_TRUE(p.waitFor([&] {
    return p.detections && p.detections->header.stamp > away + ros::Duration(0.3);
  }));
  for (const auto& d : p.detections->detections) EXPECT_NE(d.landmark, "notice_board");
}

TEST(SimNode, DropDetectionsSuppressesThemForAWhile) {
  Probe& p = *g_probe;
  auto world = mptp::world::World::load(g_world_file);
  const mptp::world::Landmark* board = world->findLandmark("notice_board");
  ASSERT_TRUE(p.teleport(board->x - 2.0, board->y, 0.0));
  std_msgs::Float64 drop;
  drop.data = 4.0;  // long enough that a late delivery of the request still leaves a window
  p.drop_pub.publish(drop);
  ASSERT_TRUE(p.waitFor([&] { return p.drop_pub.getNumSubscribers() > 0; }));
  p.drop_pub.publish(drop);
  const ros::Time t0 = p.clock;
  // Within the window: frames keep coming, all empty.
  int frames = 0;
  ros::Time last;
  ASSERT_TRUE(p.waitFor([&] {
    if (p.detections && p.detections->header.stamp != last &&
        p.detections->header.stamp > t0 + ros::Duration(1.0) &&
        p.detections->header.stamp < t0 + ros::Duration(3.0)) {
      last = p.detections->header.stamp;
      ++frames;
      EXPECT_TRUE(p.detections->detections.empty()) << "detection during the drop window";
    }
    return p.clock > t0 + ros::Duration(3.0);
  }));
  EXPECT_GE(frames, 2);
  // After it: seen again.
  ASSERT_TRUE(p.waitFor([&] {
    return p.detections && p.detections->header.stamp > t0 + ros::Duration(5.0);
  }));
  EXPECT_FALSE(p.detections->detections.empty());
}

TEST(SimNode, ScanSeesTheWallAhead) {
  Probe& p = *g_probe;
  ASSERT_TRUE(p.teleport(5.5, 12.0, 0.0));
  const ros::Time after = p.teleported;
  ASSERT_TRUE(p.waitFor([&] { return p.scan && p.scan->header.stamp > after; }));
  const auto& s = *p.scan;
  EXPECT_EQ(s.header.frame_id, "base_link");
  ASSERT_GT(s.ranges.size(), 2u);
  const size_t mid = s.ranges.size() / 2;
  EXPECT_NEAR(s.angle_min + mid * s.angle_increment, 0.0, 1e-4);
  EXPECT_NEAR(s.ranges[mid], 8.0 - 5.5, 0.01) << "the island's west face is 2.5 m ahead";
}

TEST(SimNode, DoorStatesAreLatched) {
  Probe& p = *g_probe;
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(p.waitFor([&] { return p.doors != nullptr; }));
  EXPECT_EQ(p.doors->doors.size(), world->doors().size());
  for (const auto& d : p.doors->doors) {
    // The office has open doorways only.
    EXPECT_EQ(d.opening, mptp::DoorState::OPENING_OPEN) << d.name;
    EXPECT_TRUE(d.open) << d.name;
  }
}

// Lockstep: a hold on sim_hold stops the clock at its time (it does not run
// on while the holder lags), and releasing it lets the clock run again.
TEST(SimNode, AHoldStopsTheClockUntilReleased) {
  Probe& p = *g_probe;
  ros::Publisher hold_pub = p.nh.advertise<std_msgs::Time>("/sim_hold", 10);
  ASSERT_TRUE(p.waitFor([&] { return hold_pub.getNumSubscribers() > 0; }));
  ASSERT_TRUE(p.waitFor([&] { return !p.clock.isZero(); }));
  std_msgs::Time hold;
  hold.data = p.clock + ros::Duration(0.5);
  hold_pub.publish(hold);
  ASSERT_TRUE(p.waitFor([&] { return p.clock >= hold.data - ros::Duration(0.011); })) << "the clock did not reach the hold";
  // Two wall seconds: at real-time factor 5 a clock that ignored the hold would be 10 s further.
  p.waitFor([] { return false; }, 2.0);
  EXPECT_LE(p.clock, hold.data) << "the clock ran past the hold";
  hold_pub.publish(std_msgs::Time());  // release
  const ros::Time released = p.clock;
  EXPECT_TRUE(p.waitFor([&] { return p.clock > released + ros::Duration(1.0); })) << "the clock did not run on";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_node_test");
  ros::NodeHandle pnh("~");
  pnh.getParam("world_file", g_world_file);
  pnh.getParam("camera_config", g_camera_config);
  pnh.getParam("sim_config", g_sim_config);
  g_probe = std::make_unique<Probe>();
  ros::service::waitForService("/sim/set_pose", ros::Duration(30.0));
  const int result = RUN_ALL_TESTS();
  g_probe.reset();
  return result;
}
