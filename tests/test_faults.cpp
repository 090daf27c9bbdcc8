// Injected faults (sim/faults.hpp): each does what it says at its time and
// nothing outside its window, and a `faults:` list is checked key by key.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/faults.hpp"
#include "aimbot/sim/simulator.hpp"
#include "test_util.hpp"

namespace aimbot::sim {
namespace {

struct Fixture {
  World world;
  hal::RobotDescription robot;
};

Fixture make() {
  const std::string dir = test::temp_dir("world");
  return {load_world(test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models()))),
          hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf")};
}

SimConfig quiet(std::vector<Fault> faults) {
  SimConfig c;
  c.drive.slip_std = 0.0;
  c.lidar.noise_std_m = 0.0;
  c.lidar.dropout_prob = 0.0;
  c.lidar.max_range_prob = 0.0;
  c.camera.auto_exposure = false;
  c.imu.gyro_noise_std_radps = 0.0;
  c.imu.gyro_bias_std_radps = 0.0;
  c.faults.faults = std::move(faults);
  return c;
}

Fault timed(FaultKind kind, double at_s, double duration_s) {
  Fault f;
  f.kind = kind;
  f.at_s = at_s;
  f.duration_s = duration_s;
  return f;
}

TEST(Faults, TheLidarIsSilentOnlyInItsWindow) {
  const Fixture fx = make();
  Simulator s(fx.world, fx.robot, quiet({timed(FaultKind::kLidarSilent, 1.0, 0.5)}), {5, 4, 0});
  int before = 0, during = 0, after = 0;
  while (s.time() < 2.0) {
    s.step();
    if (s.laser().take_scan()) (s.time() < 1.0 ? before : s.time() < 1.5 ? during : after)++;
  }
  EXPECT_GT(before, 0);
  EXPECT_EQ(during, 0);
  EXPECT_GT(after, 0);
}

TEST(Faults, ARequestedFrameIsLostWhileFramesDropAndTheExposureJumps) {
  const Fixture fx = make();
  Fault jump;
  jump.kind = FaultKind::kExposureJump;
  jump.at_s = 2.0;
  jump.gain = 1.6;
  Simulator s(fx.world, fx.robot, quiet({timed(FaultKind::kCameraDrop, 0.5, 1.0), jump}), {5, 4, 0});
  s.run_until(0.6);
  s.camera().request_capture();
  s.run_until(1.0);
  EXPECT_FALSE(s.camera().take_frame().has_value()) << "a frame asked for while frames drop is lost";
  s.run_until(1.6);
  s.camera().request_capture();
  s.step();
  ASSERT_TRUE(s.camera().take_frame().has_value());
  EXPECT_FLOAT_EQ(s.last_colour_gains().exposure, 1.0f);
  s.run_until(2.1);
  s.camera().request_capture();
  s.step();
  ASSERT_TRUE(s.camera().take_frame().has_value());
  EXPECT_FLOAT_EQ(s.last_colour_gains().exposure, 1.6f);
}

TEST(Faults, TheGyroBiasStepsAndStays) {
  const Fixture fx = make();
  Fault bias;
  bias.kind = FaultKind::kImuBiasStep;
  bias.at_s = 1.0;
  bias.gyro_bias_radps = 0.01;
  Simulator s(fx.world, fx.robot, quiet({bias}), {5, 4, 0});
  s.run_until(0.5);
  const auto early = s.imu().take_sample();
  s.run_until(3.0);
  const auto late = s.imu().take_sample();
  ASSERT_TRUE(early && late);
  EXPECT_NEAR(early->angular_velocity_radps.z(), 0.0, 1e-9);
  EXPECT_NEAR(late->angular_velocity_radps.z(), 0.01, 1e-9);
}

TEST(Faults, SlippingWheelsTurnWithoutCarryingTheBase) {
  const Fixture fx = make();
  Fault slip = timed(FaultKind::kWheelSlip, 0.0, 10.0);
  slip.slip = 1.0;  // on ice
  Simulator s(fx.world, fx.robot, quiet({slip}), {5, 4, 0});
  const auto ticks0 = s.drive_base().ticks();
  s.drive_base().command({0.3, 0.0});
  s.run_until(2.0);
  const auto ticks1 = s.drive_base().ticks();
  EXPECT_GT(ticks1.left - ticks0.left, 100) << "the encoders count the spinning wheels";
  EXPECT_NEAR(s.true_pose().x_m, 5.0, 1e-3) << "the base stays where it was";
}

TEST(Faults, APersonAndADoorStandInTheWorldOnlyWhenPresent) {
  const Fixture fx = make();
  Fault person = timed(FaultKind::kPerson, 1.0, 1.0);
  person.at_m = Eigen::Vector2d(7.0, 4.0);  // 2 m ahead of the robot
  Fault door;
  door.kind = FaultKind::kDoorClosed;
  door.at_s = 3.0;
  door.at_m = Eigen::Vector2d(5.0, 6.0);  // 2 m to its left
  Simulator s(fx.world, fx.robot, quiet({person, door}), {5, 4, 0});
  auto ahead = [&] {
    const auto scan = s.laser().take_scan();
    return scan ? scan->ranges_m[scan->ranges_m.size() / 2] : -1.0f;
  };
  s.run_until(0.5);
  EXPECT_NEAR(ahead(), 10.0 - 5.2, 0.02) << "the east wall";
  s.run_until(1.5);
  EXPECT_NEAR(ahead(), 2.0 - 0.25 - 0.2, 0.02) << "the person";
  s.run_until(2.5);
  EXPECT_NEAR(ahead(), 10.0 - 5.2, 0.02) << "the person has left";
  Simulator t(fx.world, fx.robot, quiet({door}), {5, 4, M_PI / 2});
  auto left = [&] {
    const auto scan = t.laser().take_scan();
    return scan ? scan->ranges_m[scan->ranges_m.size() / 2] : -1.0f;
  };
  t.run_until(2.5);
  EXPECT_NEAR(left(), 8.0 - 4.2, 0.02) << "the north wall: the door is open";
  t.run_until(3.5);
  EXPECT_NEAR(left(), 2.0 - 0.45 - 0.2, 0.02) << "the shut door";
}

TEST(Faults, AKidnappingMovesTheRobotWithoutTheEncoders) {
  const Fixture fx = make();
  Fault kidnap;
  kidnap.kind = FaultKind::kKidnap;
  kidnap.at_s = 1.0;
  kidnap.to = Eigen::Vector3d(3.0, 2.0, 1.0);
  Simulator s(fx.world, fx.robot, quiet({kidnap}), {5, 4, 0});
  s.run_until(0.9);
  const auto ticks = s.drive_base().ticks();
  EXPECT_EQ(s.faults_injected(), 0u);
  s.run_until(1.1);
  EXPECT_NEAR(s.true_pose().x_m, 3.0, 1e-6);
  EXPECT_NEAR(s.true_pose().y_m, 2.0, 1e-6);
  EXPECT_NEAR(s.true_pose().yaw_rad, 1.0, 1e-6);
  EXPECT_EQ(s.drive_base().ticks().left, ticks.left);
  EXPECT_EQ(s.faults_injected(), 1u);
}

TEST(Faults, AFaultsListIsCheckedKeyByKey) {
  const std::string dir = test::temp_dir("yaml");
  auto load = [&](const std::string& text) {
    const io::CheckedYaml y = io::CheckedYaml::load_file(test::write_file(dir + "/f.yaml", text));
    const FaultSchedule s = read_faults(y);
    y.reject_unknown_keys();
    return s;
  };
  const FaultSchedule ok = load("faults:\n  - {kind: lidar_silent, at_s: 3, duration_s: 2}\n"
                                "  - {kind: kidnap, at_s: 9, x_m: 1, y_m: 2, yaw_deg: 90}\n");
  ASSERT_EQ(ok.faults.size(), 2u);
  EXPECT_TRUE(ok.lidar_silent(4.0));
  EXPECT_FALSE(ok.lidar_silent(5.0));
  EXPECT_NEAR(ok.faults[1].to.z(), M_PI / 2, 1e-12);
  auto error = [&](const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("faults:\n  - {kind: lidar_silent, at_s: 3}\n").find("faults[0].duration_s"), std::string::npos);
  EXPECT_NE(error("faults:\n  - {kind: meteor, at_s: 3}\n").find("faults[0].kind"), std::string::npos);
  EXPECT_NE(error("faults:\n  - {kind: person, at_s: 3, x_m: 1, y_m: 1, gain: 2}\n").find("faults[0].gain"), std::string::npos);
  EXPECT_NE(error("faults:\n  - {at_s: 3}\n").find("faults[0].kind"), std::string::npos);
}

}  // namespace
}  // namespace aimbot::sim
