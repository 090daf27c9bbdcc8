// What the `real` backend drives: one entry per device, each optional (a
// device left out is absent from hal::RobotInterfaces, as on a robot without
// it). Read from the `devices:` block of a scenario, or from a devices file
// it names (`devices: robot_devices.yaml`), so the same scenario runs on the
// original robot or, with `aimbot emulate`'s file, on emulated devices.
//
// Keys (every one optional, unknown keys refused):
//   urdf: FILE                        the robot description (else the scenario's)
//   control_period_s: 0.02            advance()'s period
//   startup_timeout_s: 30             how long each device may take to answer
//   laser: {host, port, connect_timeout_s, reply_timeout_s, ready_timeout_s}
//   imu: {device, baud, rate_hz, reply_timeout_s, accel_gain_scale, gyro_gain_scale}
//   drive: {device, baud, left_address, right_address, right_reversed,
//           sample_rate_hz, accel_mps2, control_rate_hz, watchdog_s, reply_timeout_s}
//   pan_tilt: {sysfs_root, chip, period_ns, pan: {channel, centre_ns, ns_per_deg, sign}, tilt: {...}}
//   camera: {uri, frame_timeout_s}
//   estop: {value_file, engaged_value}   a GPIO sysfs `value` file polled each period
// Relative paths are relative to the file they are written in.
#pragma once

#include <optional>
#include <string>

#include "aimbot/hal/real/microstrain_gx1.hpp"
#include "aimbot/hal/real/openni2_camera.hpp"
#include "aimbot/hal/real/pwm_pan_tilt.hpp"
#include "aimbot/hal/real/sick_lms1xx.hpp"
#include "aimbot/hal/real/smartmotor_drive.hpp"

namespace aimbot::io {
class CheckedYaml;
}

namespace aimbot::hal::real {

// The emergency stop input: engaged while value_file reads engaged_value
// (a GPIO line's sysfs `value`: "0" or "1"). A file that cannot be read
// counts as engaged: a broken stop wire must stop the robot.
struct EstopInput {
  std::string value_file;
  std::string engaged_value = "1";
};

struct RealDevices {
  std::string source;  // the file the devices came from (for messages)
  std::string urdf;    // empty: the scenario's robot description
  double control_period_s = 0.02;
  double startup_timeout_s = 30.0;
  std::optional<SickLms1xxConfig> laser;
  std::optional<Gx1Config> imu;
  std::optional<SmartMotorConfig> drive;  // wheel radius, track and counts come from the URDF
  std::optional<PwmPanTiltConfig> pan_tilt;
  std::optional<OpenNi2Config> camera;
  std::optional<EstopInput> estop;
};

// Reads a devices mapping; InputError naming the file and key on bad values
// or unknown keys. `base_dir` resolves relative paths.
RealDevices read_real_devices(const io::CheckedYaml& y, const std::string& base_dir);
// The same from a file of its own.
RealDevices load_real_devices(const std::string& path);

}  // namespace aimbot::hal::real
