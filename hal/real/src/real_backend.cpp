#include "aimbot/hal/real/real_backend.hpp"

#include <chrono>
#include <fstream>
#include <thread>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/real/serial_port.hpp"

namespace aimbot::hal::real {
namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

double monotonic_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

RealBackend::RealBackend(const RealDevices& devices, const RobotDescription& robot, const std::atomic<bool>* stop_requested)
    : devices_(devices), stop_requested_(stop_requested) {
  // The pan-tilt first: the camera reads its state for T_base_camera.
  // Constructors that cannot reach their device throw DeviceError: that is
  // the user's wiring or configuration, named with the device.
  const auto opened = [&](const char* device, auto make) {
    try {
      return make();
    } catch (const DeviceError& e) {
      throw input_error(devices_.source, std::string("devices.") + device, e.what());
    }
  };
  if (devices_.pan_tilt) pan_tilt_ = opened("pan_tilt", [&] { return std::make_unique<PwmPanTilt>(*devices_.pan_tilt, robot, *this); });
  if (devices_.camera)
    camera_ = opened("camera", [&] { return std::make_unique<OpenNi2Camera>(*devices_.camera, robot, pan_tilt_.get(), *this); });
  if (devices_.laser) laser_ = std::make_unique<SickLms1xx>(*devices_.laser, *this);
  if (devices_.imu) imu_ = std::make_unique<MicrostrainGx1>(*devices_.imu, *this);
  if (devices_.drive) {
    // The wheels are the robot description's: one source for the stack's
    // odometry and the motors' units.
    SmartMotorConfig c = *devices_.drive;
    c.wheel_radius_m = robot.wheel_radius_m;
    c.track_m = robot.track_m;
    c.counts_per_rev = robot.encoder_counts_per_rev;
    drive_ = std::make_unique<SmartMotorDrive>(c, *this);
  }
  estop_engaged_ = read_estop();
  if (estop_engaged_ && drive_) drive_->emergency_stop(true);
  wait_until_answering();
  next_tick_s_ = now();
}

RealBackend::~RealBackend() {
  if (drive_) drive_->command({});
  drive_.reset();  // sends X to both motors before the sensors go
}

void RealBackend::wait_until_answering() const {
  const double deadline = monotonic_s() + devices_.startup_timeout_s;
  for (;;) {
    const bool laser_ok = !laser_ || laser_->status().scans > 0;
    const bool imu_ok = !imu_ || imu_->status().samples > 0;
    const bool drive_ok = !drive_ || drive_->status().position_reads > 0;
    if (laser_ok && imu_ok && drive_ok) return;
    if (stop_requested_ && *stop_requested_) throw InputError(devices_.source + ": stopped before every device answered");
    if (monotonic_s() > deadline) {
      const auto why = [](const std::string& e) { return e.empty() ? std::string("no answer") : e; };
      const std::string in = " within startup_timeout_s (" + std::to_string(devices_.startup_timeout_s) + " s): ";
      if (!laser_ok) throw input_error(devices_.source, "devices.laser", "no scan" + in + why(laser_->status().last_error));
      if (!imu_ok) throw input_error(devices_.source, "devices.imu", "no sample" + in + why(imu_->status().last_error));
      throw input_error(devices_.source, "devices.drive", "no position read back" + in + why(drive_->status().last_error));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool RealBackend::read_estop() const {
  if (!devices_.estop) return false;
  std::ifstream in(devices_.estop->value_file);
  std::string v;
  if (!in || !std::getline(in, v)) return true;  // a broken stop input stops the robot
  return trimmed(v) == devices_.estop->engaged_value;
}

RobotInterfaces RealBackend::interfaces() {
  RobotInterfaces r;
  r.clock = this;
  r.drive = drive_.get();
  r.laser = laser_.get();
  r.camera = camera_.get();
  r.imu = imu_.get();
  r.pan_tilt = pan_tilt_.get();
  return r;
}

bool RealBackend::advance() {
  if (stop_requested_ && *stop_requested_) return false;
  next_tick_s_ += devices_.control_period_s;
  const double late_s = now() - next_tick_s_;
  if (late_s > 0.0) {
    // The program's tick took longer than a period: start the next one now
    // rather than run several back to back to catch up.
    ++overruns_;
    worst_lateness_s_ = std::max(worst_lateness_s_, late_s);
    next_tick_s_ = now();
  } else {
    std::this_thread::sleep_for(std::chrono::duration<double>(-late_s));
  }
  // Only a change reaches the drive: releasing the stop also forgets the
  // last command, which must not happen every period.
  const bool engaged = read_estop();
  if (engaged != estop_engaged_) {
    if (engaged) ++estop_engagements_;
    if (drive_) drive_->emergency_stop(engaged);
    estop_engaged_ = engaged;
  }
  return !(stop_requested_ && *stop_requested_);
}

Stamp RealBackend::now() const { return monotonic_s(); }

std::vector<std::pair<std::string, double>> RealBackend::health() const {
  std::vector<std::pair<std::string, double>> h;
  const auto put = [&h](const char* name, double v) { h.emplace_back(name, v); };
  put("control_overruns", static_cast<double>(overruns_));
  put("control_worst_lateness_s", worst_lateness_s_);
  put("estop_engagements", static_cast<double>(estop_engagements_));
  if (laser_) {
    const SickLms1xxStatus s = laser_->status();
    put("laser_scans", static_cast<double>(s.scans));
    put("laser_connections", static_cast<double>(s.connections));
    put("laser_malformed", static_cast<double>(s.malformed));
    put("laser_repeats", static_cast<double>(s.repeats));
    put("laser_lost", static_cast<double>(s.lost));
  }
  if (imu_) {
    const Gx1Status s = imu_->status();
    put("imu_samples", static_cast<double>(s.samples));
    put("imu_bad_checksum", static_cast<double>(s.bad_checksum));
    put("imu_timeouts", static_cast<double>(s.timeouts));
  }
  if (drive_) {
    const SmartMotorStatus s = drive_->status();
    put("drive_commands", static_cast<double>(s.commands));
    put("drive_position_reads", static_cast<double>(s.position_reads));
    put("drive_bad_replies", static_cast<double>(s.bad_replies));
    put("drive_watchdog_stops", static_cast<double>(s.watchdog_stops));
  }
  if (camera_) {
    const OpenNi2Camera::Status s = camera_->status();
    put("camera_frames", static_cast<double>(s.frames));
    put("camera_timeouts", static_cast<double>(s.timeouts));
  }
  return h;
}

std::vector<std::string> RealBackend::errors() const {
  std::vector<std::string> e;
  if (laser_ && !laser_->status().last_error.empty()) e.push_back("laser: " + laser_->status().last_error);
  if (imu_ && !imu_->status().last_error.empty()) e.push_back("imu: " + imu_->status().last_error);
  if (drive_ && !drive_->status().last_error.empty()) e.push_back("drive: " + drive_->status().last_error);
  if (pan_tilt_ && !pan_tilt_->last_error().empty()) e.push_back("pan_tilt: " + pan_tilt_->last_error());
  return e;
}

}  // namespace aimbot::hal::real
