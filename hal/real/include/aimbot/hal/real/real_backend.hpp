// The `real` backend: the robot's own devices through the drivers of this
// folder, composed behind hal::RobotInterfaces so that the robot program
// that passed CI in simulation drives the robot unchanged.
//
// Time: the computer's monotonic clock (std::chrono::steady_clock, Linux's
// CLOCK_MONOTONIC), in seconds; every driver stamps its readings with it on
// arrival. It is the same clock for every process on the machine, so a
// judge in another process (`aimbot emulate`) can match stamps. advance()
// sleeps to the next control period; the robot program's tick() runs between.
//
// Safety: the drive's own watchdog stops the base when the program stops
// commanding it; the emergency stop input (a GPIO value file) is polled at
// every advance() and holds the base while engaged; the destructor stops the
// base before anything else.
//
// Failure: a device that cannot be opened, or does not answer within the
// devices' startup_timeout_s, is an InputError naming the devices file, the
// device and the driver's reason (the robot does not start half-blind).
// Later faults are the drivers' (reconnect, count, never a stale reading).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aimbot/hal/backend.hpp"
#include "aimbot/hal/real/real_devices.hpp"
#include "aimbot/hal/robot_description.hpp"

namespace aimbot::hal::real {

// The machine's monotonic clock in seconds (the real backend's time).
double monotonic_s();

class RealBackend : public Backend, public Clock {
 public:
  // `stop_requested` (may be null) ends the run at the next advance(): the
  // composition root sets it from SIGINT/SIGTERM. It outlives this.
  RealBackend(const RealDevices& devices, const RobotDescription& robot, const std::atomic<bool>* stop_requested = nullptr);
  ~RealBackend() override;
  RealBackend(const RealBackend&) = delete;
  RealBackend& operator=(const RealBackend&) = delete;

  RobotInterfaces interfaces() override;
  // Sleeps until the next control period. False once a stop was requested.
  bool advance() override;
  Stamp now() const override;

  bool estop_engaged() const { return estop_engaged_; }
  // Each device's counters and the loop's timing, as metric name and value
  // (e.g. "laser_scans", "laser_reconnects", "control_overruns").
  std::vector<std::pair<std::string, double>> health() const;
  // Each device's last error, "device: reason" (none when healthy).
  std::vector<std::string> errors() const;

 private:
  void wait_until_answering() const;
  bool read_estop() const;

  RealDevices devices_;
  const std::atomic<bool>* stop_requested_;
  std::unique_ptr<PwmPanTilt> pan_tilt_;
  std::unique_ptr<OpenNi2Camera> camera_;
  std::unique_ptr<SickLms1xx> laser_;
  std::unique_ptr<MicrostrainGx1> imu_;
  std::unique_ptr<SmartMotorDrive> drive_;  // last: destroyed (stopped) first
  double next_tick_s_ = 0.0;
  std::size_t overruns_ = 0, estop_engagements_ = 0;
  double worst_lateness_s_ = 0.0;
  bool estop_engaged_ = false;
};

}  // namespace aimbot::hal::real
