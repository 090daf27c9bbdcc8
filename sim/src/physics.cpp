// Bullet adapter. The base is a dynamic cylinder restricted to the plane
// (linear factor x,y; angular factor z). Each step we set the velocity the
// wheels ask for and let Bullet's contact solver stop it at walls; a contact
// beginning after a step without one counts as one collision.
#include "aimbot/sim/physics.hpp"

#include <cmath>

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/mesh.hpp"

namespace aimbot::sim {

Eigen::Vector2d obstacle_position(const MovingObstacle& o, double walk_s) {
  if (o.waypoints_m.size() < 2 || o.speed_mps <= 0.0) return o.waypoints_m.empty() ? Eigen::Vector2d::Zero() : o.waypoints_m[0];
  double total = 0.0;
  for (std::size_t i = 1; i < o.waypoints_m.size(); ++i) total += (o.waypoints_m[i] - o.waypoints_m[i - 1]).norm();
  if (total <= 0.0) return o.waypoints_m[0];
  // Ping-pong along the polyline (a walking time below zero walks it backwards).
  double s = std::fmod(o.speed_mps * walk_s, 2.0 * total);
  if (s < 0.0) s += 2.0 * total;
  if (s > total) s = 2.0 * total - s;
  for (std::size_t i = 1; i < o.waypoints_m.size(); ++i) {
    const double len = (o.waypoints_m[i] - o.waypoints_m[i - 1]).norm();
    if (s <= len && len > 0.0) return o.waypoints_m[i - 1] + (o.waypoints_m[i] - o.waypoints_m[i - 1]) * (s / len);
    s -= len;
  }
  return o.waypoints_m.back();
}

struct BaseDynamics::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::unique_ptr<btRigidBody>> obstacle_bodies;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::unique_ptr<btRigidBody> robot;
  double body_center_z = 0.55;

  ~Impl() {
    if (robot) world.removeRigidBody(robot.get());
    for (auto& b : obstacle_bodies) world.removeRigidBody(b.get());
    for (auto& s : statics) world.removeCollisionObject(s.get());
  }
};

namespace {

btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(T.translation().x(), T.translation().y(), T.translation().z()));
}

double top_z(const Shape& s) {
  const TriangleMesh m = shape_mesh(s);
  double z = -1e9;
  for (const auto& v : m.vertices) z = std::max(z, static_cast<double>(v.z()));
  return z;
}

double bottom_z(const Shape& s) {
  const TriangleMesh m = shape_mesh(s);
  double z = 1e9;
  for (const auto& v : m.vertices) z = std::min(z, static_cast<double>(v.z()));
  return z;
}

constexpr int kOverhangTag = 1;  // btCollisionObject user index of overhangs

}  // namespace

