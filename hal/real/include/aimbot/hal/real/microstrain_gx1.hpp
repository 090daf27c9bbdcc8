// The Microstrain 3DM-GX1 IMU (issue 13), a hal::Imu over a serial port.
// A worker thread polls the device at rate_hz with command 0x31
// ("gyro-stabilised Euler angles and accel and rate vectors", 23 bytes back):
// header byte 0x31, big-endian int16 roll, pitch, yaw (360/65536 deg), accel
// x, y, z (/ (32768000 / accel_gain_scale) g), angular rate x, y, z
// (/ (32768000 / gyro_gain_scale) rad/s), timer ticks (6.5536 ms), and a
// 16-bit checksum: the header byte plus the sum of the ten int16 words.
// The device's axes are x ahead, y right, z down, its orientation against
// north-east-down; the sample is given in REP-103's axes (x ahead, y left,
// z up), its orientation against north-west-up (yaw 0 facing magnetic north,
// counter-clockwise positive).
// Failure: a reply with the wrong header or checksum, or short (the device
// did not answer within reply_timeout_s), is counted, the input flushed and
// nothing passed on; take_sample() never returns a reading twice. A device
// that is gone is reopened every reopen_period_s.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/real/device_worker.hpp"

namespace aimbot::hal::real {

struct Gx1Config {
  std::string device = "/dev/ttyUSB0";
  int baud = 38400;
  double rate_hz = 100.0;
  double reply_timeout_s = 0.05;
  double reopen_period_s = 1.0;
  // The device's EEPROM values (addresses 230 and 130); these are the
  // factory's usual ones.
  double accel_gain_scale = 8500.0;
  double gyro_gain_scale = 10000.0;
};

inline constexpr std::uint8_t kGx1EulerAccelRate = 0x31;
inline constexpr std::size_t kGx1EulerAccelRateBytes = 23;

// One reply decoded; nullopt when its header or checksum is wrong.
std::optional<ImuSample> decode_gx1_euler_accel_rate(const std::array<std::uint8_t, kGx1EulerAccelRateBytes>& reply, const Gx1Config& c,
                                                     Stamp stamp);

struct Gx1Status {
  std::size_t samples = 0, bad_checksum = 0, timeouts = 0, opens = 0;
  std::string last_error;
};

class MicrostrainGx1 : public Imu {
 public:
  MicrostrainGx1(const Gx1Config& config, const Clock& clock);  // clock outlives this
  ~MicrostrainGx1() override;
  MicrostrainGx1(const MicrostrainGx1&) = delete;
  MicrostrainGx1& operator=(const MicrostrainGx1&) = delete;

  std::optional<ImuSample> take_sample() override;
  Gx1Status status() const;

 private:
  void run();
  Gx1Config config_;
  const Clock& clock_;
  DeviceWorker<ImuSample, Gx1Status> worker_;  // last: stopped first
};

}  // namespace aimbot::hal::real
