#include "mptp/sim/bullet_world.h"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "mptp/common/angles.h"

namespace mptp {
namespace sim {

namespace {

// Collision filter groups.
constexpr int kGroupRobot = 1 << 6;
constexpr int kGroupWall = 1 << 7;
constexpr int kGroupDoor = 1 << 8;
constexpr int kGroupObstacle = 1 << 9;
constexpr int kGroupRay = 1 << 10;
constexpr int kMaskOthers = kGroupWall | kGroupDoor | kGroupObstacle;
// Static walls and door leaves meet only what moves and the rays (a pair of
// static objects would cost a compound-box test every physics step).
constexpr int kMaskStatic = kGroupRobot | kGroupObstacle | kGroupRay;

/// What a Bullet object is, reachable through its user pointer.
struct BodyInfo {
  BodyKind kind = BodyKind::kWall;
  std::string name;
};

btTransform planarTransform(double x, double y, double z, double yaw) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(x), btScalar(y), btScalar(z)));
  btQuaternion q;
  q.setRotation(btVector3(0, 0, 1), btScalar(yaw));
  t.setRotation(q);
  return t;
}

Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btVector3 toBt(const Vec3& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

const BodyInfo* infoOf(const btCollisionObject* o) {
  return static_cast<const BodyInfo*>(o->getUserPointer());
}

/// Collects, per other body, the closest point of a contact test on `self`.
struct ClosestPerBody : public btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self = nullptr;
  struct Hit {
    double distance = std::numeric_limits<double>::infinity();
    Vec3 on_self{0, 0, 0}, on_other{0, 0, 0}, normal{0, 0, 0};
  };
  std::map<const btCollisionObject*, Hit> hits;

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override {
    const btCollisionObject* o0 = w0->getCollisionObject();
    const btCollisionObject* o1 = w1->getCollisionObject();
    const bool self_is_a = (o0 == self);
    const btCollisionObject* other = self_is_a ? o1 : o0;
    Hit& h = hits[other];
    const double d = cp.getDistance();
    if (d < h.distance) {
      h.distance = d;
      h.on_self = toEigen(self_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB());
      h.on_other = toEigen(self_is_a ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA());
      // m_normalWorldOnB points from B towards A.
      h.normal = toEigen(self_is_a ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB);
    }
    return 0;
  }
  double minDistance() const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& kv : hits) m = std::min(m, kv.second.distance);
    return m;
  }
};

struct Rect {
  int c0, c1, r0, r1;  // [c0, c1) x [r0, r1)
};

/// Occupied-or-unknown cells merged into rectangles: runs per row, extended
/// upwards while the next row has the identical run.
std::vector<Rect> mapRectangles(const world::OccupancyMap& m) {
  std::vector<Rect> rects;
  std::map<std::pair<int, int>, size_t> open;
  for (int r = 0; r < m.height(); ++r) {
    std::map<std::pair<int, int>, size_t> next;
    int c = 0;
    while (c < m.width()) {
      if (!m.isBlocked(world::Cell{c, r})) {
        ++c;
        continue;
      }
      const int c0 = c;
      while (c < m.width() && m.isBlocked(world::Cell{c, r})) ++c;
      const auto key = std::make_pair(c0, c);
      auto it = open.find(key);
      if (it != open.end()) {
        rects[it->second].r1 = r + 1;
        next[key] = it->second;
      } else {
        rects.push_back(Rect{c0, c, r, r + 1});
        next[key] = rects.size() - 1;
      }
    }
    open.swap(next);
  }
  return rects;
}

}  // namespace

