#include "aimbot/sim/devices/emulated_devices.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/sim/devices/wire_encoding.hpp"

namespace aimbot::sim::devices {
namespace {

namespace fs = std::filesystem;
constexpr int kPan = 0, kTilt = 1;  // PWM channels

std::string sysfs_root(const EmulatedDevicesConfig& c) { return (fs::path(c.folder) / "sysfs").string(); }
std::string channel_dir(const EmulatedDevicesConfig& c, int ch) { return sysfs_root(c) + "/pwmchip0/pwm" + std::to_string(ch); }

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

std::optional<long> read_number(const std::string& path) {
  std::ifstream in(path);
  long v = 0;
  if (!(in >> v)) return std::nullopt;
  return v;
}

}  // namespace

EmulatedDevices::Pty EmulatedDevices::open_pty() {
  Pty p;
  p.master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (p.master < 0 || ::grantpt(p.master) != 0 || ::unlockpt(p.master) != 0)
    throw std::runtime_error(std::string("device emulator: no pseudo-terminal: ") + std::strerror(errno));
  p.slave_path = ::ptsname(p.master);
  return p;
}

EmulatedDevices::EmulatedDevices(const EmulatedDevicesConfig& config, const hal::RobotDescription& robot)
    : config_(config), robot_(robot), lms_(0, config.scan_rate_hz) {
  if (config_.pan_tilt) {
    // The tree the kernel would show once both channels were exported.
    for (const int ch : {kPan, kTilt}) {
      fs::create_directories(channel_dir(config_, ch));
      for (const char* f : {"period", "duty_cycle", "enable"}) write_text(fs::path(channel_dir(config_, ch)) / f, "0\n");
    }
    write_text(fs::path(sysfs_root(config_)) / "pwmchip0" / "export", "");
  }
  if (config_.imu) {
    imu_pty_ = open_pty();
    imu_thread_ = std::thread([this] { serve_imu(); });
  }
  motor_pty_ = open_pty();
  motor_thread_ = std::thread([this] { serve_motors(); });
}

EmulatedDevices::~EmulatedDevices() {
  stop_ = true;
  if (imu_thread_.joinable()) imu_thread_.join();
  if (motor_thread_.joinable()) motor_thread_.join();
  for (const Pty* p : {&imu_pty_, &motor_pty_})
    if (p->master >= 0) ::close(p->master);
}

void EmulatedDevices::publish_imu(const hal::ImuSample& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  imu_sample_ = sample;
}

void EmulatedDevices::set_wheel_ticks(const hal::WheelTicks& ticks) {
  std::lock_guard<std::mutex> lock(mutex_);
  ticks_ = ticks;
}

// Reads what is waiting on a pty's master: false while nobody holds the
// slave open (the driver not started yet, or reconnecting).
static bool read_master(int fd, std::string& bytes) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, 5) != 1) return true;
  if (p.revents & (POLLHUP | POLLERR)) return false;
  char buf[512];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  if (n <= 0) return false;
  bytes.assign(buf, static_cast<std::size_t>(n));
  return true;
}

void EmulatedDevices::serve_imu() {
  std::uint16_t timer = 0;
  while (!stop_) {
    std::string in;
    if (!read_master(imu_pty_.master, in)) {
      ::usleep(20000);
      continue;
    }
    for (const char c : in) {
      if (static_cast<std::uint8_t>(c) != 0x31) continue;  // the only command the driver sends
      hal::ImuSample s;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        s = imu_sample_;
      }
      const auto reply = gx1_euler_accel_rate_reply(s, config_.gx1_accel_gain_scale, config_.gx1_gyro_gain_scale, timer++);
      if (::write(imu_pty_.master, reply.data(), reply.size()) == static_cast<ssize_t>(reply.size())) ++imu_replies_;
    }
  }
}

