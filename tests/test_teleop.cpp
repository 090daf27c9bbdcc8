// Teleoperation (navigation/teleop.hpp) on a drawn costmap with a kinematic
// base: commands clamped and held for the timeout only, a drive toward a
// wall stopped short of it with the turn kept, a base touching a wall free
// to back away, non-finite commands dropped.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "aimbot/stack/costmap/layers.hpp"
#include "aimbot/stack/navigation/teleop.hpp"

namespace aimbot::stack::navigation {
namespace {

// A 6 x 4 m room at 5 cm, walls on its border, inflated as the robot's.
costmap::Costmap room() {
  costmap::GridFrame f;
  f.width = 120;
  f.height = 80;
  f.resolution_m = 0.05;
  costmap::Costmap raw(f, costmap::kFreeSpace), inflated;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c)
      if (c == 0 || r == 0 || c == f.width - 1 || r == f.height - 1) raw.at(c, r) = costmap::kLethalObstacle;
  costmap::Inflator({0.30, 0.80, 4.0}).inflate(raw, inflated);
  return inflated;
}

// Drives a base that does what it is told for `seconds` of 20 Hz steps,
// one remote command every `command_every_s` until `commands_until_s`.
struct Drive {
  hal::Pose2 pose;
  double blocked_s = 0.0, max_v = 0.0;
};
Drive drive(Teleop& t, const costmap::Costmap& map, hal::Pose2 start, const hal::Twist2& cmd, double commands_until_s, double seconds) {
  Drive d{start};
  const double dt = 0.05;
  for (double now = 0.0; now < seconds; now += dt) {
    if (now < commands_until_s) t.command(cmd, now);
    const TeleopStep s = t.step(now, d.pose, map);
    d.blocked_s += s.blocked ? dt : 0.0;
    d.max_v = std::max(d.max_v, std::abs(s.command.linear_mps));
    d.pose.x_m += s.command.linear_mps * dt * std::cos(d.pose.yaw_rad);
    d.pose.y_m += s.command.linear_mps * dt * std::sin(d.pose.yaw_rad);
    d.pose.yaw_rad += s.command.angular_radps * dt;
  }
  return d;
}

TEST(Teleop, CommandsAreClampedAndHoldOnlyForTheTimeout) {
  Teleop t;
  const costmap::Costmap map = room();
  t.command({2.0, -5.0}, 0.0);
  const TeleopStep s = t.step(0.01, {1.5, 2.0, 0.0}, map);
  EXPECT_DOUBLE_EQ(s.command.linear_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.command.angular_radps, -1.0);
  EXPECT_FALSE(s.blocked);
  EXPECT_TRUE(t.active(0.49));
  EXPECT_FALSE(t.active(0.5));
  const TeleopStep later = t.step(0.6, {1.5, 2.0, 0.0}, map);  // the link went quiet: stop
  EXPECT_EQ(later.command.linear_mps, 0.0);
  EXPECT_EQ(later.command.angular_radps, 0.0);
  // Commands 1 s long at 0.3 m/s move the base 0.3 m, then it stands.
  Teleop u;
  const Drive d = drive(u, map, {1.5, 2.0, 0.0}, {0.3, 0.0}, 1.0, 3.0);
  EXPECT_NEAR(d.pose.x_m, 1.5 + 0.3 + 0.3 * 0.5, 0.02);  // the last command holds its 0.5 s
  t.release();
  EXPECT_FALSE(t.active(0.1));
}

TEST(Teleop, ADriveIntoAWallStopsShortAndKeepsTheTurn) {
  Teleop t;
  const costmap::Costmap map = room();
  // Full speed at the east wall (inner face at x = 5.95 m) for 20 s.
  const Drive d = drive(t, map, {3.0, 2.0, 0.0}, {0.5, 0.0}, 20.0, 20.0);
  EXPECT_GT(d.blocked_s, 10.0);
  EXPECT_LT(d.pose.x_m, 5.95 - 0.30) << "the body (0.30 m inscribed radius) reached the wall";
  EXPECT_GT(d.pose.x_m, 4.5) << "stopped far too early";
  // The turn part of a refused command still turns the base.
  t.command({0.5, 0.1}, 20.0);
  const TeleopStep turn = t.step(20.01, d.pose, map);
  EXPECT_TRUE(turn.blocked);
  EXPECT_EQ(turn.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(turn.command.angular_radps, 0.1);
  // Turned away from the wall, the same speed is allowed again.
  t.command({0.5, 0.0}, 20.1);
  EXPECT_FALSE(t.step(20.1, {d.pose.x_m, d.pose.y_m, M_PI}, map).blocked);
  EXPECT_GT(t.blocked_steps(), 0u);
}

TEST(Teleop, ABaseTouchingAWallMayBackAwayAndNonFiniteCommandsAreDropped) {
  Teleop t;
  const costmap::Costmap map = room();
  const hal::Pose2 touching{5.95 - 0.25, 2.0, 0.0};  // inside the inscribed band
  t.command({-0.2, 0.0}, 0.0);
  const TeleopStep back = t.step(0.0, touching, map);
  EXPECT_FALSE(back.blocked);
  EXPECT_DOUBLE_EQ(back.command.linear_mps, -0.2);
  t.command({0.2, 0.0}, 0.1);
  EXPECT_TRUE(t.step(0.1, touching, map).blocked);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.command({nan, 0.0}, 0.2);
  t.command({0.1, std::numeric_limits<double>::infinity()}, 0.2);
  EXPECT_EQ(t.dropped(), 2u);
  EXPECT_EQ(t.commands(), 2u);
}

}  // namespace
}  // namespace aimbot::stack::navigation
