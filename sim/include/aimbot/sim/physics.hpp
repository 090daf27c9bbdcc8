// Rigid-body dynamics of the base (Bullet): a planar rigid body moved by its
// two wheels, colliding with the world's collision shapes and with moving
// obstacles. The Bullet types stay in physics.cpp.
//
// Wheel model: the motors turn the wheels at the commanded speeds (these are
// what the encoders count); the ground moves the body by the wheel speeds
// times (1 + slip) with slip a Gauss-Markov process per wheel, and by a
// systematic error (right wheel radius scale, track scale) as in Borenstein's
// UMBmark model of misaligned/unequal wheels. Against a wall the body stops
// and the wheels keep turning (they slip), as on the real robot.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/rng.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/world.hpp"

namespace aimbot::sim {

// The simulated floor and wheels. The base's limits and encoder resolution
// are robot facts (hal::RobotDescription), not simulator settings.
struct DriveConfig {
  double slip_std = 0.01;           // stationary std of the per-wheel slip fraction
  double slip_tau_s = 1.0;          // its correlation time
  double right_wheel_radius_scale = 1.0;  // true / nominal
  double track_scale = 1.0;               // true / nominal
};

// An obstacle that walks along waypoints (ping-pong) at a constant speed.
// A person (`yields`) waits while its next half second of walking would
// bring it within `yield_gap_m` of the robot's body, as people do, and turns
// back after waiting `yield_patience_s`; a machine does not yield.
struct MovingObstacle {
  ObstacleShape shape;
  std::vector<Eigen::Vector2d> waypoints_m;
  double speed_mps = 0.5;
  bool yields = true;
  double yield_gap_m = 0.15;
  double yield_patience_s = 3.0;
  // Present only over [appear_s, leave_s) of simulated time (a person who
  // steps into a doorway, a door that shuts); elsewhere it is out of the world.
  double appear_s = 0.0;
  double leave_s = std::numeric_limits<double>::infinity();
};

// Where a moving obstacle is after walking for walk_s (a pure function, so
// sensors and physics agree without sharing state; the simulator keeps each
// obstacle's walking time, which stands still while it yields).
Eigen::Vector2d obstacle_position(const MovingObstacle& obstacle, double walk_s);

class BaseDynamics {
 public:
  BaseDynamics(const World& world, const hal::RobotDescription& robot, const DriveConfig& drive,
               const hal::Pose2& start, const std::vector<MovingObstacle>& obstacles, double overhang_above_m = 1e9);
  ~BaseDynamics();
  BaseDynamics(const BaseDynamics&) = delete;
  BaseDynamics& operator=(const BaseDynamics&) = delete;

  // Advances by dt with the wheels turning at the given speeds (rad/s);
  // obstacles move to `obstacle_positions_m` (one per obstacle).
  void step(double dt_s, double t_end_s, double left_wheel_radps, double right_wheel_radps, Rng& rng,
            const std::vector<Eigen::Vector2d>& obstacle_positions_m);

  hal::Pose2 pose() const;
  // Puts the body at `pose` at rest (a kidnapping in a test harness).
  void teleport(const hal::Pose2& pose);
  // Body-frame twist (vx, vy, wz) over the last step, from the body's motion.
  Eigen::Vector3d body_velocity() const { return body_velocity_; }
  int collision_count() const { return collisions_; }
  // Collisions with overhangs: static shapes entirely above `overhang_above_m`
  // (given at construction: the LiDAR's plane), such as table tops.
  int overhang_collision_count() const { return overhang_collisions_; }
  bool in_contact() const { return in_contact_; }
  // The counts of a run this one continues (Simulator::resume).
  void restore_counts(int collisions, int overhang_collisions, double contact_time_s) {
    collisions_ = collisions;
    overhang_collisions_ = overhang_collisions;
    contact_time_s_ = contact_time_s;
  }
  double contact_time_s() const { return contact_time_s_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  hal::RobotDescription robot_;
  DriveConfig drive_;
  std::vector<MovingObstacle> obstacles_;
  double slip_left_ = 0.0, slip_right_ = 0.0;
  Eigen::Vector3d body_velocity_ = Eigen::Vector3d::Zero();
  int collisions_ = 0, overhang_collisions_ = 0;
  bool in_contact_ = false, in_overhang_contact_ = false;
  double last_overhang_contact_s_ = -1e9;
  double contact_time_s_ = 0.0;
  double last_contact_s_ = -1e9;
};

}  // namespace aimbot::sim