struct BulletWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<BodyInfo>> infos;
  std::unique_ptr<btCompoundShape> wall_shape;
  std::unique_ptr<btCollisionObject> walls;
  std::unique_ptr<btRigidBody> robot;
  std::unique_ptr<btSphereShape> probe_shape;
  std::unique_ptr<btCollisionObject> probe;  // collision queries; not in the world
  int wall_boxes = 0;

  struct DoorRt {
    world::Door door;
    std::unique_ptr<btCollisionObject> leaf;  // null for kOpen doorways
    bool open = false;
    bool in_world = false;
    DoorOverride override_mode = DoorOverride::kNone;
    double waited = 0.0;       // human: time stopped in front [s]
    double near_time = 0.0;    // automatic: time the robot has been in range [s]
    double far_time = 0.0;     // time beyond the close distance [s]
  };
  std::vector<DoorRt> doors;

  struct ObstacleRt {
    world::DynamicObstacle spec;
    std::unique_ptr<btRigidBody> body;
    std::vector<double> cumulative;  // arc length at each path vertex, closing the loop
    double s = 0.0;
    bool waiting = false;
    double direction = 1.0;     // +1 along the path, -1 back
    double waited = 0.0;        // [s] waiting for our robot in a row
    double parked_left = 0.0;   // [s] still parked at path[0]
  };
  std::vector<ObstacleRt> obstacles;

  /// Every robot (ours first) as the doors see it; updateDoors' scratch.
  struct RobotNear {
    Eigen::Vector2d at;
    bool stopped;
  };
  std::vector<RobotNear> robots_near;

  BodyInfo* addInfo(BodyKind kind, const std::string& name) {
    infos.push_back(std::make_unique<BodyInfo>(BodyInfo{kind, name}));
    return infos.back().get();
  }

  ~Impl() {
    if (robot) dynamics.removeRigidBody(robot.get());
    for (auto& o : obstacles) dynamics.removeRigidBody(o.body.get());
    for (auto& d : doors)
      if (d.in_world) dynamics.removeCollisionObject(d.leaf.get());
    if (walls) dynamics.removeCollisionObject(walls.get());
  }

  static Eigen::Vector2d bodyPosition(const ObstacleRt& o) {
    const btVector3 p = o.body->getWorldTransform().getOrigin();
    return Eigen::Vector2d(p.x(), p.y());
  }
  static double perimeter(const ObstacleRt& o) {
    return o.cumulative.empty() ? 0.0 : o.cumulative.back();
  }
  static Eigen::Vector2d positionAt(const ObstacleRt& o, double s) {
    const auto& p = o.spec.path;
    if (p.size() < 2 || perimeter(o) <= 0.0) return p.empty() ? Eigen::Vector2d(0, 0) : p[0];
    s = std::fmod(s, perimeter(o));
    if (s < 0) s += perimeter(o);
    for (size_t i = 0; i < p.size(); ++i) {
      const double s0 = o.cumulative[i], s1 = o.cumulative[i + 1];
      if (s <= s1 || i + 1 == p.size()) {
        const Eigen::Vector2d a = p[i], b = p[(i + 1) % p.size()];
        const double t = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
        return a + std::clamp(t, 0.0, 1.0) * (b - a);
      }
    }
    return p[0];
  }
};

BulletWorld::BulletWorld(const world::World& world, const SimOptions& options)
    : world_(world),
      options_(options),
      drive_(options.drive),
      base_(options.base),
      odometry_(options.encoders, options.seed),
      impl_(std::make_unique<Impl>()) {}

BulletWorld::~BulletWorld() = default;

Result<std::unique_ptr<BulletWorld>> BulletWorld::create(const world::World& world,
                                                         const SimOptions& options) {
  Status s = validateSimOptions(options);
  if (!s) return s;
  if (world.map().width() <= 0 || world.map().height() <= 0)
    return Status::inputError("world '" + world.name() + "' has no occupancy map");
  std::unique_ptr<BulletWorld> w(new BulletWorld(world, options));
  s = w->build();
  if (!s) return s;
  return w;
}

