// The simulated robot's device emulators (sim/devices) against the real
// drivers (hal/real) through the real backend: what the simulator publishes
// arrives through CoLa-A, the GX1's binary replies and the SmartMotors'
// ASCII, and what the robot program commands reaches the simulated motors
// and servos, with the signs and units of the devices. Also the backend's
// own contracts: missing devices refused at start, the emergency stop.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/real/cola_a.hpp"
#include "aimbot/hal/real/microstrain_gx1.hpp"
#include "aimbot/hal/real/real_backend.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/sim/devices/emulated_devices.hpp"
#include "aimbot/sim/devices/wire_encoding.hpp"

namespace aimbot {
namespace {

namespace fs = std::filesystem;

hal::RobotDescription robot() { return hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf"); }

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("aimbot_emulated_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

hal::LaserScan test_scan() {
  hal::LaserScan s;
  s.angle_min_rad = static_cast<float>(-135.0 * M_PI / 180.0);
  s.angle_increment_rad = static_cast<float>(0.5 * M_PI / 180.0);
  s.angle_max_rad = static_cast<float>(135.0 * M_PI / 180.0);
  for (int i = 0; i < 541; ++i) s.ranges_m.push_back(0.5f + 0.01f * static_cast<float>(i));
  s.ranges_m[7] = std::numeric_limits<float>::infinity();
  s.ranges_m[9] = std::numeric_limits<float>::quiet_NaN();
  return s;
}

TEST(WireEncoding, AScanSurvivesTheDriversParser) {
  const hal::LaserScan in = test_scan();
  const hal::real::ScanTelegram t = hal::real::parse_scan_telegram(sim::devices::lms_scan_telegram(in, 42, 25.0));
  EXPECT_EQ(t.scan_counter, 42u);
  EXPECT_NEAR(t.scan_frequency_hz, 25.0, 1e-9);
  const hal::LaserScan out = hal::real::to_laser_scan(t, 1.0);
  ASSERT_EQ(out.ranges_m.size(), in.ranges_m.size());
  EXPECT_NEAR(out.angle_min_rad, in.angle_min_rad, 1e-6);
  EXPECT_NEAR(out.angle_increment_rad, in.angle_increment_rad, 1e-7);
  for (std::size_t i = 0; i < in.ranges_m.size(); ++i) {
    if (i == 7 || i == 9) EXPECT_TRUE(std::isinf(out.ranges_m[i])) << "no echo is 0 on the wire, +inf in the HAL";
    else EXPECT_NEAR(out.ranges_m[i], in.ranges_m[i], 0.0005) << i;
  }
}

TEST(WireEncoding, AnImuSampleSurvivesTheDriversDecoder) {
  hal::ImuSample in;
  in.angular_velocity_radps = {0.1, -0.2, 0.7};
  in.linear_acceleration_mps2 = {0.5, -0.3, 9.81};
  in.orientation = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX());
  const hal::real::Gx1Config c;
  const auto reply = sim::devices::gx1_euler_accel_rate_reply(in, c.accel_gain_scale, c.gyro_gain_scale, 7);
  const auto out = hal::real::decode_gx1_euler_accel_rate(reply, c, 0.0);
  ASSERT_TRUE(out) << "checksum";
  EXPECT_LT((out->angular_velocity_radps - in.angular_velocity_radps).norm(), 1e-3);
  EXPECT_LT((out->linear_acceleration_mps2 - in.linear_acceleration_mps2).norm(), 1e-2);
  EXPECT_LT(out->orientation.angularDistance(in.orientation), 1e-3);
}

// The emulators and the real backend together, as `aimbot emulate` runs them.
struct Rig {
  std::string dir;
  hal::RobotDescription description = robot();
  std::unique_ptr<sim::devices::EmulatedDevices> devices;
  std::unique_ptr<hal::real::RealBackend> backend;
  std::thread feeder;
  std::atomic<bool> stop{false};
  explicit Rig(const std::string& name, const std::string& extra_yaml = "") : dir(temp_dir(name)) {
    sim::devices::EmulatedDevicesConfig c;
    c.folder = dir;
    devices = std::make_unique<sim::devices::EmulatedDevices>(c, description);
    // The simulation's side: a scan every 40 ms, an IMU sample every 10 ms.
    feeder = std::thread([this] {
      int i = 0;
      while (!stop) {
        if (i++ % 4 == 0) devices->publish_scan(test_scan());
        hal::ImuSample s;
        s.angular_velocity_radps.z() = 0.25;
        devices->publish_imu(s);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    const std::string file = dir + "/devices.yaml";
    std::ofstream(file) << devices->devices_yaml() << extra_yaml;
    backend = std::make_unique<hal::real::RealBackend>(hal::real::load_real_devices(file), description);
  }
  ~Rig() {
    backend.reset();
    stop = true;
    feeder.join();
    devices.reset();
    fs::remove_all(dir);
  }
};

TEST(EmulatedDevices, ReadingsReachTheRobotAndCommandsReachTheSimulatedMotors) {
  Rig rig("io");
  const hal::RobotInterfaces io = rig.backend->interfaces();
  ASSERT_TRUE(io.laser && io.imu && io.drive && io.pan_tilt);
  EXPECT_EQ(io.camera, nullptr);
  std::optional<hal::LaserScan> scan;
  std::optional<hal::ImuSample> sample;
  hal::WheelTicks ticks;
  for (int i = 0; i < 100; ++i) {
    rig.backend->advance();
    io.drive->command({0.3, 0.6});
    io.pan_tilt->command(0.4, 0.2);
    rig.devices->set_wheel_ticks({0.0, 1000 + i, 2000 + 2 * i});
    if (auto s = io.laser->take_scan()) scan = s;
    if (auto s = io.imu->take_sample()) sample = s;
    ticks = io.drive->ticks();
  }
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->ranges_m.size(), 541u);
  EXPECT_NEAR(scan->ranges_m[100], 1.5f, 0.001f);
  ASSERT_TRUE(sample);
  EXPECT_NEAR(sample->angular_velocity_radps.z(), 0.25, 1e-3) << "counter-clockwise stays positive through the device's z-down axes";
  const hal::Twist2 t = rig.devices->commanded_twist();
  EXPECT_NEAR(t.linear_mps, 0.3, 0.003);
  EXPECT_NEAR(t.angular_radps, 0.6, 0.006) << "a left turn is a left turn on the mirrored right motor";
  // Ticks count from the first position read; both wheels forward, positive.
  EXPECT_GT(ticks.left, 0);
  EXPECT_GT(ticks.right, ticks.left);
  const auto pt = rig.devices->commanded_pan_tilt();
  ASSERT_TRUE(pt);
  EXPECT_NEAR(pt->first, 0.4, 1e-3);
  EXPECT_NEAR(pt->second, 0.2, 1e-3);
  EXPECT_EQ(rig.backend->health().empty(), false);
}

TEST(EmulatedDevices, TheEmergencyStopHoldsTheMotorsAndABrokenInputCountsAsEngaged) {
  const std::string estop = fs::temp_directory_path() / ("aimbot_estop_" + std::to_string(::getpid()));
  std::ofstream(estop) << "0\n";
  Rig rig("estop", "estop: {value_file: " + io::yaml_quoted(estop) + "}\n");
  const hal::RobotInterfaces io = rig.backend->interfaces();
  const auto drive_for = [&](int periods) {
    for (int i = 0; i < periods; ++i) {
      rig.backend->advance();
      io.drive->command({0.3, 0.0});
    }
  };
  drive_for(25);
  EXPECT_NEAR(rig.devices->commanded_twist().linear_mps, 0.3, 0.003);
  std::ofstream(estop) << "1\n";
  drive_for(25);
  EXPECT_TRUE(rig.backend->estop_engaged());
  EXPECT_EQ(rig.devices->commanded_twist().linear_mps, 0.0) << "engaged: the motors were told X";
  std::ofstream(estop) << "0\n";
  drive_for(25);
  EXPECT_NEAR(rig.devices->commanded_twist().linear_mps, 0.3, 0.003) << "released: a new command drives again";
  fs::remove(estop);
  drive_for(25);
  EXPECT_TRUE(rig.backend->estop_engaged()) << "an unreadable stop input stops the robot";
  EXPECT_EQ(rig.devices->commanded_twist().linear_mps, 0.0);
}

TEST(RealBackend, ADeviceThatDoesNotAnswerIsRefusedAtStartNamingIt) {
  const std::string dir = temp_dir("missing");
  const std::string file = dir + "/devices.yaml";
  std::ofstream(file) << "startup_timeout_s: 0.5\nlaser: {host: 127.0.0.1, port: 1, connect_timeout_s: 0.1}\n";
  try {
    hal::real::RealBackend b(hal::real::load_real_devices(file), robot());
    FAIL() << "a laser nobody serves was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("devices.laser"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  std::ofstream(file) << "pan_tilt: {sysfs_root: " << io::yaml_quoted(dir + "/nothing") << "}\n";
  EXPECT_THROW(hal::real::RealBackend(hal::real::load_real_devices(file), robot()), InputError) << "no PWM chip there";
  std::ofstream(file) << "lidar: {}\n";
  EXPECT_THROW(hal::real::load_real_devices(file), InputError) << "an unknown device key";
  fs::remove_all(dir);
}

TEST(RealDevices, TheOriginalRobotsFileLoadsWithEveryDevice) {
  const hal::real::RealDevices d = hal::real::load_real_devices(std::string(AIMBOT_SOURCE_DIR) + "/robot/original_robot_devices.yaml");
  EXPECT_TRUE(d.laser && d.imu && d.drive && d.pan_tilt && d.camera && d.estop);
  EXPECT_EQ(d.laser->port, 2111);
  EXPECT_EQ(d.drive->baud, 9600);
  EXPECT_TRUE(fs::is_regular_file(d.urdf)) << d.urdf;
}

}  // namespace
}  // namespace aimbot
