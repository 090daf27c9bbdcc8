#include "aimbot/hal/real/pwm_pan_tilt.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "aimbot/hal/real/serial_port.hpp"  // DeviceError

namespace aimbot::hal::real {

PwmPanTilt::PwmPanTilt(const PwmPanTiltConfig& config, const RobotDescription& robot, const Clock& clock)
    : config_(config), pan_min_(robot.pan_min_rad), pan_max_(robot.pan_max_rad), tilt_min_(robot.tilt_min_rad),
      tilt_max_(robot.tilt_max_rad), speed_radps_(robot.ptu_speed_radps), clock_(clock) {
  const std::string chip = config_.sysfs_root + "/pwmchip" + std::to_string(config_.chip);
  for (const PwmServo* s : {&config_.pan, &config_.tilt}) {
    std::error_code ec;
    if (!std::filesystem::is_directory(channel_dir(*s), ec)) {
      write(chip + "/export", std::to_string(s->channel));
      if (!std::filesystem::is_directory(channel_dir(*s), ec))
        throw DeviceError(chip + "/export: writing " + std::to_string(s->channel) + " did not create " + channel_dir(*s));
    }
    write(channel_dir(*s) + "/period", std::to_string(std::lround(config_.period_ns)));
    write(channel_dir(*s) + "/duty_cycle", std::to_string(pulse_ns(*s, 0.0)));
    write(channel_dir(*s) + "/enable", "1");
  }
  commanded_at_s_ = clock_.now();
}

PwmPanTilt::~PwmPanTilt() {
  for (const PwmServo* s : {&config_.pan, &config_.tilt}) {
    try {
      write(channel_dir(*s) + "/enable", "0");
    } catch (const DeviceError&) {
      // Gone already: nothing left to disable.
    }
  }
}

std::string PwmPanTilt::channel_dir(const PwmServo& s) const {
  return config_.sysfs_root + "/pwmchip" + std::to_string(config_.chip) + "/pwm" + std::to_string(s.channel);
}

void PwmPanTilt::write(const std::string& file, const std::string& value) const {
  std::ofstream out(file);
  out << value << '\n';
  out.flush();
  if (!out) throw DeviceError(file + ": cannot write '" + value + "'");
}

long PwmPanTilt::pulse_ns(const PwmServo& s, double angle_rad) const {
  const bool pan = &s == &config_.pan;
  const double a = std::clamp(angle_rad, pan ? pan_min_ : tilt_min_, pan ? pan_max_ : tilt_max_);
  const double ns = s.centre_ns + s.sign * s.ns_per_rad * a;
  return std::lround(std::clamp(ns, 0.0, config_.period_ns));
}

double PwmPanTilt::at(const Joint& j, Stamp now) const {
  const double travel = speed_radps_ * std::max(0.0, now - commanded_at_s_);
  const double d = j.target_rad - j.from_rad;
  return std::abs(d) <= travel ? j.target_rad : j.from_rad + std::copysign(travel, d);
}

void PwmPanTilt::command(double pan_rad, double tilt_rad) {
  if (!std::isfinite(pan_rad) || !std::isfinite(tilt_rad)) return;
  const Stamp now = clock_.now();
  const double pan = std::clamp(pan_rad, pan_min_, pan_max_), tilt = std::clamp(tilt_rad, tilt_min_, tilt_max_);
  try {
    write(channel_dir(config_.pan) + "/duty_cycle", std::to_string(pulse_ns(config_.pan, pan)));
    write(channel_dir(config_.tilt) + "/duty_cycle", std::to_string(pulse_ns(config_.tilt, tilt)));
  } catch (const DeviceError& e) {
    // The robot program goes on; the estimate stays on the last command
    // that was written.
    last_error_ = e.what();
    return;
  }
  pan_ = {at(pan_, now), pan};
  tilt_ = {at(tilt_, now), tilt};
  commanded_at_s_ = now;
}

PanTiltState PwmPanTilt::state() const {
  const Stamp now = clock_.now();
  PanTiltState s;
  s.stamp = now;
  s.pan_rad = at(pan_, now);
  s.tilt_rad = at(tilt_, now);
  s.moving = s.pan_rad != pan_.target_rad || s.tilt_rad != tilt_.target_rad;
  return s;
}

}  // namespace aimbot::hal::real
