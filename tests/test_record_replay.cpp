// Issue 13's acceptance: a simulated run recorded (hal::Recorder) and then
// replayed (ReplayBackend on the bag) gives the same stack output, bit for
// bit; and the comparison can fail: the same bag without one scan does not.
#include <filesystem>

#include <gtest/gtest.h>

#include "aimbot/hal/recorder.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "aimbot/io/robot_bag.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/sim/world.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "test_util.hpp"

namespace aimbot {
namespace {

struct Output {
  std::vector<hal::StampedPose> slam;  // the SLAM trajectory after finish()
  hal::Pose2 T_map_base, wheel_odometry;
  std::size_t scans = 0;
  hal::PanTiltState pan_tilt;  // the last state shown
};

Output output_of(stack::robot::RobotProgram& program) {
  Output o;
  o.slam = program.localizer().pipeline()->slam().trajectory();
  o.T_map_base = program.T_map_base();
  o.wheel_odometry = program.wheel_odometry();
  return o;
}

// Same when every stamp and every pose is the same double.
bool identical(const Output& a, const Output& b, std::string* why) {
  if (a.slam.size() != b.slam.size()) return *why = std::to_string(a.slam.size()) + " vs " + std::to_string(b.slam.size()) + " poses", false;
  for (std::size_t i = 0; i < a.slam.size(); ++i)
    if (a.slam[i].stamp != b.slam[i].stamp || a.slam[i].T.matrix() != b.slam[i].T.matrix())
      return *why = "pose " + std::to_string(i) + " differs", false;
  if (a.T_map_base.x_m != b.T_map_base.x_m || a.T_map_base.y_m != b.T_map_base.y_m || a.T_map_base.yaw_rad != b.T_map_base.yaw_rad)
    return *why = "final map pose differs", false;
  if (a.wheel_odometry.x_m != b.wheel_odometry.x_m || a.wheel_odometry.yaw_rad != b.wheel_odometry.yaw_rad)
    return *why = "wheel odometry differs", false;
  return true;
}

Output replay(hal::ReplayBackend replay_backend, const hal::RobotDescription& robot, stack::robot::RobotConfig cfg) {
  cfg.drive = false;  // as the runner's run_replay
  stack::robot::RobotProgram program(replay_backend.interfaces(), robot, cfg);
  std::size_t moments = 0;
  while (replay_backend.advance()) {
    program.tick();
    ++moments;
  }
  program.finish();
  Output o = output_of(program);
  o.scans = replay_backend.size();
  const hal::RobotInterfaces io = replay_backend.interfaces();
  EXPECT_TRUE(io.drive && io.camera && io.imu && io.pan_tilt) << "every recorded stream plays";
  if (io.pan_tilt) o.pan_tilt = io.pan_tilt->state();
  EXPECT_GT(moments, 0u);
  return o;
}

TEST(RecordReplay, ASimulatedRunRecordedAndReplayedGivesTheSameStackOutput) {
  const std::string dir = test::temp_dir("seed_lab");
  const std::string bag = dir + "/run.bag";
  const sim::World world = sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/seed_lab.sdf");
  const hal::RobotDescription robot = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  sim::SimConfig config;
  config.camera_rate_hz = 1.0;  // frames in the bag too (small ones: the SLAM output is what is compared)
  config.camera.width_px = 80;
  config.camera.height_px = 60;
  stack::robot::RobotConfig cfg;
  cfg.localization.mode = stack::robot::LocalizationMode::kSlam;
  Output recorded;
  std::size_t messages = 0;
  {
    sim::Simulator sim(world, robot, config, {1.2, 1.6, 0.0});
    hal::Recorder recorder(bag, sim.interfaces());
    stack::robot::RobotProgram program(recorder.interfaces(), robot, cfg);
    program.navigate_to({{4.5, 2.2, 0.5}, true});  // its own navigation on its own SLAM map
    const hal::RobotInterfaces io = recorder.interfaces();
    while (sim.time() < 20.0) {
      sim.advance();
      program.tick();
      // The program moves the pan-tilt unit only on scan tours: here a
      // scripted look to the left, and its state read as the program would.
      if (sim.step_index() == 1000) io.pan_tilt->command(0.5, -0.2);
      recorded.pan_tilt = io.pan_tilt->state();
      ASSERT_FALSE(recorder.failed()) << recorder.error();
    }
    program.finish();
    const hal::PanTiltState last_pan_tilt = recorded.pan_tilt;
    recorded = output_of(program);
    recorded.pan_tilt = last_pan_tilt;
    EXPECT_GT(sim.true_distance_m(), 1.0) << "it drove";
    recorder.close();
    messages = recorder.messages_written();
  }
  ASSERT_GT(recorded.slam.size(), 5u);
  ASSERT_TRUE(io::is_robot_bag(bag));
  io::RobotBag log = io::read_robot_bag(bag);
  EXPECT_GT(log.scans.size(), 150u);
  EXPECT_GT(log.imu.size(), 1000u);
  EXPECT_GE(log.frames.size(), 15u);
  EXPECT_GT(log.wheel_ticks.size(), 9000u);  // a new reading every physics step
  EXPECT_GT(log.drive_commands.size(), 10u);
  EXPECT_GT(log.pan_tilt.size(), 9000u);
  EXPECT_GE(log.pan_tilt_commands.size(), 2u);  // the navigator looks ahead too
  EXPECT_GT(messages, log.scans.size() + log.wheel_ticks.size());
  std::printf("bag: %zu scans, %zu IMU samples, %zu frames, %zu tick readings, %zu commands; %.1f MB\n", log.scans.size(),
              log.imu.size(), log.frames.size(), log.wheel_ticks.size(), log.drive_commands.size(),
              static_cast<double>(std::filesystem::file_size(bag)) / 1e6);

  const Output replayed = replay(hal::ReplayBackend::open(bag), robot, cfg);
  std::string why;
  EXPECT_TRUE(identical(recorded, replayed, &why)) << why;
  EXPECT_EQ(replayed.scans, log.scans.size());
  EXPECT_EQ(replayed.pan_tilt.stamp, recorded.pan_tilt.stamp);
  EXPECT_EQ(replayed.pan_tilt.pan_rad, recorded.pan_tilt.pan_rad);

  // The same bag less one scan in the middle: the output must differ.
  log.scans.erase(log.scans.begin() + static_cast<std::ptrdiff_t>(log.scans.size() / 2));
  const Output less = replay(hal::ReplayBackend(std::move(log)), robot, cfg);
  EXPECT_FALSE(identical(recorded, less, &why)) << "a scan dropped made no difference";
}

TEST(RecordReplay, ALaserBenchmarkBagStillReplaysAsALaserLog) {
  const std::filesystem::path intel = test::data_dir() / "slam2d" / "intel.orig.bag";
  if (!std::filesystem::exists(intel)) GTEST_SKIP() << intel << " absent";
  EXPECT_FALSE(io::is_robot_bag(intel.string()));
  hal::ReplayBackend replay_backend = hal::ReplayBackend::open(intel.string());
  EXPECT_FALSE(replay_backend.is_robot_bag());
  EXPECT_EQ(replay_backend.interfaces().drive, nullptr);
  EXPECT_NE(replay_backend.interfaces().odometry, nullptr);
}

}  // namespace
}  // namespace aimbot
