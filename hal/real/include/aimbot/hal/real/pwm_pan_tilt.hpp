// The pan-tilt unit's two hobby servos through Linux PWM sysfs (issue 13), a
// hal::PanTilt. Each servo is a channel of pwmchip<chip> under sysfs_root
// (configurable, so tests use a folder of plain files): exported when its
// pwm<channel> folder is missing, then period, duty cycle and enable written
// in that order (the kernel refuses a duty cycle longer than the period), in
// nanoseconds. The angle maps linearly to the pulse: centre_ns at 0,
// ns_per_rad either side, `sign` for a servo mounted the other way round.
// Commands are clamped to the robot description's joint limits. Servos say
// nothing back, so state() is the open-loop estimate: each joint moving
// towards its target at the description's PTU speed, `moving` until both
// arrive.
// Failure: a sysfs file that cannot be written at construction (the servos
// are not there) is a DeviceError naming it; at a command it is kept in
// last_error() and the estimate stays on the last command written (the robot
// program never sees an exception from it). The destructor disables both
// channels.
#pragma once

#include <cmath>
#include <string>

#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/robot_description.hpp"

namespace aimbot::hal::real {

struct PwmServo {
  int channel = 0;
  double centre_ns = 1.5e6;
  double ns_per_rad = 0.5e6 / (M_PI / 2.0);  // 1.0 to 2.0 ms over -90 to +90 degrees
  double sign = 1.0;
};

struct PwmPanTiltConfig {
  std::string sysfs_root = "/sys/class/pwm";
  int chip = 0;
  double period_ns = 20e6;  // 50 Hz
  PwmServo pan{0}, tilt{1};
};

class PwmPanTilt : public PanTilt {
 public:
  // Limits and speed from `robot`; `clock` outlives this.
  PwmPanTilt(const PwmPanTiltConfig& config, const RobotDescription& robot, const Clock& clock);
  ~PwmPanTilt() override;
  PwmPanTilt(const PwmPanTilt&) = delete;
  PwmPanTilt& operator=(const PwmPanTilt&) = delete;

  void command(double pan_rad, double tilt_rad) override;
  PanTiltState state() const override;
  // The pulse written for an angle (ns), after clamping.
  long pulse_ns(const PwmServo& s, double angle_rad) const;
  const std::string& last_error() const { return last_error_; }

 private:
  struct Joint {
    double from_rad = 0.0, target_rad = 0.0;
  };
  double at(const Joint& j, Stamp now) const;
  std::string channel_dir(const PwmServo& s) const;
  void write(const std::string& file, const std::string& value) const;
  PwmPanTiltConfig config_;
  double pan_min_, pan_max_, tilt_min_, tilt_max_, speed_radps_;
  const Clock& clock_;
  Joint pan_, tilt_;
  Stamp commanded_at_s_ = 0.0;
  std::string last_error_;
};

}  // namespace aimbot::hal::real
