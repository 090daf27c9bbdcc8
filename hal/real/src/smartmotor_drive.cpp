#include "aimbot/hal/real/smartmotor_drive.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "aimbot/hal/real/serial_port.hpp"

namespace aimbot::hal::real {
namespace {

void send(SerialPort& port, int address, const std::string& commands) {
  std::string bytes(1, static_cast<char>(0x80 + address));
  bytes += commands;
  port.write(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

// "RPA": a signed decimal ended by CR; nullopt when late or not a number.
std::optional<long> read_position(SerialPort& port, int address, double timeout_s) {
  send(port, address, "RPA ");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::string line;
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    std::uint8_t c = 0;
    if (left <= 0 || port.read_exact(&c, 1, left) != 1) return std::nullopt;
    if (c == '\r') break;
    if (line.size() > 16) return std::nullopt;
    line += static_cast<char>(c);
  }
  char* end = nullptr;
  const long v = std::strtol(line.c_str(), &end, 10);
  if (line.empty() || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace

long smartmotor_velocity(double wheel_radps, const SmartMotorConfig& c) {
  const double counts_per_s = wheel_radps * c.counts_per_rev / (2.0 * M_PI);
  return std::lround(counts_per_s / c.sample_rate_hz * 65536.0);
}

SmartMotorDrive::SmartMotorDrive(const SmartMotorConfig& config, const Clock& clock) : config_(config), clock_(clock) {
  worker_.start([this] { run(); });
}

SmartMotorDrive::~SmartMotorDrive() { worker_.stop(); }

void SmartMotorDrive::command(const Twist2& twist) {
  std::lock_guard<std::mutex> lock(mutex_);
  shared_.twist = twist;
  shared_.commanded_at_s = clock_.now();
}

WheelTicks SmartMotorDrive::ticks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shared_.ticks;
}

void SmartMotorDrive::emergency_stop(bool engaged) {
  std::lock_guard<std::mutex> lock(mutex_);
  shared_.estop = engaged;
  // A stop released does not restart an old command: the next one does.
  if (!engaged) shared_.commanded_at_s = -1e9;
}

void SmartMotorDrive::run() {
  while (!worker_.stopping()) {
    try {
      SerialPort port(config_.device, config_.baud);
      drive(port);
    } catch (const DeviceError& e) {
      worker_.update([&](SmartMotorStatus& s) {
        s.last_error = e.what();
        s.stopped = true;
      });
    }
    worker_.pause(config_.reopen_period_s);
  }
}

void SmartMotorDrive::drive(SerialPort& port) {
  using namespace std::chrono;
  const auto period = duration_cast<steady_clock::duration>(duration<double>(1.0 / config_.control_rate_hz));
  const long accel = std::lround(config_.accel_mps2 / config_.wheel_radius_m * config_.counts_per_rev / (2.0 * M_PI) /
                                 (config_.sample_rate_hz * config_.sample_rate_hz) * 65536.0);
  const auto stop_both = [&] {
    send(port, config_.left_address, "X ");
    send(port, config_.right_address, "X ");
  };
  bool moving = false;
  auto next = steady_clock::now();
  while (!worker_.stopping()) {
    Shared now_state;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      now_state = shared_;
    }
    const bool stale = clock_.now() - now_state.commanded_at_s > config_.watchdog_s;
    if (now_state.estop || stale) {
      if (moving) {
        stop_both();
        worker_.update([&](SmartMotorStatus& s) {
          s.stopped = true;
          if (!now_state.estop) ++s.watchdog_stops;
        });
      }
      moving = false;
    } else {
      const double v = now_state.twist.linear_mps, w = now_state.twist.angular_radps;
      const double left_radps = (v - 0.5 * config_.track_m * w) / config_.wheel_radius_m;
      const double right_radps = (v + 0.5 * config_.track_m * w) / config_.wheel_radius_m * (config_.right_reversed ? -1.0 : 1.0);
      send(port, config_.left_address, "MV A=" + std::to_string(accel) + " V=" + std::to_string(smartmotor_velocity(left_radps, config_)) + " G ");
      send(port, config_.right_address, "MV A=" + std::to_string(accel) + " V=" + std::to_string(smartmotor_velocity(right_radps, config_)) + " G ");
      moving = true;
      worker_.update([](SmartMotorStatus& s) {
        s.stopped = false;
        ++s.commands;
      });
    }
    const std::optional<long> left = read_position(port, config_.left_address, config_.reply_timeout_s);
    const std::optional<long> right = read_position(port, config_.right_address, config_.reply_timeout_s);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Shared& s = shared_;
      if (left && !s.left0) s.left0 = *left;
      if (right && !s.right0) s.right0 = *right;
      s.ticks.stamp = clock_.now();
      if (left) s.ticks.left = *left - *s.left0;
      if (right) s.ticks.right = (*right - *s.right0) * (config_.right_reversed ? -1 : 1);
    }
    worker_.update([&](SmartMotorStatus& s) {
      s.position_reads += static_cast<std::size_t>(left.has_value()) + static_cast<std::size_t>(right.has_value());
      s.bad_replies += static_cast<std::size_t>(!left) + static_cast<std::size_t>(!right);
    });
    if (!left || !right) port.flush_input();
    next += period;
    std::this_thread::sleep_until(next);
  }
  stop_both();  // on exit
  worker_.update([](SmartMotorStatus& s) { s.stopped = true; });
}

}  // namespace aimbot::hal::real