Status BulletWorld::build() {
  Impl& im = *impl_;
  im.dynamics.setGravity(btVector3(0, 0, -9.81));
  const double margin = options_.collision_margin;
  const double h = options_.wall_height;

  // Walls from the occupancy map.
  const world::OccupancyMap& map = world_.map();
  const double res = map.resolution();
  im.wall_shape = std::make_unique<btCompoundShape>(true);
  for (const Rect& r : mapRectangles(map)) {
    const double x0 = map.origin().x() + r.c0 * res, x1 = map.origin().x() + r.c1 * res;
    const double y0 = map.origin().y() + r.r0 * res, y1 = map.origin().y() + r.r1 * res;
    auto box = std::make_unique<btBoxShape>(
        btVector3(btScalar(0.5 * (x1 - x0)), btScalar(0.5 * (y1 - y0)), btScalar(0.5 * h)));
    box->setMargin(btScalar(margin));
    im.wall_shape->addChildShape(planarTransform(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * h, 0),
                                 box.get());
    im.shapes.push_back(std::move(box));
    ++im.wall_boxes;
  }
  im.walls = std::make_unique<btCollisionObject>();
  im.walls->setCollisionShape(im.wall_shape.get());
  im.walls->setWorldTransform(planarTransform(0, 0, 0, 0));
  im.walls->setUserPointer(im.addInfo(BodyKind::kWall, "walls"));
  im.walls->setFriction(1.0);  // Bullet multiplies the two frictions: the robot's decides
  im.dynamics.addCollisionObject(im.walls.get(), kGroupWall, kMaskStatic);

  // Door leaves.
  for (const world::Door& d : world_.doors()) {
    Impl::DoorRt rt;
    rt.door = d;
    rt.open = (d.opening == world::Door::Opening::kOpen);
    if (d.opening != world::Door::Opening::kOpen) {
      auto box = std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * d.width),
                                                        btScalar(0.5 * world_.walls().thickness),
                                                        btScalar(0.5 * h)));
      box->setMargin(btScalar(margin));
      rt.leaf = std::make_unique<btCollisionObject>();
      rt.leaf->setCollisionShape(box.get());
      rt.leaf->setWorldTransform(
          planarTransform(d.center.x(), d.center.y(), 0.5 * h, d.yaw + 0.5 * mptp::kPi));
      rt.leaf->setUserPointer(im.addInfo(BodyKind::kDoor, d.name));
      rt.leaf->setFriction(1.0);
      im.shapes.push_back(std::move(box));
      im.dynamics.addCollisionObject(rt.leaf.get(), kGroupDoor, kMaskStatic);
      rt.in_world = true;
    }
    im.doors.push_back(std::move(rt));
  }

  // The robot: a dynamic planar body, moved only by its wheels and contacts.
  const double rr = world_.robot().radius;
  auto cyl = std::make_unique<btCylinderShapeZ>(
      btVector3(btScalar(rr), btScalar(rr), btScalar(0.5 * options_.robot.height)));
  cyl->setMargin(btScalar(margin));
  const WheelBaseParams& bp = options_.base;
  // Only yaw rotates (angular factor z): the x/y inertia entries are unused.
  btRigidBody::btRigidBodyConstructionInfo ci(btScalar(bp.mass), nullptr, cyl.get(),
                                              btVector3(1, 1, btScalar(bp.yaw_inertia)));
  ci.m_friction = btScalar(options_.robot.wall_friction);
  ci.m_restitution = 0;
  ci.m_linearDamping = 0;
  ci.m_angularDamping = 0;
  im.robot = std::make_unique<btRigidBody>(ci);
  im.robot->setLinearFactor(btVector3(1, 1, 0));
  im.robot->setAngularFactor(btVector3(0, 0, 1));
  im.robot->setActivationState(DISABLE_DEACTIVATION);
  im.robot->setUserPointer(im.addInfo(BodyKind::kObstacle, "robot"));
  im.shapes.push_back(std::move(cyl));
  im.dynamics.addRigidBody(im.robot.get(), kGroupRobot, kMaskOthers);
  im.robot->setGravity(btVector3(0, 0, 0));  // planar: the floor's support is in WheelBase's normal loads
  im.probe_shape = std::make_unique<btSphereShape>(btScalar(rr));
  im.probe = std::make_unique<btCollisionObject>();
  im.probe->setCollisionShape(im.probe_shape.get());
  im.probe->setUserPointer(im.robot->getUserPointer());

  const Eigen::Vector3d start = world_.robot().start;
  pose_ = start;  // addObstacle's door test reads it
  if (options_.dynamic_obstacles) {
    for (const auto& o : world_.dynamicObstacles()) {
      Status s = addObstacle(o);
      if (!s) return s;
    }
  }

  placeRobot(start);
  if (penetrationAt(start) > options_.penetration_tolerance)
    return Status::inputError("world '" + world_.name() + "': the robot's start pose is in collision");
  pose_ = start;
  odometry_.reset(base_.left().angle, base_.right().angle);
  return Status::ok();
}

