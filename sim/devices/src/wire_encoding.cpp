#include "aimbot/sim/devices/wire_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aimbot::sim::devices {
namespace {

std::string hex(std::uint32_t v) {
  char s[16];
  std::snprintf(s, sizeof s, "%X", v);
  return s;
}

// Two's complement of a signed 32-bit field, as the telegram writes it.
std::string hex_signed(long v) { return hex(static_cast<std::uint32_t>(static_cast<std::int32_t>(v))); }

std::int16_t clamp16(double v) { return static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)); }

void put_word(std::array<std::uint8_t, 23>& r, std::size_t at, std::int16_t w) {
  const auto u = static_cast<std::uint16_t>(w);
  r[at] = static_cast<std::uint8_t>(u >> 8);
  r[at + 1] = static_cast<std::uint8_t>(u & 0xFF);
}

}  // namespace

std::string lms_scan_telegram(const hal::LaserScan& scan, std::uint32_t counter, double scan_rate_hz) {
  constexpr double kTenThousandthsPerRad = 180.0 / M_PI * 10000.0;
  const long start = std::lround((scan.angle_min_rad + M_PI / 2.0) * kTenThousandthsPerRad);
  const long step = std::lround(scan.angle_increment_rad * kTenThousandthsPerRad);
  // Version, device number, serial, device status; telegram and scan
  // counters; time since start and of transmission (us); digital inputs,
  // outputs, reserved; scan and measurement frequency (1/100 Hz, 100 Hz);
  // no encoders; one 16-bit channel.
  std::string t = "sSN LMDscandata 1 1 89A27F 0 0 " + hex(counter) + " " + hex(counter) + " 0 0 0 0 0 0 0 " +
                  hex(static_cast<std::uint32_t>(std::lround(scan_rate_hz * 100.0))) + " 168 0 1 DIST1 3F800000 00000000 " +
                  hex_signed(start) + " " + hex(static_cast<std::uint32_t>(step)) + " " + hex(static_cast<std::uint32_t>(scan.ranges_m.size()));
  for (const float r : scan.ranges_m) {
    const double mm = std::isfinite(r) && r > 0.0f ? std::min(65535.0, std::round(static_cast<double>(r) * 1000.0)) : 0.0;
    t += ' ';
    t += hex(static_cast<std::uint32_t>(mm));
  }
  // No 8-bit channels, position, name, comment, time or event blocks.
  t += " 0 0 0 0 0 0";
  return t;
}

std::array<std::uint8_t, 23> gx1_euler_accel_rate_reply(const hal::ImuSample& s, double accel_gain_scale, double gyro_gain_scale,
                                                        std::uint16_t timer_ticks) {
  // REP-103 roll, pitch, yaw (ZYX) to the device's NED: pitch and yaw
  // change sign, and the y and z components of every vector.
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double per_word_rad = 360.0 / 65536.0 * M_PI / 180.0;
  const double accel = 9.80665 * accel_gain_scale / 32768000.0, gyro = gyro_gain_scale / 32768000.0;
  std::array<std::uint8_t, 23> r{};
  r[0] = 0x31;
  const std::int16_t words[10] = {clamp16(roll / per_word_rad),
                                  clamp16(-pitch / per_word_rad),
                                  clamp16(-yaw / per_word_rad),
                                  clamp16(s.linear_acceleration_mps2.x() / accel),
                                  clamp16(-s.linear_acceleration_mps2.y() / accel),
                                  clamp16(-s.linear_acceleration_mps2.z() / accel),
                                  clamp16(s.angular_velocity_radps.x() / gyro),
                                  clamp16(-s.angular_velocity_radps.y() / gyro),
                                  clamp16(-s.angular_velocity_radps.z() / gyro),
                                  static_cast<std::int16_t>(timer_ticks)};
  std::uint16_t sum = r[0];
  for (int i = 0; i < 10; ++i) {
    put_word(r, 1 + 2 * static_cast<std::size_t>(i), words[i]);
    sum = static_cast<std::uint16_t>(sum + static_cast<std::uint16_t>(words[i]));
  }
  r[21] = static_cast<std::uint8_t>(sum >> 8);
  r[22] = static_cast<std::uint8_t>(sum & 0xFF);
  return r;
}

}  // namespace aimbot::sim::devices
