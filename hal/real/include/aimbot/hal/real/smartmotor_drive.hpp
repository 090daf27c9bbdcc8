// The drive base of the original robot (issue 13): two Animatics SmartMotors
// on one RS-232 daisy chain (9600 8N1), addressed by a byte 0x80 + n before
// each command, echo off, commands in ASCII ended by a space. A hal::DriveBase.
//
// A worker at control_rate_hz turns the newest twist into wheel speeds
// (differential drive: track and wheel radius from the robot description)
// and sends each motor velocity mode with its acceleration and velocity
// ("MV A=<a> V=<v> G", SmartMotor units: counts per sample times 65536, at
// sample_rate_hz), then reads each one's position ("RPA", answered by a
// signed decimal and CR) for the encoder ticks.
// Safety: no command for watchdog_s (200 ms), or the emergency stop, stops
// both motors ("X": decelerate to rest) and holds them until a new command
// (after the stop is released); so does the destructor. A position reply that
// is late or not a number is counted and the ticks keep their last value;
// they are never made up.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/real/device_worker.hpp"

namespace aimbot::hal::real {

struct SmartMotorConfig {
  std::string device = "/dev/ttyS0";
  int baud = 9600;
  int left_address = 1, right_address = 2;  // the motors' n (address byte 0x80 + n)
  bool right_reversed = true;               // mounted mirrored: positive counts drive it backwards
  double wheel_radius_m = 0.15, track_m = 0.5;
  int counts_per_rev = 4000;                // of the wheel
  double sample_rate_hz = 4069.0;           // the SmartMotor's servo rate (the V and A units)
  double accel_mps2 = 1.0;                  // wheel rim acceleration sent as A
  double control_rate_hz = 20.0;
  double watchdog_s = 0.2;
  double reply_timeout_s = 0.1;
  double reopen_period_s = 1.0;
};

struct SmartMotorStatus {
  bool stopped = true;            // both motors told to stop and not yet driven again
  std::size_t commands = 0, position_reads = 0, bad_replies = 0, watchdog_stops = 0;
  std::string last_error;
};

// The SmartMotor velocity for a wheel speed (rad/s): counts per sample * 65536.
long smartmotor_velocity(double wheel_radps, const SmartMotorConfig& c);

class SmartMotorDrive : public DriveBase {
 public:
  SmartMotorDrive(const SmartMotorConfig& config, const Clock& clock);  // clock outlives this
  ~SmartMotorDrive() override;  // stops both motors
  SmartMotorDrive(const SmartMotorDrive&) = delete;
  SmartMotorDrive& operator=(const SmartMotorDrive&) = delete;

  void command(const Twist2& twist) override;
  WheelTicks ticks() const override;
  // While engaged the motors stay stopped and commands are ignored.
  void emergency_stop(bool engaged);
  SmartMotorStatus status() const { return worker_.status(); }

 private:
  // What the robot program and the worker share (under mutex_).
  struct Shared {
    Twist2 twist;
    Stamp commanded_at_s = -1e9;
    bool estop = false;
    std::optional<long> left0, right0;  // the first positions read
    WheelTicks ticks;
  };
  void run();
  void drive(class SerialPort& port);
  SmartMotorConfig config_;
  const Clock& clock_;
  mutable std::mutex mutex_;
  Shared shared_;
  DeviceWorker<WheelTicks, SmartMotorStatus> worker_;  // its thread and status; last: stopped first
};

}  // namespace aimbot::hal::real