Status BulletWorld::addObstacle(const world::DynamicObstacle& o) {
  if (o.path.empty()) return Status::inputError("obstacle '" + o.name + "' has an empty path");
  if (!(o.radius > 0.0) || !(o.speed >= 0.0))
    return Status::inputError("obstacle '" + o.name + "' needs radius > 0 and speed >= 0");
  Impl& im = *impl_;
  Impl::ObstacleRt rt;
  rt.spec = o;
  rt.cumulative.push_back(0.0);
  if (o.path.size() >= 2) {
    for (size_t i = 0; i < o.path.size(); ++i)
      rt.cumulative.push_back(rt.cumulative.back() +
                              (o.path[(i + 1) % o.path.size()] - o.path[i]).norm());
  }
  auto cyl = std::make_unique<btCylinderShapeZ>(btVector3(
      btScalar(o.radius), btScalar(o.radius), btScalar(0.5 * options_.obstacle_height)));
  cyl->setMargin(btScalar(options_.collision_margin));
  // A dynamic planar body that does not rotate (a TurtleBot's yaw does not
  // change what it touches: it is round).
  btRigidBody::btRigidBodyConstructionInfo ci(btScalar(options_.obstacle_mass), nullptr, cyl.get(),
                                              btVector3(1, 1, 1));
  ci.m_friction = btScalar(options_.robot.wall_friction);
  ci.m_restitution = 0;
  rt.body = std::make_unique<btRigidBody>(ci);
  rt.body->setLinearFactor(btVector3(1, 1, 0));
  rt.body->setAngularFactor(btVector3(0, 0, 0));
  rt.body->setActivationState(DISABLE_DEACTIVATION);
  rt.body->setUserPointer(im.addInfo(BodyKind::kObstacle, o.name));
  rt.parked_left = o.park_duration;
  const Eigen::Vector2d p = Impl::positionAt(rt, 0.0);
  rt.body->setWorldTransform(planarTransform(p.x(), p.y(), 0.5 * options_.obstacle_height, 0));
  im.shapes.push_back(std::move(cyl));
  im.dynamics.addRigidBody(rt.body.get(), kGroupObstacle, btBroadphaseProxy::AllFilter);
  rt.body->setGravity(btVector3(0, 0, 0));
  im.obstacles.push_back(std::move(rt));
  // A door never holds a body inside its leaf (it closes only onto a clear
  // doorway): one placed in a closed door's doorway, as a robot parked in it,
  // holds that door open. Bullet would otherwise push it out of the leaf.
  for (size_t i = 0; i < im.doors.size(); ++i) {
    const Impl::DoorRt& d = im.doors[i];
    if (d.leaf && !d.open && !leafClear(i)) openDoor(i);
  }
  return Status::ok();
}

void BulletWorld::placeRobot(const Eigen::Vector3d& pose) {
  const btTransform t = planarTransform(pose(0), pose(1), 0.5 * options_.robot.height, pose(2));
  impl_->robot->setWorldTransform(t);
  impl_->robot->setInterpolationWorldTransform(t);
  impl_->robot->setLinearVelocity(btVector3(0, 0, 0));
  impl_->robot->setAngularVelocity(btVector3(0, 0, 0));
  impl_->robot->clearForces();
  impl_->dynamics.updateSingleAabb(impl_->robot.get());
  impl_->probe->setWorldTransform(
      planarTransform(pose(0), pose(1), 0.5 * options_.robot.height, pose(2)));
}

