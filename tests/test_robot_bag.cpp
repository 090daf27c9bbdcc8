// Robot bags (io/robot_bag.hpp): every stream and command through
// RosbagWriter -> read_robot_bag field by field with exact stamps; bad bags
// and failed writes as one-line InputErrors naming the file and topic.
#include <signal.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/recorder.hpp"
#include "aimbot/io/robot_bag.hpp"
#include "aimbot/io/rosbag_writer.hpp"
#include "test_util.hpp"

namespace aimbot::io {
namespace {

// Stamps that nanoseconds cannot hold (0.1 + 0.2, 3 * 0.002 ...) and 0, the
// start of every simulated run.
const double kT0 = 0.0, kT1 = 0.1 + 0.2, kT2 = 7 * (1.0 / 500.0), kT3 = 1234.000000000123;

hal::RgbdFrame test_frame(hal::Stamp stamp) {
  hal::RgbdFrame f;
  f.stamp = stamp;
  f.intrinsics = {4, 3, 525.5, 524.25, 1.75, 1.25};
  for (int i = 0; i < 12; ++i) {
    f.depth_m.push_back(i == 5 ? 0.0f : 0.5f + 0.1f * static_cast<float>(i));  // pixel 5 invalid
    for (int c = 0; c < 3; ++c) f.rgb.push_back(static_cast<std::uint8_t>(20 * i + c));
  }
  f.T_base_camera.translation() = Eigen::Vector3d(0.1, -0.02, 0.45);
  f.T_base_camera.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())).toRotationMatrix();
  return f;
}

std::string write_everything(const std::string& path) {
  RosbagWriter w(path);
  hal::LaserScan s;
  s.stamp = kT0;
  s.frame_id = "laser";
  s.angle_min_rad = -1.5f;
  s.angle_max_rad = 1.5f;
  s.angle_increment_rad = 1.5f;
  s.time_increment_s = 1e-5f;
  s.scan_time_s = 0.1f;
  s.range_min_m = 0.05f;
  s.range_max_m = 20.0f;
  s.ranges_m = {1.25f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()};
  s.intensities = {1.0f, 2.0f, 3.0f};
  w.scan(kT0, s);
  hal::ImuSample imu;
  imu.stamp = kT1;
  imu.angular_velocity_radps = {0.01, -0.02, 0.3};
  imu.linear_acceleration_mps2 = {0.1, 0.2, 9.81};
  imu.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()));
  w.imu(kT2, imu);
  w.camera_info(kT0, test_frame(kT2).intrinsics);
  w.frame(kT3, test_frame(kT2));
  w.wheel_ticks(kT1, {kT1, -123456789012LL, 4000});
  w.odometry(kT2, {1.5, -2.25, 3.0});
  w.pan_tilt_state(kT2, {kT1, 0.5, -0.25, true});
  w.pan_tilt_state(kT3, {kT3, 0.75, -0.5, false});
  w.drive_command(kT1, {0.4, -0.6});
  w.pan_tilt_command(kT2, 1.0, -0.5);
  w.capture_request(kT3);
  w.close();
  return path;
}

