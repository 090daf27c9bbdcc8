#include <cmath>
#include <filesystem>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/real/real_devices.hpp"
#include "aimbot/io/checked_yaml.hpp"

namespace aimbot::hal::real {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

std::string resolve(const std::string& base_dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(base_dir) / p).lexically_normal().string();
}

SickLms1xxConfig read_laser(const io::CheckedYaml& y) {
  SickLms1xxConfig c;
  c.host = y.string("host", c.host);
  c.port = y.integer("port", c.port, 1, 65535);
  c.connect_timeout_s = y.number("connect_timeout_s", c.connect_timeout_s, 0.01, 60.0);
  c.reply_timeout_s = y.number("reply_timeout_s", c.reply_timeout_s, 0.01, 60.0);
  c.ready_timeout_s = y.number("ready_timeout_s", c.ready_timeout_s, 0.01, 600.0);
  c.reconnect_period_s = y.number("reconnect_period_s", c.reconnect_period_s, 0.01, 60.0);
  return c;
}

Gx1Config read_imu(const io::CheckedYaml& y, const std::string& base_dir) {
  Gx1Config c;
  c.device = resolve(base_dir, y.string("device", c.device));
  c.baud = y.integer("baud", c.baud, 1200, 921600);
  c.rate_hz = y.number("rate_hz", c.rate_hz, 1.0, 1000.0);
  c.reply_timeout_s = y.number("reply_timeout_s", c.reply_timeout_s, 0.001, 10.0);
  c.reopen_period_s = y.number("reopen_period_s", c.reopen_period_s, 0.01, 60.0);
  c.accel_gain_scale = y.number("accel_gain_scale", c.accel_gain_scale, 1.0, 1e6);
  c.gyro_gain_scale = y.number("gyro_gain_scale", c.gyro_gain_scale, 1.0, 1e6);
  return c;
}

SmartMotorConfig read_drive(const io::CheckedYaml& y, const std::string& base_dir) {
  SmartMotorConfig c;
  c.device = resolve(base_dir, y.string("device", c.device));
  c.baud = y.integer("baud", c.baud, 1200, 921600);
  c.left_address = y.integer("left_address", c.left_address, 1, 120);
  c.right_address = y.integer("right_address", c.right_address, 1, 120);
  if (c.left_address == c.right_address) throw input_error(y.file(), y.where("right_address"), "the same address as left_address");
  c.right_reversed = y.boolean("right_reversed", c.right_reversed);
  c.sample_rate_hz = y.number("sample_rate_hz", c.sample_rate_hz, 1.0, 1e5);
  c.accel_mps2 = y.number("accel_mps2", c.accel_mps2, 0.01, 20.0);
  c.control_rate_hz = y.number("control_rate_hz", c.control_rate_hz, 1.0, 200.0);
  c.watchdog_s = y.number("watchdog_s", c.watchdog_s, 0.01, 5.0);
  c.reply_timeout_s = y.number("reply_timeout_s", c.reply_timeout_s, 0.001, 10.0);
  c.reopen_period_s = y.number("reopen_period_s", c.reopen_period_s, 0.01, 60.0);
  return c;
}

PwmServo read_servo(const io::CheckedYaml& y, PwmServo s) {
  s.channel = y.integer("channel", s.channel, 0, 1023);
  s.centre_ns = y.number("centre_ns", s.centre_ns, 1e3, 1e9);
  s.ns_per_rad = y.number("ns_per_deg", s.ns_per_rad * kDeg, 1.0, 1e8) / kDeg;
  s.sign = y.number("sign", s.sign, -1.0, 1.0);
  if (s.sign != 1.0 && s.sign != -1.0) throw input_error(y.file(), y.where("sign"), "must be 1 or -1");
  return s;
}

PwmPanTiltConfig read_pan_tilt(const io::CheckedYaml& y, const std::string& base_dir) {
  PwmPanTiltConfig c;
  c.sysfs_root = resolve(base_dir, y.string("sysfs_root", c.sysfs_root));
  c.chip = y.integer("chip", c.chip, 0, 1023);
  c.period_ns = y.number("period_ns", c.period_ns, 1e5, 1e9);
  c.pan = read_servo(y.child("pan"), c.pan);
  c.tilt = read_servo(y.child("tilt"), c.tilt);
  if (c.pan.channel == c.tilt.channel) throw input_error(y.file(), y.where("tilt"), "the same PWM channel as pan");
  return c;
}

OpenNi2Config read_camera(const io::CheckedYaml& y) {
  OpenNi2Config c;
  c.uri = y.string("uri", c.uri);
  c.frame_timeout_s = y.number("frame_timeout_s", c.frame_timeout_s, 0.01, 60.0);
  return c;
}

EstopInput read_estop(const io::CheckedYaml& y, const std::string& base_dir) {
  EstopInput e;
  e.value_file = resolve(base_dir, y.string("value_file"));
  e.engaged_value = y.string("engaged_value", e.engaged_value);
  return e;
}

}  // namespace

RealDevices read_real_devices(const io::CheckedYaml& y, const std::string& base_dir) {
  RealDevices d;
  d.source = y.file();
  if (y.has("urdf")) d.urdf = resolve(base_dir, y.string("urdf"));
  d.control_period_s = y.number("control_period_s", d.control_period_s, 0.001, 1.0);
  d.startup_timeout_s = y.number("startup_timeout_s", d.startup_timeout_s, 0.1, 600.0);
  if (y.has("laser")) d.laser = read_laser(y.child("laser"));
  if (y.has("imu")) d.imu = read_imu(y.child("imu"), base_dir);
  if (y.has("drive")) d.drive = read_drive(y.child("drive"), base_dir);
  if (y.has("pan_tilt")) d.pan_tilt = read_pan_tilt(y.child("pan_tilt"), base_dir);
  if (y.has("camera")) d.camera = read_camera(y.child("camera"));
  if (y.has("estop")) d.estop = read_estop(y.child("estop"), base_dir);
  y.reject_unknown_keys();
  return d;
}

RealDevices load_real_devices(const std::string& path) {
  return read_real_devices(io::CheckedYaml::load_file(path), fs::path(path).parent_path().string());
}

}  // namespace aimbot::hal::real