double BulletWorld::penetrationAt(const Eigen::Vector3d& pose) const {
  btCollisionObject* robot = impl_->probe.get();
  const btTransform saved = robot->getWorldTransform();
  robot->setWorldTransform(planarTransform(pose(0), pose(1), 0.5 * options_.robot.height, pose(2)));
  ClosestPerBody cb;
  cb.self = robot;
  cb.m_collisionFilterGroup = kGroupRobot;
  cb.m_collisionFilterMask = kMaskOthers;
  cb.m_closestDistanceThreshold = 0;
  impl_->dynamics.contactTest(robot, cb);
  robot->setWorldTransform(saved);
  const double d = cb.minDistance();
  return std::isfinite(d) ? std::max(0.0, -d) : 0.0;
}

double BulletWorld::robotClearance(double query_distance) const {
  btCollisionObject* robot = impl_->probe.get();
  ClosestPerBody cb;
  cb.self = robot;
  cb.m_collisionFilterGroup = kGroupRobot;
  cb.m_collisionFilterMask = kMaskOthers;
  cb.m_closestDistanceThreshold = btScalar(query_distance);
  impl_->dynamics.contactTest(robot, cb);
  return std::min(query_distance, cb.minDistance());
}

Status BulletWorld::setRobotPose(const Eigen::Vector3d& pose) {
  if (penetrationAt(pose) > options_.penetration_tolerance)
    return Status(StatusCode::kInfeasible, "robot pose is in collision");
  pose_ = pose;
  pose_(2) = mptp::wrapAngle(pose_(2));
  placeRobot(pose_);
  drive_.reset();
  base_.stop();
  measured_ = Twist{};
  odometry_.reset(base_.left().angle, base_.right().angle);
  return Status::ok();
}

void BulletWorld::setCommand(const Twist& cmd) {
  drive_.setCommand(cmd);
  last_command_time_ = time_;
}

void BulletWorld::run(int n) {
  for (int i = 0; i < n; ++i) step(options_.time_step);
}

void BulletWorld::step(double dt) {
  if (!(dt > 0.0)) return;
  if (options_.drive.command_timeout > 0.0 &&
      time_ - last_command_time_ >= options_.drive.command_timeout)
    drive_.setCommand(Twist{});
  // Fixed physics steps of (nearly) 1 / physics_rate inside dt.
  const int n = std::max(1, static_cast<int>(std::lround(dt * options_.physics_rate)));
  const double h = dt / n;
  bool slipping = false;
  for (int k = 0; k < n; ++k) {
    driveRobot(h);
    slipping = slipping || base_.left().slipping || base_.right().slipping;
    moveObstacles(h);
    impl_->dynamics.stepSimulation(btScalar(h), 0);  // exactly h
    time_ += h;
    readRobot();
    updateDoors(h);
    odometry_.update(h, measured_.w, base_.left().angle, base_.right().angle);
  }
  // Blocked: touching something while the tyres slip (pushing against it).
  reportContacts(slipping);
}

void BulletWorld::driveRobot(double dt) {
  btRigidBody& body = *impl_->robot;
  const Twist set = drive_.updateVelocity(dt);
  const auto wheel_set = base_.setpoints(set.v, set.w);
  const double c = std::cos(pose_(2)), s = std::sin(pose_(2));
  const btVector3 lin = body.getLinearVelocity();
  const double u = c * lin.x() + s * lin.y(), lat = -s * lin.x() + c * lin.y();
  const double w = body.getAngularVelocity().z();
  const BaseImpulse j = base_.step(dt, wheel_set[0], wheel_set[1], u, lat, w);
  body.applyCentralImpulse(btVector3(btScalar(c * j.forward - s * j.lateral), btScalar(s * j.forward + c * j.lateral), 0));
  body.applyTorqueImpulse(btVector3(0, 0, btScalar(j.yaw)));
}

