// The robot program behind the HAL seam: the same object drives the
// simulated robot to a goal on its own estimates, and maps a recorded log
// through the replay backend, without a line of it knowing which it has.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/robot_config_yaml.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "scripted_harness.hpp"
#include "test_util.hpp"

namespace aimbot {
namespace {

struct Room {
  sim::World world;
  hal::RobotDescription robot;
};

Room room_with_box(const std::string& dir) {
  const std::string sdf = test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models() + test::sdf_box("box", 5, 4, 0.5, 1.0, 3.0, 1.0)));
  return {sim::load_world(sdf), hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf")};
}

TEST(RobotProgram, DrivesTheSimulatedRobotToAGoalOnItsOwnEstimates) {
  const Room r = room_with_box(test::temp_dir("drive"));
  sim::SimConfig config;
  config.camera_rate_hz = 2.0;
  const hal::Pose2 start{2.0, 4.0, 0.0};
  sim::Simulator sim(r.world, r.robot, config, start);
  const hal::OccupancyGrid map = sim::occupancy_slice(sim.scene(), r.robot.T_footprint_laser().translation().z(), 0.05);
  stack::robot::RobotConfig cfg;
  cfg.localization.mode = stack::robot::LocalizationMode::kAmcl;
  cfg.localization.initial_pose = start;
  stack::robot::RobotProgram program(sim.interfaces(), r.robot, cfg, map);
  // Behind the box: the robot has to go around it.
  program.navigate_to({{8.0, 4.0, M_PI}, true});
  while (sim.time() < 90.0 && program.navigation_status() == stack::navigation::NavStatus::kActive) {
    sim.advance();
    program.tick();
  }
  ASSERT_EQ(program.navigation_status(), stack::navigation::NavStatus::kSucceeded) << program.navigation_message();
  const hal::Pose2 truth = sim.true_pose();
  // Its own estimate is at the goal; the truth within AMCL's error of it.
  const hal::Pose2 est = program.T_map_base();
  EXPECT_LT(std::hypot(est.x_m - 8.0, est.y_m - 4.0), 0.035);
  EXPECT_LT(std::hypot(truth.x_m - 8.0, truth.y_m - 4.0), 0.10)
      << "estimate (" << est.x_m << ", " << est.y_m << ") truth (" << truth.x_m << ", " << truth.y_m << ")";
  EXPECT_LT(std::abs(std::remainder(truth.yaw_rad - M_PI, 2 * M_PI)), 0.06);
  EXPECT_EQ(sim.collisions(), 0);
  EXPECT_GT(sim.true_distance_m(), 6.0 + 1.0) << "it went around the box";
}

TEST(RobotProgram, TeleopDrivesTheBaseAndStopsItShortOfAnObstacle) {
  const Room r = room_with_box(test::temp_dir("teleop"));
  sim::SimConfig config;
  config.camera_rate_hz = 0.0;
  const hal::Pose2 start{2.0, 4.0, 0.0};
  sim::Simulator sim(r.world, r.robot, config, start);
  stack::robot::RobotConfig cfg;
  cfg.localization.mode = stack::robot::LocalizationMode::kSlam;
  stack::robot::RobotProgram program(sim.interfaces(), r.robot, cfg);
  // An operator holds "forward 0.4 m/s" at the box (its face at x = 4.5 m)
  // for 15 s, one command every 0.1 s, then lets go.
  double next_command_s = 0.0;
  while (sim.time() < 20.0) {
    if (sim.time() < 15.0 && sim.time() >= next_command_s) {
      program.teleop({0.4, 0.0});
      next_command_s += 0.1;
    }
    sim.advance();
    program.tick();
  }
  const hal::Pose2 truth = sim.true_pose();
  EXPECT_EQ(sim.collisions(), 0);
  EXPECT_GT(truth.x_m, 3.5) << "it drove";
  EXPECT_LT(truth.x_m, 4.5 - r.robot.body_radius_m) << "the body reached the box";
  EXPECT_GT(program.teleop_state().blocked_steps(), 0u);
  EXPECT_EQ(program.last_command().linear_mps, 0.0) << "let go, it stands";
  EXPECT_EQ(program.last_command().angular_radps, 0.0);
}

TEST(RobotProgram, MapsARecordedLogThroughTheReplayBackendUnchanged) {
  const Room r = room_with_box(test::temp_dir("replay"));
  sim::SimConfig config;
  config.camera.enabled = false;
  config.imu.enabled = false;
  sim::Simulator sim(r.world, r.robot, config, {1.5, 1.5, 0.0});
  // Record what a robot's log holds: each scan with the wheel odometry.
  tools::ScriptedDrive drive;
  drive.speed_mps = 0.4;
  drive.waypoints_m = {{8.5, 1.5}, {8.5, 6.5}, {1.5, 6.5}, {1.5, 1.5}};
  tools::ScriptedHarness harness(drive, {}, {}, 0.3, sim);
  stack::WheelOdometry odometry({r.robot.wheel_radius_m, r.robot.track_m, r.robot.encoder_counts_per_rev});
  io::LaserLog log;
  std::vector<hal::StampedPose> truth;
  while (!harness.done() && sim.time() < 120.0) {
    harness.step();
    sim.advance();
    const hal::Pose2 odom = odometry.update(sim.drive_base().ticks());
    if (auto scan = sim.laser().take_scan()) {
      io::LaserLogRecord rec;
      rec.scan = *scan;
      rec.odom = odom;
      rec.has_odom = true;
      log.records.push_back(rec);
      truth.push_back({scan->stamp, sim.true_T_world_base()});
    }
  }
  ASSERT_TRUE(harness.done());
  hal::ReplayBackend replay(std::move(log));
  stack::robot::RobotConfig cfg;
  cfg.localization.mode = stack::robot::LocalizationMode::kSlam;
  cfg.drive = false;
  stack::robot::RobotProgram program(replay.interfaces(), r.robot, cfg);
  while (replay.advance()) program.tick();
  program.finish();
  const auto est = program.localizer().pipeline()->slam().trajectory();
  ASSERT_GT(est.size(), truth.size() / 2);
  const eval::AteResult ate = eval::ate_se2(eval::associate(truth, est, 1e-6));
  EXPECT_LT(ate.rmse_m, 0.03);
}

TEST(RobotProgram, RefusesABackendWithoutWhatItNeeds) {
  hal::ReplayBackend replay(io::LaserLog{});
  const hal::RobotDescription robot = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  stack::robot::RobotConfig cfg;  // drives by default: a log cannot be driven
  EXPECT_THROW(stack::robot::RobotProgram(replay.interfaces(), robot, cfg), InputError);
  hal::RobotInterfaces none;
  cfg.drive = false;
  EXPECT_THROW(stack::robot::RobotProgram(none, robot, cfg), InputError);
}

}  // namespace
}  // namespace aimbot