TEST(RobotBag, EveryStreamRoundTripsFieldByFieldWithExactStamps) {
  const std::string path = write_everything(test::temp_dir("rt") + "/all.bag");
  EXPECT_FALSE(std::filesystem::exists(path + ".active"));
  ASSERT_TRUE(is_robot_bag(path));
  const RobotBag b = read_robot_bag(path);
  EXPECT_TRUE(b.exact_stamps);
  ASSERT_EQ(b.scans.size(), 1u);
  const hal::LaserScan& s = b.scans[0].value;
  EXPECT_EQ(b.scans[0].received_s, kT0);
  EXPECT_EQ(s.stamp, kT0);
  EXPECT_EQ(s.frame_id, "laser");
  EXPECT_EQ(s.angle_min_rad, -1.5f);
  EXPECT_EQ(s.angle_max_rad, 1.5f);
  EXPECT_EQ(s.angle_increment_rad, 1.5f);
  EXPECT_EQ(s.time_increment_s, 1e-5f);
  EXPECT_EQ(s.scan_time_s, 0.1f);
  EXPECT_EQ(s.range_min_m, 0.05f);
  EXPECT_EQ(s.range_max_m, 20.0f);
  ASSERT_EQ(s.ranges_m.size(), 3u);
  EXPECT_EQ(s.ranges_m[0], 1.25f);
  EXPECT_TRUE(std::isinf(s.ranges_m[1]));
  EXPECT_TRUE(std::isnan(s.ranges_m[2]));
  EXPECT_EQ(s.intensities, (std::vector<float>{1.0f, 2.0f, 3.0f}));

  ASSERT_EQ(b.imu.size(), 1u);
  EXPECT_EQ(b.imu[0].received_s, kT2);  // bit-identical: 7 * 0.002 is not a whole number of ns
  EXPECT_EQ(b.imu[0].value.stamp, kT1);
  EXPECT_EQ(b.imu[0].value.angular_velocity_radps, Eigen::Vector3d(0.01, -0.02, 0.3));
  EXPECT_EQ(b.imu[0].value.linear_acceleration_mps2, Eigen::Vector3d(0.1, 0.2, 9.81));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()));
  EXPECT_EQ(b.imu[0].value.orientation.coeffs(), q.coeffs());

  const hal::RgbdFrame want = test_frame(kT2);
  ASSERT_EQ(b.frames.size(), 1u);
  const hal::RgbdFrame& f = b.frames[0].value;
  EXPECT_EQ(b.frames[0].received_s, kT3);
  EXPECT_EQ(f.stamp, kT2);
  EXPECT_EQ(f.intrinsics.width_px, 4);
  EXPECT_EQ(f.intrinsics.height_px, 3);
  EXPECT_EQ(f.intrinsics.fx_px, 525.5);
  EXPECT_EQ(f.intrinsics.fy_px, 524.25);
  EXPECT_EQ(f.intrinsics.cx_px, 1.75);
  EXPECT_EQ(f.intrinsics.cy_px, 1.25);
  EXPECT_EQ(f.depth_m, want.depth_m);  // 0 (invalid) went out as NaN and came back 0
  EXPECT_EQ(f.rgb, want.rgb);
  // Rotation matrix -> quaternion -> matrix: exact to rounding only.
  EXPECT_TRUE(f.T_base_camera.matrix().isApprox(want.T_base_camera.matrix(), 1e-15)) << f.T_base_camera.matrix();
  EXPECT_EQ(f.T_base_camera.translation(), want.T_base_camera.translation());
  ASSERT_EQ(b.camera_info.size(), 2u);  // the standalone one and the frame's
  EXPECT_EQ(b.camera_info[0].received_s, kT0);
  EXPECT_EQ(b.camera_info[1].value.fx_px, 525.5);

  ASSERT_EQ(b.wheel_ticks.size(), 1u);
  EXPECT_EQ(b.wheel_ticks[0].received_s, kT1);
  EXPECT_EQ(b.wheel_ticks[0].value.stamp, kT1);
  EXPECT_EQ(b.wheel_ticks[0].value.left, -123456789012LL);
  EXPECT_EQ(b.wheel_ticks[0].value.right, 4000);
  ASSERT_EQ(b.odometry.size(), 1u);
  EXPECT_EQ(b.odometry[0].received_s, kT2);
  EXPECT_EQ(b.odometry[0].value.x_m, 1.5);
  EXPECT_EQ(b.odometry[0].value.y_m, -2.25);
  EXPECT_NEAR(b.odometry[0].value.yaw_rad, 3.0, 1e-15);  // through a quaternion
  ASSERT_EQ(b.pan_tilt.size(), 2u);
  EXPECT_EQ(b.pan_tilt[0].received_s, kT2);
  EXPECT_EQ(b.pan_tilt[0].value.stamp, kT1);
  EXPECT_EQ(b.pan_tilt[0].value.pan_rad, 0.5);
  EXPECT_EQ(b.pan_tilt[0].value.tilt_rad, -0.25);
  EXPECT_TRUE(b.pan_tilt[0].value.moving);
  EXPECT_FALSE(b.pan_tilt[1].value.moving);
  EXPECT_EQ(b.pan_tilt[1].value.pan_rad, 0.75);
  ASSERT_EQ(b.drive_commands.size(), 1u);
  EXPECT_EQ(b.drive_commands[0].received_s, kT1);
  EXPECT_EQ(b.drive_commands[0].value.linear_mps, 0.4);
  EXPECT_EQ(b.drive_commands[0].value.angular_radps, -0.6);
  ASSERT_EQ(b.pan_tilt_commands.size(), 1u);
  EXPECT_EQ(b.pan_tilt_commands[0].received_s, kT2);
  EXPECT_EQ(b.pan_tilt_commands[0].value.pan_rad, 1.0);
  EXPECT_EQ(b.pan_tilt_commands[0].value.tilt_rad, -0.5);
  EXPECT_EQ(b.capture_requests, std::vector<hal::Stamp>{kT3});
  EXPECT_EQ(b.skipped_messages, 0u);
}