void BulletWorld::readRobot() {
  const btRigidBody& body = *impl_->robot;
  const btTransform& t = body.getWorldTransform();
  btScalar yaw, pitch, roll;
  t.getBasis().getEulerZYX(yaw, pitch, roll);
  pose_ = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), mptp::wrapAngle(yaw));
  impl_->probe->setWorldTransform(planarTransform(pose_(0), pose_(1), 0.5 * options_.robot.height, pose_(2)));
  const btVector3 lin = body.getLinearVelocity();
  measured_.v = std::cos(pose_(2)) * lin.x() + std::sin(pose_(2)) * lin.y();
  measured_.w = body.getAngularVelocity().z();
}

void BulletWorld::moveObstacles(double dt) {
  const Eigen::Vector2d robot = pose_.head<2>();
  // A friction-limited velocity servo: traction μ·m·g at most, as a wheeled base.
  const double max_impulse = options_.base.friction * options_.obstacle_mass * options_.base.gravity * dt;
  for (auto& o : impl_->obstacles) {
    btRigidBody& body = *o.body;
    const btVector3 at = body.getWorldTransform().getOrigin();
    const Eigen::Vector2d pos(at.x(), at.y());
    Eigen::Vector2d want(0, 0);  // desired velocity [m/s]
    if (o.parked_left > 0.0) {
      o.parked_left -= dt;
    } else {
      const Eigen::Vector2d now = Impl::positionAt(o, o.s);
      // Held back (a closed door, a wall it was pushed to): it waits for its
      // body to catch up with its path point instead of being dragged on.
      const bool held = (now - pos).norm() > options_.obstacle_max_lag;
      const double s_next = o.s + (held ? 0.0 : o.direction * o.spec.speed * dt);
      const Eigen::Vector2d next = Impl::positionAt(o, s_next);
      const double keep = o.spec.radius + world_.robot().radius + options_.obstacle_clearance;
      const double d_next = (next - robot).norm();
      o.waiting = d_next < keep && d_next < (now - robot).norm();
      if (o.waiting) {
        // Yield; after obstacle_turn_back seconds give way by turning back.
        o.waited += dt;
        if (options_.obstacle_turn_back > 0.0 && o.waited >= options_.obstacle_turn_back) {
          o.direction = -o.direction;
          o.waited = 0.0;
        }
      } else {
        o.waited = 0.0;
        o.s = s_next;
      }
      // Toward the path point of its arc length: the path's velocity, and the
      // gap closed in about a tenth of a second.
      const Eigen::Vector2d target = Impl::positionAt(o, o.s);
      want = (o.waiting || held ? Eigen::Vector2d(0, 0) : Eigen::Vector2d((next - now) / dt)) + (target - pos) / 0.1;
    }
    const btVector3 v = body.getLinearVelocity();
    Eigen::Vector2d j = options_.obstacle_mass * (want - Eigen::Vector2d(v.x(), v.y()));
    if (j.norm() > max_impulse) j *= max_impulse / j.norm();
    body.applyCentralImpulse(btVector3(btScalar(j.x()), btScalar(j.y()), 0));
  }
}

void BulletWorld::reportContacts(bool blocked) {
  btCollisionObject* robot = impl_->probe.get();
  ClosestPerBody cb;
  cb.self = robot;
  cb.m_collisionFilterGroup = kGroupRobot;
  cb.m_collisionFilterMask = kMaskOthers;
  cb.m_closestDistanceThreshold = btScalar(options_.contact_tolerance);
  impl_->dynamics.contactTest(robot, cb);
  in_contact_ = false;
  for (const auto& kv : cb.hits) {
    if (kv.second.distance > options_.contact_tolerance) continue;
    const BodyInfo* info = infoOf(kv.first);
    ContactEvent e;
    e.time = time_;
    e.kind = info ? info->kind : BodyKind::kWall;
    e.other = info ? info->name : "";
    e.point_on_robot = kv.second.on_self;
    e.point_on_other = kv.second.on_other;
    e.normal = kv.second.normal;
    e.distance = kv.second.distance;
    e.blocked = blocked;
    contacts_.push_back(e);
    ++contact_count_;
    in_contact_ = true;
  }
}

