#include "aimbot/hal/real/microstrain_gx1.hpp"

#include <chrono>
#include <cmath>

#include <Eigen/Geometry>

#include "aimbot/hal/real/serial_port.hpp"

namespace aimbot::hal::real {
namespace {

std::int16_t word(const std::uint8_t* p) { return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] << 8 | p[1])); }

}  // namespace

std::optional<ImuSample> decode_gx1_euler_accel_rate(const std::array<std::uint8_t, kGx1EulerAccelRateBytes>& r, const Gx1Config& c,
                                                     Stamp stamp) {
  if (r[0] != kGx1EulerAccelRate) return std::nullopt;
  std::uint16_t sum = r[0];
  for (std::size_t i = 1; i + 2 < r.size(); i += 2) sum = static_cast<std::uint16_t>(sum + static_cast<std::uint16_t>(r[i] << 8 | r[i + 1]));
  if (sum != static_cast<std::uint16_t>(r[21] << 8 | r[22])) return std::nullopt;
  const double deg = 360.0 / 65536.0 * M_PI / 180.0;
  const double roll = word(&r[1]) * deg, pitch = word(&r[3]) * deg, yaw = word(&r[5]) * deg;
  const double accel = 9.80665 * c.accel_gain_scale / 32768000.0, gyro = c.gyro_gain_scale / 32768000.0;
  ImuSample s;
  s.stamp = stamp;
  // Device (x ahead, y right, z down) to REP-103 (x ahead, y left, z up):
  // y and z change sign, and so do pitch and yaw.
  s.linear_acceleration_mps2 = {word(&r[7]) * accel, -word(&r[9]) * accel, -word(&r[11]) * accel};
  s.angular_velocity_radps = {word(&r[13]) * gyro, -word(&r[15]) * gyro, -word(&r[17]) * gyro};
  s.orientation = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return s;
}

MicrostrainGx1::MicrostrainGx1(const Gx1Config& config, const Clock& clock) : config_(config), clock_(clock) {
  worker_.start([this] { run(); });
}

MicrostrainGx1::~MicrostrainGx1() { worker_.stop(); }

std::optional<ImuSample> MicrostrainGx1::take_sample() { return worker_.take(); }

Gx1Status MicrostrainGx1::status() const { return worker_.status(); }

void MicrostrainGx1::run() {
  using namespace std::chrono;
  const auto period = duration_cast<steady_clock::duration>(duration<double>(1.0 / config_.rate_hz));
  while (!worker_.stopping()) {
    try {
      SerialPort port(config_.device, config_.baud);
      worker_.update([](Gx1Status& s) { ++s.opens; });
      auto next = steady_clock::now();
      while (!worker_.stopping()) {
        std::array<std::uint8_t, kGx1EulerAccelRateBytes> reply{};
        const std::uint8_t ask = kGx1EulerAccelRate;
        port.write(&ask, 1);
        const std::size_t got = port.read_exact(reply.data(), reply.size(), config_.reply_timeout_s);
        const Stamp stamp = clock_.now();
        const std::optional<ImuSample> sample = got < reply.size() ? std::nullopt : decode_gx1_euler_accel_rate(reply, config_, stamp);
        if (sample) worker_.publish(*sample);
        worker_.update([&](Gx1Status& s) {
          if (got < reply.size()) ++s.timeouts;
          else if (sample) ++s.samples;
          else ++s.bad_checksum;
        });
        if (!sample) port.flush_input();  // resynchronise on the next reply
        next += period;
        std::this_thread::sleep_until(next);
      }
    } catch (const DeviceError& e) {
      worker_.update([&](Gx1Status& s) { s.last_error = e.what(); });
    }
    worker_.pause(config_.reopen_period_s);
  }
}

}  // namespace aimbot::hal::real
