// The simulated robot behind its real devices' wire protocols, so that the
// `real` backend's drivers (hal/real) drive it unchanged: the SICK LMS1xx on
// a loopback TCP port, the 3DM-GX1 IMU and the SmartMotor daisy chain on
// pseudo-terminals, the pan-tilt servos as a PWM sysfs tree in a folder.
// The camera is not emulated: OpenNI2 reaches devices only through its own
// driver plug-ins (the Xtion's or its "Dummy"), not through a wire protocol.
//
// The simulation publishes its readings (publish_*, set_wheel_ticks) and
// reads what the robot commanded (commanded_twist, commanded_pan_tilt);
// each device runs on its own thread. devices_yaml() is the devices file
// the robot's real backend opens them with.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/devices/lms_server.hpp"

namespace aimbot::sim::devices {

struct EmulatedDevicesConfig {
  std::string folder;           // for the sysfs tree; must exist
  double scan_rate_hz = 25.0;   // the LiDAR's, as the telegram reports it
  bool imu = true, pan_tilt = true;
  // The SmartMotors' settings, as the devices file gives them to the driver.
  double motor_sample_rate_hz = 4069.0;
  int left_address = 1, right_address = 2;
  bool right_reversed = true;
  double gx1_accel_gain_scale = 8500.0, gx1_gyro_gain_scale = 10000.0;
  double pwm_centre_ns = 1.5e6, pwm_ns_per_rad = 0.5e6 / (M_PI / 2.0);
};

class EmulatedDevices {
 public:
  // Throws std::runtime_error when a port, pty or folder cannot be made.
  EmulatedDevices(const EmulatedDevicesConfig& config, const hal::RobotDescription& robot);
  ~EmulatedDevices();
  EmulatedDevices(const EmulatedDevices&) = delete;
  EmulatedDevices& operator=(const EmulatedDevices&) = delete;

  void publish_scan(const hal::LaserScan& scan) { lms_.publish(scan); }
  void publish_imu(const hal::ImuSample& sample);
  // The simulated encoders: what the motors answer to RPA.
  void set_wheel_ticks(const hal::WheelTicks& ticks);
  // The body twist of the wheel speeds the motors were last told (zero
  // after X or before any command).
  hal::Twist2 commanded_twist() const;
  // The servo angles the duty cycles ask for; nullopt while not enabled.
  std::optional<std::pair<double, double>> commanded_pan_tilt() const;

  std::string devices_yaml() const;
  // What the robot's drivers did: connections, scans sent, replies.
  int lms_connections() const { return lms_.connections(); }
  std::uint32_t scans_sent() const { return lms_.scans_sent(); }
  std::size_t imu_replies() const { return imu_replies_; }
  std::size_t motor_commands() const { return motor_commands_; }
  std::size_t motor_stops() const { return motor_stops_; }

 private:
  struct Pty {
    int master = -1;
    std::string slave_path;
  };
  static Pty open_pty();
  void serve_imu();
  void serve_motors();
  void execute_motor(int address, const std::string& word);
  double read_angle(int channel) const;

  EmulatedDevicesConfig config_;
  hal::RobotDescription robot_;
  LmsServer lms_;
  Pty imu_pty_, motor_pty_;
  mutable std::mutex mutex_;
  hal::ImuSample imu_sample_;
  hal::WheelTicks ticks_;
  long staged_v_[2] = {0, 0}, v_[2] = {0, 0};  // counts per sample x 65536, left and right motor
  std::atomic<std::size_t> imu_replies_{0}, motor_commands_{0}, motor_stops_{0};
  std::atomic<bool> stop_{false};
  std::thread imu_thread_, motor_thread_;
};

}  // namespace aimbot::sim::devices