std::vector<ContactEvent> BulletWorld::takeContacts() {
  std::vector<ContactEvent> out;
  out.swap(contacts_);
  return out;
}

bool BulletWorld::leafClear(size_t door) const {
  const Impl::DoorRt& d = impl_->doors[door];
  const world::Segment leaf = d.door.leaf();
  const double keep = 0.5 * world_.walls().thickness + 0.01;
  bool clear = world::pointSegmentDistance(pose_.head<2>(), leaf) > world_.robot().radius + keep;
  for (const auto& o : impl_->obstacles)
    clear = clear && world::pointSegmentDistance(Impl::bodyPosition(o), leaf) > o.spec.radius + keep;
  return clear;
}

void BulletWorld::openDoor(size_t door) {
  Impl::DoorRt& d = impl_->doors[door];
  if (d.in_world) impl_->dynamics.removeCollisionObject(d.leaf.get());
  d.in_world = false;
  d.open = true;
  d.far_time = 0.0;
}

void BulletWorld::updateDoors(double dt) {
  const DoorOptions& opt = options_.doors;
  // Doors treat every robot alike: ours and the others (an automatic door's
  // sensor sees any of them; a person opens for any robot waiting in front).
  std::vector<Impl::RobotNear>& robots = impl_->robots_near;  // reused: this runs every physics step
  robots.clear();
  robots.push_back({pose_.head<2>(), std::abs(measured_.v) <= opt.human_stop_speed &&
                                         std::abs(measured_.w) <= opt.human_stop_turn_rate});
  for (const auto& o : impl_->obstacles) {
    const btVector3 v = o.body->getLinearVelocity();
    robots.push_back({Impl::bodyPosition(o), std::hypot(v.x(), v.y()) <= opt.human_stop_speed});
  }
  for (size_t i = 0; i < impl_->doors.size(); ++i) {
    Impl::DoorRt& d = impl_->doors[i];
    if (!d.leaf) continue;
    double dist = std::numeric_limits<double>::infinity();  // nearest robot
    bool waiting_in_front = false;
    for (const Impl::RobotNear& r : robots) {
      const double e = (r.at - d.door.center).norm();
      dist = std::min(dist, e);
      waiting_in_front = waiting_in_front || (e <= opt.human_trigger_distance && r.stopped);
    }
    bool want_open = d.open;
    if (d.override_mode == DoorOverride::kForceOpen) {
      want_open = true;
    } else if (d.override_mode == DoorOverride::kForceClosed) {
      want_open = false;
    } else {
      const bool human = d.door.opening == world::Door::Opening::kHuman;
      // Opening.
      if (human) {
        d.waited = waiting_in_front ? d.waited + dt : 0.0;
        if (!d.open && d.waited >= opt.human_wait_time) want_open = true;
      } else {
        d.near_time = dist <= opt.auto_trigger_distance ? d.near_time + dt : 0.0;
        if (!d.open && d.near_time >= opt.auto_open_delay && dist <= opt.auto_trigger_distance)
          want_open = true;
      }
      // Closing.
      d.far_time = dist > opt.auto_close_distance ? d.far_time + dt : 0.0;
      const double close_delay = opt.auto_close_delay;
      if (d.open && (!human || opt.human_doors_close) && d.far_time >= close_delay)
        want_open = false;
    }
    if (want_open == d.open) continue;
    if (!want_open) {
      // Close only onto a clear doorway.
      if (!leafClear(i)) continue;
      impl_->dynamics.addCollisionObject(d.leaf.get(), kGroupDoor, kMaskStatic);
      d.in_world = true;
      d.open = false;
      d.waited = 0.0;
      d.near_time = 0.0;
    } else {
      openDoor(i);
    }
  }
}

