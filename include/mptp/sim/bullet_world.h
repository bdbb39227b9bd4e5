/**
 * @file bullet_world.h
 * @brief The simulator core (issues 7, 12): a Bullet btDiscreteDynamicsWorld
 *        built from a world::World, with a dynamic TurtleBot whose wheels
 *        follow a twist command (sim::WheelBase),
 *        openable doors, other robots looping along their paths, ray tests for
 *        the camera, contact events and noisy wheel odometry. ROS-free: the
 *        sim node steps it and publishes its outputs.
 *
 * Modelling decisions:
 *  - Walls: one static compound of boxes made from runs of occupied (and
 *    unknown) cells of the world's occupancy map, merged into rectangles, so
 *    the simulator's walls are exactly the planner's map (including furniture
 *    footprints and the map border). Height SimOptions::wall_height.
 *  - Doors (kHuman, kAutomatic): a static box along Door::leaf() (wall
 *    thickness, wall height) that is in the Bullet world while closed and
 *    removed while open. kOpen doorways have no leaf. Doors close only when the
 *    leaf's footprint is clear of the robots; a robot placed in a closed
 *    door's doorway (addObstacle, e.g. one parked in it) holds the door open.
 *    Doors treat every robot alike: an automatic door opens for whichever
 *    robot comes within its trigger distance, a person opens a human door
 *    for whichever waits stopped in front of it.
 *  - Robot: a dynamic Bullet rigid body (cylinder, radius = world robot
 *    radius, height RobotBodyOptions::height; mass and yaw inertia of the
 *    Kobuki base, SimOptions::base), planar (x, y, yaw free). It is driven
 *    only by its wheels: each physics step (physics_rate) the DiffDrive gives
 *    the firmware's acceleration-limited setpoint, WheelBase turns it into
 *    wheel torques and tyre-floor impulses (friction-limited: the tyres slip
 *    when pushed beyond it), and Bullet integrates the body and resolves its
 *    contacts with walls, door leaves and other robots (friction
 *    robot.wall_friction). A robot driven into a wall stops there with its
 *    tyres slipping; it neither penetrates nor teleports.
 *  - Other robots: dynamic planar cylinders (mass obstacle_mass) that follow
 *    their looped paths (last point joins the first) at constant speed
 *    through a friction-limited velocity servo; one held back more than
 *    obstacle_max_lag from its path point (a closed door, a push) stops
 *    advancing until it has caught up; one pauses while its next
 *    position would come within obstacle_clearance of our robot (they
 *    yield), so the robot can hit them only by driving into them, and Bullet
 *    resolves what happens then.
 *  - Contacts: after each step a contact test of the robot reports every body
 *    within contact_tolerance as a ContactEvent (one per body per step).
 *  - Contacts are blocked (ContactEvent::blocked) in a step where the tyres
 *    slipped: the robot pushed against what it touched.
 *  - Odometry: sim::BaseOdometry, as the Kobuki driver computes it: the
 *    encoders count quantised ticks of the true wheel angles and convert them
 *    with the driver's nominal constants (SimOptions::encoders; the wheels
 *    differ from them by base's calibration errors), and the heading comes
 *    from a gyro with noise and bias (seed: SimOptions::seed) integrating the
 *    body's true yaw rate. Its error is the physics' slip, the quantisation,
 *    the calibration mismatch and the gyro's — nothing here knows the
 *    planner's motion model. Reading it is a pure query.
 */
#ifndef MPTP_SIM_BULLET_WORLD_H
#define MPTP_SIM_BULLET_WORLD_H

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/sim/base_odometry.h"
#include "mptp/sim/diff_drive.h"
#include "mptp/sim/sim_options.h"
#include "mptp/sim/wheel_base.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {

using Vec3 = Eigen::Vector3d;

/// @brief What the robot touched.
enum class BodyKind { kWall, kDoor, kObstacle };

/// @brief One contact of the robot with another body during a step.
struct ContactEvent {
  double time = 0.0;       ///< sim time at the end of the step [s]
  BodyKind kind = BodyKind::kWall;
  std::string other;       ///< "walls", the door name or the obstacle name
  Vec3 point_on_robot{0, 0, 0};  ///< [m], map frame
  Vec3 point_on_other{0, 0, 0};  ///< [m], map frame
  Vec3 normal{0, 0, 0};          ///< unit, from the other body towards the robot
  double distance = 0.0;   ///< signed gap [m]; negative = penetration
  bool blocked = false;    ///< the commanded motion was cut short in this step
};

/// @brief Result of a ray test.
struct RayHit {
  bool hit = false;
  double fraction = 1.0;    ///< along from->to, in [0, 1]
  Vec3 point{0, 0, 0};      ///< [m]
  BodyKind kind = BodyKind::kWall;
  std::string other;
};

/// @brief Manual control of a door, overriding its behaviour.
enum class DoorOverride { kNone, kForceOpen, kForceClosed };

/// @brief The state of one door.
struct DoorStatus {
  std::string name;
  world::Door::Opening opening = world::Door::Opening::kHuman;
  bool open = false;
  DoorOverride override_mode = DoorOverride::kNone;
  double waited = 0.0;  ///< how long the robot has been waiting in front (human doors) [s]
};

