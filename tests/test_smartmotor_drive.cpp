// The SmartMotor drive base (issue 13) against two emulated motors on a
// pseudo-terminal: twists become velocity-mode commands with the right
// signs and units, positions become ticks; the 200 ms watchdog, the
// emergency stop and the destructor stop both motors; a garbled position
// reply is counted and never becomes ticks.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "wall_clock.hpp"

#include "aimbot/hal/real/smartmotor_drive.hpp"

namespace aimbot::hal::real {
namespace {

// Motors 1 and 2 on the master side of a pty: velocity applied at G (no
// ramp), stopped at X, position integrated; RPA answered, every
// `garble_every`-th answer garbled.
class MotorsEmulator {
 public:
  struct Motor {
    long staged_v = 0, v = 0, stops = 0, gos = 0;
    double position = 0.0;
  };
  explicit MotorsEmulator(int garble_every = 0) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master_);
    unlockpt(master_);
    path_ = ptsname(master_);
    thread_ = std::thread([this, garble_every] { serve(garble_every); });
  }
  ~MotorsEmulator() {
    stop_ = true;
    thread_.join();
    close(master_);
  }
  const std::string& path() const { return path_; }
  Motor motor(int n) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return motors_[n];
  }

 private:
  void execute(const std::string& word, int n, int& answers, int garble_every) {
    Motor& m = motors_[n];
    if (word.rfind("V=", 0) == 0) m.staged_v = std::strtol(word.c_str() + 2, nullptr, 10);
    else if (word == "G") {
      m.v = m.staged_v;
      ++m.gos;
    } else if (word == "X") {
      m.v = 0;
      ++m.stops;
    } else if (word == "RPA") {
      std::string reply = std::to_string(std::lround(m.position)) + "\r";
      if (garble_every > 0 && ++answers % garble_every == 0) reply = "?#\r";
      if (write(master_, reply.data(), reply.size()) < 0) return;
    }
  }
  void serve(int garble_every) {
    const double sample_rate = 4069.0;
    int selected = 0, answers = 0;
    std::string word;
    auto last = std::chrono::steady_clock::now();
    while (!stop_) {
      pollfd p{master_, POLLIN, 0};
      const bool readable = poll(&p, 1, 2) == 1;
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      for (Motor& m : motors_) m.position += static_cast<double>(m.v) / 65536.0 * sample_rate * dt;
      if (!readable) continue;
      unsigned char buf[256];
      const ssize_t n = read(master_, buf, sizeof buf);
      for (ssize_t i = 0; i < n; ++i) {
        if (buf[i] >= 0x80) {
          selected = buf[i] - 0x80;
        } else if (buf[i] == ' ') {
          if (!word.empty() && selected >= 1 && selected <= 2) execute(word, selected, answers, garble_every);
          word.clear();
        } else {
          word += static_cast<char>(buf[i]);
        }
      }
    }
  }
  int master_ = -1;
  std::string path_;
  mutable std::mutex mutex_;
  Motor motors_[3];
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

using test::WallClock;

void drive_for(SmartMotorDrive& base, const Twist2& t, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    base.command(t);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

TEST(SmartMotorDrive, VelocityUnitsAreCountsPerSampleTimes65536) {
  const SmartMotorConfig c;
  EXPECT_EQ(smartmotor_velocity(1.0, c), std::lround(4000.0 / (2.0 * M_PI) / 4069.0 * 65536.0));
  EXPECT_EQ(smartmotor_velocity(-1.0, c), -smartmotor_velocity(1.0, c));
}

TEST(SmartMotorDrive, DrivesBothMotorsReadsTicksAndTheWatchdogStopsThem) {
  MotorsEmulator motors;
  WallClock clock;
  SmartMotorConfig c;
  c.device = motors.path();
  {
    SmartMotorDrive base(c, clock);
    drive_for(base, {0.3, 0.0}, 1.0);
    const long want = smartmotor_velocity(0.3 / 0.15, c);
    EXPECT_EQ(motors.motor(1).v, want);
    EXPECT_EQ(motors.motor(2).v, -want) << "the right motor is mounted mirrored";
    const WheelTicks t = base.ticks();
    const double expected = 0.3 / 0.15 * 4000.0 / (2.0 * M_PI) * 1.0;  // counts in about a second
    EXPECT_GT(t.left, 0.3 * expected);
    EXPECT_LT(t.left, 1.5 * expected);
    EXPECT_NEAR(static_cast<double>(t.right), static_cast<double>(t.left), 0.1 * expected) << "both wheels forward";
    // Silence: the watchdog stops both within its 200 ms (and a control period).
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    EXPECT_EQ(motors.motor(1).v, 0);
    EXPECT_EQ(motors.motor(2).v, 0);
    EXPECT_EQ(base.status().watchdog_stops, 1u);
    EXPECT_TRUE(base.status().stopped);
  }
  // (The emulator reads the pty in its own time.)
  for (int i = 0; i < 100 && motors.motor(1).stops < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GE(motors.motor(1).stops, 2) << "and the destructor stops them again";
}

TEST(SmartMotorDrive, TheEmergencyStopHoldsTheMotorsUntilANewCommand) {
  MotorsEmulator motors;
  WallClock clock;
  SmartMotorConfig c;
  c.device = motors.path();
  SmartMotorDrive base(c, clock);
  drive_for(base, {0.2, 0.5}, 0.5);
  EXPECT_NE(motors.motor(1).v, 0);
  base.emergency_stop(true);
  drive_for(base, {0.2, 0.5}, 0.5);  // ignored while engaged
  EXPECT_EQ(motors.motor(1).v, 0);
  EXPECT_EQ(motors.motor(2).v, 0);
  base.emergency_stop(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(motors.motor(1).v, 0) << "released, it waits for a new command";
  drive_for(base, {0.2, 0.0}, 0.3);
  EXPECT_NE(motors.motor(1).v, 0);
}

TEST(SmartMotorDrive, AGarbledPositionReplyIsCountedAndNeverBecomesTicks) {
  MotorsEmulator motors(3);
  WallClock clock;
  SmartMotorConfig c;
  c.device = motors.path();
  SmartMotorDrive base(c, clock);
  std::int64_t last = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (std::chrono::steady_clock::now() < until) {
    base.command({0.3, 0.0});
    const WheelTicks t = base.ticks();
    EXPECT_GE(t.left, last) << "driving forward, the ticks never go back";
    last = t.left;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE(base.status().bad_replies, 3u);
  EXPECT_GT(last, 500);
}

TEST(SmartMotorDrive, AMissingDeviceIsReported) {
  WallClock clock;
  SmartMotorConfig c;
  c.device = "/nonexistent/ttyS9";
  SmartMotorDrive base(c, clock);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_NE(base.status().last_error.find("/nonexistent/ttyS9"), std::string::npos);
  EXPECT_TRUE(base.status().stopped);
}

}  // namespace
}  // namespace aimbot::hal::real
