// The SICK LMS1xx driver against an emulator of the device on a loopback
// socket (lms_emulator.hpp): the session and the stream; a dropped
// connection, a silent device and a refused login each end in a
// reconnection with the reason kept; malformed and repeated telegrams are
// counted, never passed on as new; nothing listening never hangs.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "wall_clock.hpp"

#include "aimbot/hal/real/sick_lms1xx.hpp"
#include "lms_emulator.hpp"

namespace aimbot::hal::real {
namespace {

using test::WallClock;

SickLms1xxConfig local(int port) {
  SickLms1xxConfig c;
  c.host = "127.0.0.1";
  c.port = port;
  c.reply_timeout_s = 0.5;
  c.connect_timeout_s = 0.5;
  c.reconnect_period_s = 0.1;
  return c;
}

// Scans taken until `n` arrived or the deadline passed.
int take(SickLms1xx& lidar, int n, double seconds, LaserScan* last = nullptr) {
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (got < n && std::chrono::steady_clock::now() < until) {
    if (auto s = lidar.take_scan()) {
      ++got;
      if (last) *last = *s;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return got;
}

TEST(SickLms1xx, LogsInStartsMeasuringAndStreamsScans) {
  test::LmsEmulator device;
  WallClock clock;
  LaserScan last;
  {
    SickLms1xx lidar(local(device.port()), clock);
    EXPECT_EQ(take(lidar, 20, 10.0, &last), 20);
    const SickLms1xxStatus s = lidar.status();
    EXPECT_TRUE(s.streaming);
    EXPECT_EQ(s.connections, 1u);
    EXPECT_EQ(s.malformed, 0u);
  }
  for (int i = 0; i < 100 && device.unsubscribed() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(device.unsubscribed(), 1) << "it unsubscribes on exit";
  ASSERT_EQ(last.ranges_m.size(), 541u);
  EXPECT_FLOAT_EQ(last.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(last.ranges_m[540], 1.54f);
  EXPECT_NEAR(last.angle_min_rad, -135.0 * M_PI / 180.0, 1e-6);
}

TEST(SickLms1xx, ReconnectsAfterADroppedConnectionAndASilentDevice) {
  for (const bool silent : {false, true}) {
    test::LmsFaults f;
    (silent ? f.silent_after : f.drop_first_connection_after) = 10;
    test::LmsEmulator device(f);
    WallClock clock;
    SickLms1xx lidar(local(device.port()), clock);
    EXPECT_EQ(take(lidar, 30, 15.0), 30) << silent;
    const SickLms1xxStatus s = lidar.status();
    EXPECT_GE(s.connections, 2u);
    EXPECT_NE(s.last_error.find(silent ? "no telegram" : "closed"), std::string::npos) << s.last_error;
  }
}

TEST(SickLms1xx, MalformedAndRepeatedTelegramsAreCountedNotPassedOn) {
  test::LmsFaults f;
  f.malformed_every = 7;
  f.repeat_every = 5;
  test::LmsEmulator device(f);
  WallClock clock;
  SickLms1xx lidar(local(device.port()), clock);
  EXPECT_EQ(take(lidar, 40, 15.0), 40);
  const SickLms1xxStatus s = lidar.status();
  EXPECT_GE(s.malformed, 3u);
  EXPECT_GE(s.repeats, 3u);
  EXPECT_EQ(s.lost, 0u) << "a malformed telegram's scan is not the device's loss";
  // Had a repeat been passed on as new, it would have more scans than the
  // device sent new ones.
  EXPECT_LE(s.scans, static_cast<std::size_t>(device.distinct_sent()));
}

TEST(SickLms1xx, ARefusedLoginOrNothingListeningNeverHangs) {
  WallClock clock;
  {
    test::LmsFaults f;
    f.refuse_login = true;
    test::LmsEmulator device(f);
    SickLms1xx lidar(local(device.port()), clock);
    EXPECT_EQ(take(lidar, 1, 1.0), 0);
    EXPECT_NE(lidar.status().last_error.find("login refused"), std::string::npos) << lidar.status().last_error;
  }
  int closed_port = 0;
  {
    test::LmsEmulator gone;
    closed_port = gone.port();
  }
  const auto t0 = std::chrono::steady_clock::now();
  {
    SickLms1xx lidar(local(closed_port), clock);
    EXPECT_EQ(take(lidar, 1, 0.5), 0);
    EXPECT_NE(lidar.status().last_error.find("connect"), std::string::npos) << lidar.status().last_error;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << "the destructor returns";
}

}  // namespace
}  // namespace aimbot::hal::real