namespace aimbot::stack::robot {
namespace {

// A robot whose drives succeed at once and whose camera never delivers.
class DeafCamera : public RobotActions {
 public:
  hal::Stamp t = 0.0;
  hal::Stamp now() const override { return t; }
  void navigate_to(const navigation::NavGoal&) override {}
  navigation::NavStatus navigation_status() const override { return navigation::NavStatus::kSucceeded; }
  navigation::NavFailure navigation_failure() const override { return navigation::NavFailure::kNone; }
  std::string navigation_message() const override { return ""; }
  std::optional<Eigen::Vector2d> standable_near(const Eigen::Vector2d& p_m, double) const override { return p_m; }
  void point_camera(double, double) override {}
  bool camera_still() const override { return true; }
  void capture_scan() override { pending = true; }
  bool capture_pending() const override { return pending; }
  bool pending = false;
};

TEST(ScanTour, AShotWhoseFrameNeverComesIsCountedAndTheTourEnds) {
  ScanStop stop;
  stop.shots = {{0.0, 0.0, 0.0}, {0.0, 0.5, 0.0}};
  ScanTour tour({stop, stop}, 0.3);
  DeafCamera robot;
  for (int i = 0; i < 2000 && !tour.done(); ++i) {
    tour.step(robot);
    robot.t += 0.05;
  }
  ASSERT_TRUE(tour.done());
  EXPECT_EQ(tour.stats().shots_failed, 4);
  EXPECT_EQ(tour.stats().shots_taken, 0);
  EXPECT_EQ(tour.stats().stops_reached, 2);
  EXPECT_GE(robot.t, 4 * kCaptureTimeout_s);
}

TEST(RobotConfig, SlamsScanGraphRefinementIsAKeyAndATypoIsNamed) {
  const std::string dir = test::temp_dir("robot_config");
  auto load = [&](const std::string& text) {
    const io::CheckedYaml y = io::CheckedYaml::load_file(test::write_file(dir + "/c.yaml", text));
    stack::robot::RobotConfig c;
    stack::robot::read_robot_config(y, c);
    y.reject_unknown_keys();
    return c;
  };
  EXPECT_TRUE(load("localization: {mode: slam}\n").localization.mapping.slam.refine_scan_graph);
  EXPECT_FALSE(load("localization: {mode: slam, scan_graph: false}\n").localization.mapping.slam.refine_scan_graph);
  try {
    load("localization: {mode: slam, scan_grahp: false}\n");
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan_grahp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimbot::stack::robot
