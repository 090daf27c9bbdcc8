// Remote velocity commands (teleoperation, e.g. ROS 2's cmd_vel) made safe
// for the base, the way a twist mux and a collision monitor would in Nav2:
//  - each command is clamped to the controller's speed limits and holds for
//    timeout_s; with none newer the base stops (a dropped link never leaves
//    it driving);
//  - a forward or backward motion whose path over the stopping distance
//    (plus lookahead_s of travel) reaches a cell of the local costmap at or
//    above kInscribedObstacle is refused: its linear part is zeroed, its
//    turn kept, so the operator can turn away. A base already within the
//    inscribed band may only move so that it ends on a cheaper cell (back
//    away). Cells without information do not block (the local costmap
//    knows only what its sensors saw).
// Frames: the base's pose and the costmap in the odom frame. Units: m, s,
// rad. Non-finite commands are dropped and counted.
#pragma once

#include <cstddef>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::navigation {

struct TeleopOptions {
  double timeout_s = 0.5;
  double max_linear_mps = 0.5;
  double max_angular_radps = 1.0;
  double max_linear_decel_mps2 = 0.8;  // for the stopping distance
  double lookahead_s = 0.5;            // of travel beyond it
};

struct TeleopStep {
  hal::Twist2 command;   // what to send the base now
  bool blocked = false;  // the linear part was refused
};

class Teleop {
 public:
  explicit Teleop(TeleopOptions options = {}) : options_(options) {}

  // The latest remote command, received at `now`.
  void command(const hal::Twist2& twist, hal::Stamp now);
  // A command is holding (received less than timeout_s ago).
  bool active(hal::Stamp now) const { return received_ && now - received_s_ < options_.timeout_s; }
  // The hold ends now.
  void release() { received_ = false; }
  TeleopStep step(hal::Stamp now, const hal::Pose2& T_odom_base, const costmap::Costmap& local_inflated);

  std::size_t commands() const { return commands_; }
  std::size_t dropped() const { return dropped_; }
  std::size_t blocked_steps() const { return blocked_steps_; }

 private:
  TeleopOptions options_;
  hal::Twist2 twist_;
  hal::Stamp received_s_ = 0.0;
  bool received_ = false;
  std::size_t commands_ = 0, dropped_ = 0, blocked_steps_ = 0;
};

}  // namespace aimbot::stack::navigation
