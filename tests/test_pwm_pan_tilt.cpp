// The pan-tilt servos through PWM sysfs (issue 13), on a folder of plain
// files standing in for /sys/class/pwm: the channels set up in the kernel's
// order, angles clamped to the joint limits and written as pulses, the
// open-loop state moving at the PTU's speed, a missing chip refused and a
// failed write kept, not thrown at the robot program.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "aimbot/hal/real/pwm_pan_tilt.hpp"
#include "aimbot/hal/real/serial_port.hpp"
#include "test_util.hpp"

namespace aimbot::hal::real {
namespace {

namespace fs = std::filesystem;

class ManualClock : public Clock {
 public:
  Stamp t = 100.0;
  Stamp now() const override { return t; }
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}

RobotDescription ptu() {
  RobotDescription r;
  r.pan_min_rad = -M_PI / 2;
  r.pan_max_rad = M_PI / 2;
  r.tilt_min_rad = -M_PI / 6;
  r.tilt_max_rad = M_PI / 6;
  r.ptu_speed_radps = 1.0;
  return r;
}

std::string fake_sysfs(const std::string& dir) {
  for (const char* ch : {"pwm0", "pwm1"}) {
    fs::create_directories(fs::path(dir) / "pwmchip0" / ch);
    for (const char* f : {"period", "duty_cycle", "enable"}) test::write_file(dir + "/pwmchip0/" + ch + "/" + f, "0\n");
  }
  test::write_file(dir + "/pwmchip0/export", "");
  return dir;
}

TEST(PwmPanTilt, SetsUpBothChannelsClampsToTheLimitsAndEstimatesTheMotion) {
  const std::string root = fake_sysfs(test::temp_dir("sysfs"));
  ManualClock clock;
  PwmPanTiltConfig c;
  c.sysfs_root = root;
  c.tilt.sign = -1.0;
  {
    PwmPanTilt p(c, ptu(), clock);
    EXPECT_EQ(read(root + "/pwmchip0/pwm0/period"), "20000000");
    EXPECT_EQ(read(root + "/pwmchip0/pwm0/duty_cycle"), "1500000");
    EXPECT_EQ(read(root + "/pwmchip0/pwm1/enable"), "1");
    p.command(M_PI / 4, 1.0);  // tilt beyond its 30 degrees
    EXPECT_EQ(read(root + "/pwmchip0/pwm0/duty_cycle"), "1750000");
    EXPECT_EQ(read(root + "/pwmchip0/pwm1/duty_cycle"), std::to_string(std::lround(1.5e6 - 0.5e6 / (M_PI / 2) * M_PI / 6))) << "clamped, reversed";
    EXPECT_TRUE(p.state().moving);
    clock.t += 0.3;
    EXPECT_NEAR(p.state().pan_rad, 0.3, 1e-12) << "open loop at 1 rad/s";
    clock.t += 1.0;
    const PanTiltState s = p.state();
    EXPECT_FALSE(s.moving);
    EXPECT_NEAR(s.pan_rad, M_PI / 4, 1e-12);
    EXPECT_NEAR(s.tilt_rad, M_PI / 6, 1e-12);
    p.command(std::nan(""), 0.0);
    EXPECT_EQ(read(root + "/pwmchip0/pwm0/duty_cycle"), "1750000") << "NaN ignored";
    fs::remove_all(root + "/pwmchip0/pwm1");
    p.command(0.0, 0.0);  // the tilt channel vanished: kept, not thrown
    EXPECT_NE(p.last_error().find("pwm1"), std::string::npos) << p.last_error();
    EXPECT_NEAR(p.state().pan_rad, M_PI / 4, 1e-12) << "the estimate stays on the last command written";
  }
  EXPECT_EQ(read(root + "/pwmchip0/pwm0/enable"), "0") << "disabled on exit";
}

TEST(PwmPanTilt, AChipThatIsNotThereIsRefusedNamingTheFile) {
  const std::string root = test::temp_dir("none");
  ManualClock clock;
  PwmPanTiltConfig c;
  c.sysfs_root = root;
  try {
    PwmPanTilt p(c, ptu(), clock);
    ADD_FAILURE() << "accepted a missing chip";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("pwmchip0/export"), std::string::npos) << e.what();
  }
  // Export exists but creates nothing (no such channel): refused too.
  test::write_file(root + "/pwmchip0/export", "");
  EXPECT_THROW(PwmPanTilt(c, ptu(), clock), DeviceError);
}

}  // namespace
}  // namespace aimbot::hal::real
