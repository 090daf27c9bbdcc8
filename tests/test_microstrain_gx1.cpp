// The 3DM-GX1 IMU driver (issue 13) against an emulator on a
// pseudo-terminal pair: replies decode to the HAL's sample in REP-103 axes;
// a wrong checksum or header, a short reply and a vanished device are
// counted and never passed on as a reading.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "wall_clock.hpp"

#include "aimbot/hal/real/microstrain_gx1.hpp"

namespace aimbot::hal::real {
namespace {

using Reply = std::array<std::uint8_t, kGx1EulerAccelRateBytes>;

// roll, pitch, yaw in degrees; accel in g and rates in rad/s, device axes.
Reply reply(double roll, double pitch, double yaw, Eigen::Vector3d accel_g, Eigen::Vector3d rate, const Gx1Config& c) {
  Reply r{};
  r[0] = kGx1EulerAccelRate;
  const auto put = [&](std::size_t at, double v) {
    const auto w = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(v)));
    r[at] = static_cast<std::uint8_t>(w >> 8);
    r[at + 1] = static_cast<std::uint8_t>(w & 0xFF);
  };
  const double per_deg = 65536.0 / 360.0;
  put(1, roll * per_deg);
  put(3, pitch * per_deg);
  put(5, yaw * per_deg);
  for (int i = 0; i < 3; ++i) put(7 + 2 * i, accel_g[i] * 32768000.0 / c.accel_gain_scale);
  for (int i = 0; i < 3; ++i) put(13 + 2 * i, rate[i] * 32768000.0 / c.gyro_gain_scale);
  put(19, 1234);
  std::uint16_t sum = r[0];
  for (std::size_t i = 1; i < 21; i += 2) sum = static_cast<std::uint16_t>(sum + (r[i] << 8 | r[i + 1]));
  r[21] = static_cast<std::uint8_t>(sum >> 8);
  r[22] = static_cast<std::uint8_t>(sum & 0xFF);
  return r;
}

TEST(MicrostrainGx1, AReplyDecodesIntoRep103Axes) {
  const Gx1Config c;
  const Reply r = reply(10.0, -5.0, 90.0, {0.0, 0.0, -1.0}, {0.1, 0.2, 0.3}, c);
  const auto s = decode_gx1_euler_accel_rate(r, c, 4.0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->stamp, 4.0);
  EXPECT_NEAR(s->linear_acceleration_mps2.z(), 9.80665, 1e-2) << "gravity up in REP-103 (the device's z is down)";
  EXPECT_NEAR(s->angular_velocity_radps.x(), 0.1, 1e-3);
  EXPECT_NEAR(s->angular_velocity_radps.y(), -0.2, 1e-3);
  EXPECT_NEAR(s->angular_velocity_radps.z(), -0.3, 1e-3);
  const Eigen::Matrix3d R = s->orientation.toRotationMatrix();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), -M_PI / 2, 1e-3) << "yaw 90 degrees clockwise is -90 in REP-103";
  EXPECT_NEAR(std::asin(-R(2, 0)), 5.0 * M_PI / 180.0, 1e-3) << "pitch -5 (nose down in the device's axes) is +5";
  EXPECT_NEAR(std::atan2(R(2, 1), R(2, 2)), 10.0 * M_PI / 180.0, 1e-3);
  Reply bad = r;
  bad[22] ^= 1;
  EXPECT_FALSE(decode_gx1_euler_accel_rate(bad, c, 0.0));
  bad = r;
  bad[0] = 0x0E;
  EXPECT_FALSE(decode_gx1_euler_accel_rate(bad, c, 0.0));
}

// The device on the master side of a pty: answers each 0x31 byte, every
// `corrupt_every`-th reply with a wrong checksum, every `short_every`-th cut
// short; closes after `close_after` replies (-1: never).
class Gx1Emulator {
 public:
  Gx1Emulator(int corrupt_every, int short_every, int close_after) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master_);
    unlockpt(master_);
    path_ = ptsname(master_);
    thread_ = std::thread([=, this] {
      const Reply good = reply(1.0, 2.0, 3.0, {0, 0, -1}, {0, 0, 0.5}, Gx1Config{});
      int n = 0;
      while (!stop_) {
        pollfd p{master_, POLLIN, 0};
        if (poll(&p, 1, 10) != 1) continue;
        std::uint8_t cmd;
        if (read(master_, &cmd, 1) != 1) continue;
        if (cmd != kGx1EulerAccelRate) continue;
        ++n;
        if (close_after >= 0 && n > close_after) {
          close(master_);
          master_ = -1;
          return;
        }
        Reply r = good;
        std::size_t len = r.size();
        if (corrupt_every > 0 && n % corrupt_every == 0) r[22] ^= 0x5A;
        if (short_every > 0 && n % short_every == 0) len = 10;
        if (write(master_, r.data(), len) < 0) return;
      }
    });
  }
  ~Gx1Emulator() {
    stop_ = true;
    thread_.join();
    if (master_ >= 0) close(master_);
  }
  const std::string& path() const { return path_; }

 private:
  int master_ = -1;
  std::string path_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

using test::WallClock;

int take(MicrostrainGx1& imu, int n, double seconds) {
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (got < n && std::chrono::steady_clock::now() < until) {
    if (const auto s = imu.take_sample()) {
      EXPECT_NEAR(s->angular_velocity_radps.z(), -0.5, 1e-3);
      ++got;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return got;
}

TEST(MicrostrainGx1, PollsTheDeviceAndCountsBadAndShortReplies) {
  Gx1Emulator device(5, 7, -1);
  WallClock clock;
  Gx1Config c;
  c.device = device.path();
  MicrostrainGx1 imu(c, clock);
  EXPECT_EQ(take(imu, 40, 10.0), 40);
  const Gx1Status s = imu.status();
  EXPECT_GE(s.bad_checksum, 3u);
  EXPECT_GE(s.timeouts, 3u);
  EXPECT_EQ(s.opens, 1u);
}

TEST(MicrostrainGx1, AVanishedDeviceIsReportedAndNeverHangs) {
  WallClock clock;
  Gx1Config c;
  c.reopen_period_s = 0.1;
  {
    Gx1Emulator device(0, 0, 10);
    c.device = device.path();
    MicrostrainGx1 imu(c, clock);
    take(imu, 10, 5.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(imu.take_sample()) << "no reading once the device is gone";
    EXPECT_FALSE(imu.status().last_error.empty());
  }
  c.device = "/nonexistent/tty";
  MicrostrainGx1 none(c, clock);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_NE(none.status().last_error.find("/nonexistent/tty"), std::string::npos) << none.status().last_error;
}

}  // namespace
}  // namespace aimbot::hal::real