BaseDynamics::BaseDynamics(const World& world, const hal::RobotDescription& robot, const DriveConfig& drive,
                           const hal::Pose2& start, const std::vector<MovingObstacle>& obstacles, double overhang_above_m)
    : impl_(std::make_unique<Impl>()), robot_(robot), drive_(drive), obstacles_(obstacles) {
  auto& w = impl_->world;
  w.setGravity(btVector3(0, 0, 0));  // planar base: gravity only presses it on the floor
  for (const Shape& s : world.collisions) {
    // The floor touches the body everywhere; planar motion makes it redundant.
    if (top_z(s) <= 0.02) continue;
    std::unique_ptr<btCollisionShape> shape;
    Eigen::Isometry3d T = s.T_world_shape;
    switch (s.kind) {
      case ShapeKind::kBox: shape = std::make_unique<btBoxShape>(btVector3(0.5 * s.box_size_m.x(), 0.5 * s.box_size_m.y(), 0.5 * s.box_size_m.z())); break;
      case ShapeKind::kCylinder: shape = std::make_unique<btCylinderShapeZ>(btVector3(s.cylinder_radius_m, s.cylinder_radius_m, 0.5 * s.cylinder_length_m)); break;
      case ShapeKind::kMesh: {
        auto tm = std::make_unique<btTriangleMesh>();
        const TriangleMesh m = shape_mesh(s);  // world coordinates
        for (const auto& t : m.triangles) {
          const auto& a = m.vertices[t[0]]; const auto& b = m.vertices[t[1]]; const auto& c = m.vertices[t[2]];
          tm->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()), btVector3(c.x(), c.y(), c.z()));
        }
        shape = std::make_unique<btBvhTriangleMeshShape>(tm.get(), true);
        impl_->meshes.push_back(std::move(tm));
        T = Eigen::Isometry3d::Identity();
        break;
      }
    }
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    obj->setWorldTransform(to_bt(T));
    if (bottom_z(s) > overhang_above_m) obj->setUserIndex(kOverhangTag);
    w.addCollisionObject(obj.get());
    impl_->shapes.push_back(std::move(shape));
    impl_->statics.push_back(std::move(obj));
  }
  for (const MovingObstacle& o : obstacles_) {
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(o.shape.radius_m, o.shape.radius_m, 0.5 * o.shape.height_m));
    const Eigen::Vector2d p = obstacle_position(o, 0.0);
    auto ms = std::make_unique<btDefaultMotionState>(btTransform(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), 0.5 * o.shape.height_m)));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, ms.get(), shape.get());
    auto body = std::make_unique<btRigidBody>(info);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
    w.addRigidBody(body.get());
    impl_->shapes.push_back(std::move(shape));
    impl_->motion_states.push_back(std::move(ms));
    impl_->obstacle_bodies.push_back(std::move(body));
  }
  // Robot: a cylinder lifted 2 cm off the floor so only real obstacles touch it.
  const double height = robot.body_height_m - 0.02;
  impl_->body_center_z = robot.body_center_z_m + 0.01;
  auto body_shape = std::make_unique<btCylinderShapeZ>(btVector3(robot.body_radius_m, robot.body_radius_m, 0.5 * height));
  btVector3 inertia;
  const double mass_kg = 40.0;
  body_shape->calculateLocalInertia(mass_kg, inertia);
  auto ms = std::make_unique<btDefaultMotionState>(btTransform(btQuaternion(btVector3(0, 0, 1), start.yaw_rad),
                                                               btVector3(start.x_m, start.y_m, impl_->body_center_z)));
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, ms.get(), body_shape.get(), inertia);
  info.m_friction = 0.0;  // sliding along a wall instead of sticking to it
  impl_->robot = std::make_unique<btRigidBody>(info);
  impl_->robot->setLinearFactor(btVector3(1, 1, 0));
  impl_->robot->setAngularFactor(btVector3(0, 0, 1));
  impl_->robot->setActivationState(DISABLE_DEACTIVATION);
  w.addRigidBody(impl_->robot.get());
  impl_->shapes.push_back(std::move(body_shape));
  impl_->motion_states.push_back(std::move(ms));
}

BaseDynamics::~BaseDynamics() = default;

hal::Pose2 BaseDynamics::pose() const {
  const btTransform& T = impl_->robot->getWorldTransform();
  btScalar yaw, pitch, roll;
  T.getBasis().getEulerZYX(yaw, pitch, roll);
  return hal::Pose2{T.getOrigin().x(), T.getOrigin().y(), yaw};
}

void BaseDynamics::teleport(const hal::Pose2& p) {
  const btTransform T(btQuaternion(btVector3(0, 0, 1), p.yaw_rad), btVector3(p.x_m, p.y_m, impl_->body_center_z));
  impl_->robot->setWorldTransform(T);
  impl_->robot->getMotionState()->setWorldTransform(T);
  impl_->robot->setLinearVelocity(btVector3(0, 0, 0));
  impl_->robot->setAngularVelocity(btVector3(0, 0, 0));
  body_velocity_.setZero();
}