std::string error_of(const std::string& path) {
  try {
    read_robot_bag(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind(path, 0), 0u) << what;  // starts with the file
    return what;
  }
  ADD_FAILURE() << path << " was read";
  return "";
}

TEST(RobotBag, TruncatedOrMistypedBagIsAnInputErrorNamingFileAndTopic) {
  const std::string dir = test::temp_dir("bad");
  const std::string good = write_everything(dir + "/good.bag");
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t keep : {bytes.size() / 2, bytes.size() - 10, std::size_t{20}}) {
    const std::string cut = dir + "/cut" + std::to_string(keep) + ".bag";
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    error_of(cut);
  }
  // An IMU sample on /scan: the type is refused before any message is decoded.
  RobotBagTopics swapped;
  swapped.imu = "/scan";
  {
    RosbagWriter w(dir + "/mistyped.bag", swapped);
    w.imu(0.0, hal::ImuSample{});
    w.close();
  }
  EXPECT_NE(error_of(dir + "/mistyped.bag").find("topic /scan carries sensor_msgs/Imu, expected sensor_msgs/LaserScan"), std::string::npos);
  // Wheel ticks on /ptu/state: the same type, the wrong joints.
  RobotBagTopics joints;
  joints.wheel_ticks = "/ptu/state";
  {
    RosbagWriter w(dir + "/joints.bag", joints);
    w.wheel_ticks(0.0, hal::WheelTicks{});
    w.close();
  }
  EXPECT_NE(error_of(dir + "/joints.bag").find("message 0 on /ptu/state: joints left_wheel, right_wheel, expected pan and tilt"),
            std::string::npos);
}

TEST(RobotBag, AnUnwritableBagIsReported) {
  const std::string dir = test::temp_dir("unwritable");
  try {
    RosbagWriter w(dir + "/no/such/folder/run.bag");
    FAIL() << "opened";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir + "/no/such/folder/run.bag: cannot write ROS bag", 0), 0u) << e.what();
  }
  // A stamp ROS time cannot hold (before -1 s) names the topic.
  RosbagWriter w(dir + "/early.bag");
  try {
    w.scan(-2.0, hal::LaserScan{});
    FAIL() << "wrote";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": /scan: stamp"), std::string::npos) << e.what();
  }
}

// A full disk, by the file size limit (EFBIG instead of ENOSPC): the recorder
// keeps the robot going, says it failed, and close() throws.
TEST(RobotBag, AFailedWriteStopsTheRecordingAndCloseReportsIt) {
  const std::string dir = test::temp_dir("full");
  struct FakeClock : hal::Clock {
    hal::Stamp t = 0.0;
    hal::Stamp now() const override { return t; }
  } clock;
  struct Scanner : hal::LaserScanner {
    const FakeClock* c;
    std::optional<hal::LaserScan> take_scan() override {
      hal::LaserScan s;
      s.stamp = c->t;
      s.ranges_m.assign(1000, 2.0f);
      return s;
    }
  } laser;
  laser.c = &clock;
  hal::RobotInterfaces inner;
  inner.clock = &clock;
  inner.laser = &laser;
  hal::Recorder recorder(dir + "/full.bag", inner);
  const hal::RobotInterfaces io = recorder.interfaces();
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 256 * 1024;
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::size_t taken = 0;
  for (int i = 0; i < 400; ++i, clock.t += 0.1) taken += io.laser->take_scan() ? 1 : 0;  // 1.6 MB of scans
  std::string error;
  try {
    recorder.close();
  } catch (const InputError& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, old_handler);
  EXPECT_EQ(taken, 400u);  // the robot saw every scan
  EXPECT_TRUE(recorder.failed());
  EXPECT_EQ(error.rfind(dir + "/full.bag: cannot write ROS bag", 0), 0u) << error;
  EXPECT_FALSE(std::filesystem::exists(dir + "/full.bag")) << "a half bag under the final name";
}

}  // namespace
}  // namespace aimbot::io
