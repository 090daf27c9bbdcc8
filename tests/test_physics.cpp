// Base dynamics: encoders against true travel, walls stop the robot and count
// a collision, systematic wheel errors make odometry drift.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/wheel_odometry.hpp"
#include "test_util.hpp"

namespace aimbot::sim {
namespace {

struct Fixture {
  World world;
  hal::RobotDescription robot;
};

Fixture make(const std::string& extra_models = "") {
  const std::string dir = test::temp_dir("world");
  return {load_world(test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models() + extra_models))),
          hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf")};
}

SimConfig ideal() {
  SimConfig c;
  c.drive.slip_std = 0.0;
  c.camera.enabled = false;
  return c;
}

TEST(Physics, EncoderTicksIntegrateToTheTrueWheelTravel) {
  const Fixture f = make();
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{2, 2, 0.3});
  stack::WheelOdometry odo({f.robot.wheel_radius_m, f.robot.track_m, 4000});
  odo.update(s.drive_base().ticks());
  s.drive_base().command({0.4, 0.25});  // an arc
  for (int i = 0; i < 5000; ++i) {  // 10 s
    s.step();
    if (i % 10 == 0) odo.update(s.drive_base().ticks());
  }
  odo.update(s.drive_base().ticks());
  const hal::Pose2 p = s.true_pose();
  EXPECT_NEAR(s.true_distance_m(), odo.distance_m(), 0.005);
  // Odometry starts at the odom origin: compare the relative motion.
  const double c = std::cos(0.3), sn = std::sin(0.3);
  const double dx = p.x_m - 2, dy = p.y_m - 2;
  EXPECT_NEAR(odo.pose().x_m, c * dx + sn * dy, 0.01);
  EXPECT_NEAR(odo.pose().y_m, -sn * dx + c * dy, 0.01);
  EXPECT_NEAR(std::remainder(odo.pose().yaw_rad - (p.yaw_rad - 0.3), 2 * M_PI), 0.0, 0.005);
  EXPECT_GT(s.true_distance_m(), 3.5);
  EXPECT_EQ(s.collisions(), 0);
}

TEST(Physics, DrivingIntoAWallStopsAtItAndCountsOneCollision) {
  const Fixture f = make();
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{8, 4, 0});  // east wall at x = 10
  s.drive_base().command({0.5, 0});
  for (int i = 0; i < 5000; ++i) s.step();  // 10 s: would be 5 m without the wall
  const double x = s.true_pose().x_m;
  EXPECT_LT(x, 10.0 - f.robot.body_radius_m + 0.02);
  EXPECT_GT(x, 10.0 - f.robot.body_radius_m - 0.05);
  EXPECT_EQ(s.collisions(), 1);
  EXPECT_GT(s.contact_time_s(), 5.0);
  // The wheels kept turning: the encoders show slip, which odometry cannot know.
  const double travel = s.drive_base().ticks().left * 2 * M_PI * f.robot.wheel_radius_m / 4000.0;
  EXPECT_GT(travel, 4.0);
}

TEST(Physics, TableTopHitsTheMastEvenThoughLegsAreApart) {
  // A 2 m wide table top at 0.72-0.76 m on legs far apart: the LiDAR (0.30 m)
  // sees only legs; the robot body (1.1 m) hits the top.
  const std::string top = test::sdf_box("table_top", 6, 4, 0.74, 1.0, 2.0, 0.04);
  const Fixture f = make(top);
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{3, 4, 0});
  s.drive_base().command({0.5, 0});
  for (int i = 0; i < 5000; ++i) s.step();
  EXPECT_EQ(s.collisions(), 1);
  EXPECT_LT(s.true_pose().x_m, 5.5 - f.robot.body_radius_m + 0.02);
}

TEST(Physics, UnequalWheelsMakeOdometryHeadingDrift) {
  const Fixture f = make();
  SimConfig cfg = ideal();
  cfg.drive.right_wheel_radius_scale = 1.01;
  Simulator s(f.world, f.robot, cfg, hal::Pose2{1, 4, 0});
  s.drive_base().command({0.5, 0});
  for (int i = 0; i < 5000; ++i) s.step();
  // Odometry believes straight (equal wheel speeds); the truth curved left.
  EXPECT_GT(s.true_pose().yaw_rad, 0.05);
}