/// @brief The state of one of the other robots.
struct ObstacleStatus {
  std::string name;
  Eigen::Vector2d position{0, 0};  ///< [m]
  double radius = 0.0;             ///< [m]
  double arc_length = 0.0;         ///< distance travelled along its loop [m]
  bool waiting = false;            ///< paused for our robot this step
};

class BulletWorld {
 public:
  /// @brief Builds the physics world; kInputError on invalid options, an empty
  ///        map, or a start pose in collision.
  static Result<std::unique_ptr<BulletWorld>> create(const world::World& world,
                                                     const SimOptions& options);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// @brief Commands a twist (clamped to the drive limits); holds until the
  ///        next command or the command timeout.
  void setCommand(const Twist& cmd);
  /// @brief Advances the world by dt [s] (normally options().time_step).
  void step(double dt);
  /// @brief step(options().time_step) n times.
  void run(int n);

  /// @brief Sim time [s].
  double time() const { return time_; }
  /// @brief Ground-truth pose (x, y, theta) in the map frame.
  const Eigen::Vector3d& groundTruth() const { return pose_; }
  /// @brief Odometry pose in the odom frame (REP-105; origin = pose at reset).
  const Eigen::Vector3d& odometry() const { return odometry_.pose(); }
  /// @brief The gyro's residual bias in this run [rad/s] (drawn at each reset).
  double gyroBias() const { return odometry_.gyroBias(); }
  /// @brief The actual twist of the base body (forward speed, yaw rate).
  const Twist& velocity() const { return measured_; }
  /// @brief The firmware's current setpoint (the command, acceleration-limited).
  const Twist& setpoint() const { return drive_.velocity(); }
  /// @brief The drive wheels (angles for joint_states, rates, torques, slip).
  const WheelBase& wheels() const { return base_; }
  const Twist& command() const { return drive_.command(); }
  /// @brief Teleports the robot (stopped) and restarts odometry at the origin
  ///        of the odom frame; kInfeasible if the pose is in collision.
  Status setRobotPose(const Eigen::Vector3d& pose);

  /// @brief Contact events since the last call (then cleared).
  std::vector<ContactEvent> takeContacts();
  /// @brief Contacts reported since creation (steps x bodies).
  long contactCount() const { return contact_count_; }
  /// @brief Whether the last step reported a contact.
  bool inContact() const { return in_contact_; }
  /// @brief Smallest signed distance [m] from the robot to any body within
  ///        query_distance (Bullet contact test), or query_distance if none.
  double robotClearance(double query_distance = 0.05) const;

  /// @brief True if nothing (walls, closed doors, other robots; never our
  ///        robot) lies on the segment from->to [m, map frame]. For camera occlusion.
  bool rayFree(const Vec3& from, const Vec3& to) const;
  /// @brief The camera's occlusion test (AprilTagCamera::setLineOfSightTest):
  ///        rayFree() from the camera to the tag, the last `tag_clearance`
  ///        metres before the tag ignored (they lie on the object that carries
  ///        it, as World::hasLineOfSight). The world must outlive the test.
  std::function<bool(const Vec3& from, const Vec3& to)> lineOfSightTest(double tag_clearance) const;
  /// @brief The first body hit on from->to (our robot excluded).
  RayHit castRay(const Vec3& from, const Vec3& to) const;
  /// @brief A planar range scan from the robot centre at `height` [m]:
  ///        `rays` rays over `fov` [rad] centred ahead, up to `range` [m].
  ///        Returns the hit points in the robot frame (x ahead, y left) —
  ///        the input of execution::PathFollower's avoidance.
  std::vector<Eigen::Vector2d> scan(int rays, double fov, double range, double height) const;

  /// @brief All doors with leaves and open doorways, in world order.
  std::vector<DoorStatus> doorStates() const;
  /// @brief kNotFound for an unknown door; kOpen doorways are always open.
  Result<bool> doorOpen(const std::string& name) const;
  /// @brief Forces a door open/closed or returns it to its behaviour.
  Status setDoorOverride(const std::string& name, DoorOverride mode);
  /// @brief The doors' states as the planner's world::DoorState.
  world::DoorState doorState() const;

  /// @brief Adds another robot (e.g. a parked one: speed 0, one path point).
  Status addObstacle(const world::DynamicObstacle& obstacle);
  std::vector<ObstacleStatus> obstacleStates() const;

  const SimOptions& options() const { return options_; }
  const world::World& world() const { return world_; }
  /// @brief Number of boxes the walls were built from (diagnostics).
  int wallBoxCount() const;

 private:
  struct Impl;
  BulletWorld(const world::World& world, const SimOptions& options);
  Status build();
  void moveObstacles(double dt);
  void driveRobot(double dt);
  void readRobot();
  void updateDoors(double dt);
  /// Whether door `door`'s leaf footprint is clear of our robot and the others.
  bool leafClear(size_t door) const;
  void openDoor(size_t door);
  void reportContacts(bool blocked);
  double penetrationAt(const Eigen::Vector3d& pose) const;
  void placeRobot(const Eigen::Vector3d& pose);

  world::World world_;  ///< a copy: the simulator owns its world
  SimOptions options_;
  DiffDrive drive_;
  WheelBase base_;
  Twist measured_;
  BaseOdometry odometry_;
  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();
  double time_ = 0.0;
  double last_command_time_ = 0.0;
  bool in_contact_ = false;
  long contact_count_ = 0;
  std::vector<ContactEvent> contacts_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_BULLET_WORLD_H