RayHit BulletWorld::castRay(const Vec3& from, const Vec3& to) const {
  const btVector3 a = toBt(from), b = toBt(to);
  btCollisionWorld::ClosestRayResultCallback cb(a, b);
  cb.m_collisionFilterGroup = kGroupRay;
  cb.m_collisionFilterMask = kMaskOthers;
  impl_->dynamics.rayTest(a, b, cb);
  RayHit hit;
  if (!cb.hasHit()) return hit;
  hit.hit = true;
  hit.fraction = cb.m_closestHitFraction;
  hit.point = toEigen(cb.m_hitPointWorld);
  if (const BodyInfo* info = infoOf(cb.m_collisionObject)) {
    hit.kind = info->kind;
    hit.other = info->name;
  }
  return hit;
}

std::function<bool(const Vec3&, const Vec3&)> BulletWorld::lineOfSightTest(double tag_clearance) const {
  return [this, tag_clearance](const Vec3& from, const Vec3& to) {
    const Vec3 d = to - from;
    const double length = d.norm();
    if (length <= tag_clearance) return true;
    return rayFree(from, from + d * ((length - tag_clearance) / length));
  };
}

bool BulletWorld::rayFree(const Vec3& from, const Vec3& to) const {
  return !castRay(from, to).hit;
}

std::vector<Eigen::Vector2d> BulletWorld::scan(int rays, double fov, double range,
                                               double height) const {
  std::vector<Eigen::Vector2d> pts;
  if (rays <= 0 || !(range > 0.0)) return pts;
  const double c = std::cos(pose_(2)), s = std::sin(pose_(2));
  for (int i = 0; i < rays; ++i) {
    const double a = rays == 1 ? 0.0 : -0.5 * fov + fov * i / (rays - 1);
    const Vec3 from(pose_(0), pose_(1), height);
    const Vec3 to = from + range * Vec3(std::cos(pose_(2) + a), std::sin(pose_(2) + a), 0.0);
    const RayHit h = castRay(from, to);
    if (!h.hit) continue;
    const double dx = h.point.x() - pose_(0), dy = h.point.y() - pose_(1);
    pts.emplace_back(c * dx + s * dy, -s * dx + c * dy);
  }
  return pts;
}

std::vector<DoorStatus> BulletWorld::doorStates() const {
  std::vector<DoorStatus> out;
  for (const auto& d : impl_->doors)
    out.push_back(DoorStatus{d.door.name, d.door.opening, d.open, d.override_mode, d.waited});
  return out;
}

Result<bool> BulletWorld::doorOpen(const std::string& name) const {
  for (const auto& d : impl_->doors)
    if (d.door.name == name) return d.open;
  return Status::notFound("no door named '" + name + "'");
}

Status BulletWorld::setDoorOverride(const std::string& name, DoorOverride mode) {
  for (auto& d : impl_->doors) {
    if (d.door.name != name) continue;
    if (!d.leaf && mode == DoorOverride::kForceClosed)
      return Status::inputError("door '" + name + "' is an open doorway without a leaf");
    d.override_mode = mode;
    updateDoors(0.0);
    return Status::ok();
  }
  return Status::notFound("no door named '" + name + "'");
}

world::DoorState BulletWorld::doorState() const {
  world::DoorState s;
  s.human_doors_open = false;
  for (const auto& d : impl_->doors)
    if (d.open) s.open.insert(d.door.name);
  return s;
}

std::vector<ObstacleStatus> BulletWorld::obstacleStates() const {
  std::vector<ObstacleStatus> out;
  for (const auto& o : impl_->obstacles)
    out.push_back(ObstacleStatus{o.spec.name, Impl::bodyPosition(o), o.spec.radius, o.s, o.waiting});
  return out;
}

int BulletWorld::wallBoxCount() const { return impl_->wall_boxes; }

}  // namespace sim
}  // namespace mptp