void BaseDynamics::step(double dt_s, double t_end_s, double left_wheel_radps, double right_wheel_radps, Rng& rng,
                        const std::vector<Eigen::Vector2d>& obstacle_positions_m) {
  // Slip: first-order Gauss-Markov so it wanders slowly like real floors.
  const double a = std::exp(-dt_s / drive_.slip_tau_s);
  const double b = drive_.slip_std * std::sqrt(1.0 - a * a);
  slip_left_ = a * slip_left_ + b * rng.normal();
  slip_right_ = a * slip_right_ + b * rng.normal();
  const double r = robot_.wheel_radius_m;
  const double v_left = left_wheel_radps * r * (1.0 + slip_left_);
  const double v_right = right_wheel_radps * r * drive_.right_wheel_radius_scale * (1.0 + slip_right_);
  const double v = 0.5 * (v_left + v_right);
  const double wz = (v_right - v_left) / (robot_.track_m * drive_.track_scale);

  const hal::Pose2 before = pose();
  impl_->robot->setLinearVelocity(btVector3(v * std::cos(before.yaw_rad), v * std::sin(before.yaw_rad), 0));
  impl_->robot->setAngularVelocity(btVector3(0, 0, wz));
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Eigen::Vector2d& p = obstacle_positions_m[i];
    const btTransform T(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), 0.5 * obstacles_[i].shape.height_m));
    btRigidBody& body = *impl_->obstacle_bodies[i];
    // A jump (an obstacle that appears or leaves) is a teleport, not a
    // motion: Bullet would derive a kinematic velocity of km/s from it and
    // fling whatever it touches. Same start and end: zero velocity.
    if ((body.getWorldTransform().getOrigin() - T.getOrigin()).length() > 0.5) body.setInterpolationWorldTransform(T);
    impl_->motion_states[i]->setWorldTransform(T);
    body.setWorldTransform(T);
  }
  impl_->world.stepSimulation(dt_s, 0, dt_s);

  // Keep the body on the floor plane exactly (the solver can nudge z).
  btTransform T = impl_->robot->getWorldTransform();
  T.getOrigin().setZ(impl_->body_center_z);
  impl_->robot->setWorldTransform(T);

  const hal::Pose2 after = pose();
  const double dx = after.x_m - before.x_m, dy = after.y_m - before.y_m;
  const double c = std::cos(before.yaw_rad), s = std::sin(before.yaw_rad);
  body_velocity_ = Eigen::Vector3d((c * dx + s * dy) / dt_s, (-s * dx + c * dy) / dt_s,
                                   std::remainder(after.yaw_rad - before.yaw_rad, 2.0 * M_PI) / dt_s);

  bool contact = false, overhang = false;
  btDispatcher* d = impl_->world.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    if (m->getBody0() != impl_->robot.get() && m->getBody1() != impl_->robot.get()) continue;
    const btCollisionObject* other = m->getBody0() == impl_->robot.get() ? m->getBody1() : m->getBody0();
    for (int k = 0; k < m->getNumContacts(); ++k) {
      if (m->getContactPoint(k).getDistance() >= 0.001f) continue;
      contact = true;
      if (other->getUserIndex() == kOverhangTag) overhang = true;
    }
  }
  if (overhang && !in_overhang_contact_ && t_end_s - last_overhang_contact_s_ >= 0.25) ++overhang_collisions_;
  if (overhang) last_overhang_contact_s_ = t_end_s;
  in_overhang_contact_ = overhang;
  // A contact that starts 0.25 s or more after the last one is a new
  // collision; shorter gaps are the solver chattering against one wall.
  if (contact && !in_contact_ && t_end_s - last_contact_s_ >= 0.25) ++collisions_;
  if (contact) {
    contact_time_s_ += dt_s;
    last_contact_s_ = t_end_s;
  }
  in_contact_ = contact;
}

}  // namespace aimbot::sim