void EmulatedDevices::execute_motor(int address, const std::string& word) {
  const int m = address == config_.left_address ? 0 : address == config_.right_address ? 1 : -1;
  if (m < 0) return;  // no such motor on the chain: it stays silent
  std::lock_guard<std::mutex> lock(mutex_);
  if (word.rfind("V=", 0) == 0) {
    staged_v_[m] = std::strtol(word.c_str() + 2, nullptr, 10);
  } else if (word == "G") {
    v_[m] = staged_v_[m];
    ++motor_commands_;
  } else if (word == "X") {
    v_[m] = staged_v_[m] = 0;
    ++motor_stops_;
  } else if (word == "RPA") {
    // Motor counts are the wheel's; the right motor is mounted mirrored.
    const long counts = m == 0 ? ticks_.left : (config_.right_reversed ? -ticks_.right : ticks_.right);
    const std::string reply = std::to_string(counts) + "\r";
    if (::write(motor_pty_.master, reply.data(), reply.size()) < 0) return;
  }
}

void EmulatedDevices::serve_motors() {
  int selected = 0;
  std::string word;
  while (!stop_) {
    std::string in;
    if (!read_master(motor_pty_.master, in)) {
      ::usleep(20000);
      continue;
    }
    for (const char ch : in) {
      const auto c = static_cast<std::uint8_t>(ch);
      if (c >= 0x80) {
        selected = c - 0x80;
        word.clear();
      } else if (c == ' ') {
        if (!word.empty()) execute_motor(selected, word);
        word.clear();
      } else if (word.size() < 32) {
        word += static_cast<char>(c);
      }
    }
  }
}

hal::Twist2 EmulatedDevices::commanded_twist() const {
  long v[2];
  {
    std::lock_guard<std::mutex> lock(mutex_);
    v[0] = v_[0];
    v[1] = v_[1];
  }
  const double per_count = 2.0 * M_PI / robot_.encoder_counts_per_rev;
  const double left_radps = static_cast<double>(v[0]) / 65536.0 * config_.motor_sample_rate_hz * per_count;
  const double right_radps = static_cast<double>(v[1]) / 65536.0 * config_.motor_sample_rate_hz * per_count * (config_.right_reversed ? -1.0 : 1.0);
  return {robot_.wheel_radius_m * (left_radps + right_radps) / 2.0, robot_.wheel_radius_m * (right_radps - left_radps) / robot_.track_m};
}

double EmulatedDevices::read_angle(int channel) const {
  const std::optional<long> duty = read_number(channel_dir(config_, channel) + "/duty_cycle");
  return duty ? (static_cast<double>(*duty) - config_.pwm_centre_ns) / config_.pwm_ns_per_rad : 0.0;
}

std::optional<std::pair<double, double>> EmulatedDevices::commanded_pan_tilt() const {
  if (!config_.pan_tilt) return std::nullopt;
  for (const int ch : {kPan, kTilt})
    if (read_number(channel_dir(config_, ch) + "/enable").value_or(0) != 1) return std::nullopt;
  return std::make_pair(read_angle(kPan), read_angle(kTilt));
}

std::string EmulatedDevices::devices_yaml() const {
  const auto q = [](const std::string& s) { return io::yaml_quoted(s); };
  const auto n = [](double v) { return io::yaml_number(v); };
  std::string y = "# The simulated robot's devices, written by `aimbot emulate`.\n";
  y += "control_period_s: 0.02\nstartup_timeout_s: 30\n";
  y += "laser: {host: 127.0.0.1, port: " + std::to_string(lms_.port()) + "}\n";
  if (config_.imu)
    y += "imu: {device: " + q(imu_pty_.slave_path) + ", accel_gain_scale: " + n(config_.gx1_accel_gain_scale) +
         ", gyro_gain_scale: " + n(config_.gx1_gyro_gain_scale) + "}\n";
  y += "drive: {device: " + q(motor_pty_.slave_path) + ", left_address: " + std::to_string(config_.left_address) +
       ", right_address: " + std::to_string(config_.right_address) + ", right_reversed: " + (config_.right_reversed ? "true" : "false") +
       ", sample_rate_hz: " + n(config_.motor_sample_rate_hz) + "}\n";
  if (config_.pan_tilt) {
    const std::string servo = ", centre_ns: " + n(config_.pwm_centre_ns) + ", ns_per_deg: " + n(config_.pwm_ns_per_rad * M_PI / 180.0) + ", sign: 1}";
    y += "pan_tilt: {sysfs_root: " + q(sysfs_root(config_)) + ", chip: 0, pan: {channel: 0" + servo + ", tilt: {channel: 1" + servo + "}\n";
  }
  return y;
}

}  // namespace aimbot::sim::devices