TEST(PanTilt, MovesAtServoSpeedAndClampsToLimits) {
  const Fixture f = make();
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{5, 4, 0});
  s.pan_tilt().command(M_PI, 0.0);  // beyond +90 degrees: clamped
  int steps = 0;
  while (s.pan_tilt().state().moving && steps < 10000) { s.step(); ++steps; }
  EXPECT_NEAR(s.pan_tilt().state().pan_rad, M_PI / 2, 1e-7);  // the URDF limit has 8 digits
  // 90 degrees at 0.21 s per 60 degrees = 0.315 s.
  EXPECT_NEAR(steps * s.dt_s(), 0.315, 0.01);
}

}  // namespace
}  // namespace aimbot::sim

namespace aimbot::sim {
namespace {

TEST(Physics, AWalkingObstacleThatRunsIntoTheRobotCountsACollisionAndIsSeen) {
  const Fixture f = make();
  MovingObstacle person;
  person.waypoints_m = {Eigen::Vector2d(5.0, 7.0), Eigen::Vector2d(5.0, 1.0)};
  person.speed_mps = 0.5;
  person.yields = false;  // a machine: it does not wait for the robot
  SimConfig cfg = ideal();
  cfg.lidar.noise_std_m = 0.0;
  cfg.lidar.dropout_prob = 0.0;
  cfg.lidar.max_range_prob = 0.0;
  Simulator s(f.world, f.robot, cfg, hal::Pose2{5.0, 4.0, M_PI / 2}, {person});  // robot stands in its path
  // At t = 0 the person (r 0.25) is 3 m ahead; the laser sits 0.2 m ahead of the base.
  auto scan = s.laser().take_scan();
  ASSERT_TRUE(scan.has_value());
  const std::size_t centre = scan->ranges_m.size() / 2;
  EXPECT_NEAR(scan->ranges_m[centre], 7.0 - 0.25 - 4.2, 0.01);
  for (int i = 0; i < 5000; ++i) s.step();  // 10 s: it walks into the robot
  EXPECT_GE(s.collisions(), 1);
}

TEST(Physics, APersonWaitsForAStandingRobotAndWalksOnWhenItLeaves) {
  const Fixture f = make();
  MovingObstacle person;
  person.waypoints_m = {Eigen::Vector2d(5.0, 7.0), Eigen::Vector2d(5.0, 1.0)};
  person.speed_mps = 0.5;  // yields by default
  person.yield_patience_s = 100.0;
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{5.0, 4.0, 0.0}, {person});
  for (int i = 0; i < 5000; ++i) s.step();  // 10 s in its path
  EXPECT_EQ(s.collisions(), 0);
  const double waiting_y = s.obstacle_positions()[0].y();
  EXPECT_GT(waiting_y, 4.0 + 0.3 + 0.25) << "it stopped short of the robot";
  // The robot drives out of the way (+x); the person walks on past y = 4.
  double lowest_y = waiting_y;
  for (int i = 0; i < 3000; ++i) {
    s.drive_base().command({s.true_pose().x_m < 6.5 ? 0.4 : 0.0, 0.0});
    s.step();
    lowest_y = std::min(lowest_y, s.obstacle_positions()[0].y());
  }
  EXPECT_EQ(s.collisions(), 0);
  EXPECT_LT(lowest_y, 3.0) << "it walked on";
  // With the default patience it turns back instead of waiting for ever.
  MovingObstacle impatient = person;
  impatient.yield_patience_s = 3.0;
  Simulator t(f.world, f.robot, ideal(), hal::Pose2{5.0, 4.0, 0.0}, {impatient});
  double highest_y = 0.0;
  for (int i = 0; i < 5000; ++i) {
    t.step();
    if (t.time() > 6.0) highest_y = std::max(highest_y, t.obstacle_positions()[0].y());
  }
  EXPECT_EQ(t.collisions(), 0);
  EXPECT_GT(highest_y, 6.0) << "it walked back north";
}

TEST(Simulator, InterfacesHandTheStackEveryRole) {
  const Fixture f = make();
  Simulator s(f.world, f.robot, ideal(), hal::Pose2{5, 4, 0});
  const hal::RobotInterfaces io = s.interfaces();
  EXPECT_TRUE(io.clock && io.drive && io.laser && io.imu && io.pan_tilt);
  EXPECT_EQ(io.camera, nullptr);  // disabled in this config
  s.step();
  EXPECT_DOUBLE_EQ(io.clock->now(), s.dt_s());
}

}  // namespace
}  // namespace aimbot::sim
