// SICK LMS1xx (the LMS100 of the original robot) over CoLa-A, the ASCII
// variant of SICK's Command Language (telegram listing "LMS1xx / LMS5xx",
// port 2111): telegrams framed by STX 0x02 and ETX 0x03, fields separated by
// single spaces, numbers in hexadecimal.
//
// This file is the protocol without the socket: framing a byte stream into
// telegrams, the commands the driver sends, and parsing a measurement
// telegram (sSN LMDscandata / sRA LMDscandata) into a hal::LaserScan.
// Parsing never trusts the telegram: every count is checked against the
// fields present and every number against its field's width; a malformed
// telegram is a TelegramError naming the field, never a crash or a reading
// made up.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::hal::real {

class TelegramError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr char kStx = 0x02, kEtx = 0x03;
// No LMS1xx telegram comes near this (1141 beams of two channels is ~12 kB).
inline constexpr std::size_t kMaxTelegramBytes = 64 * 1024;

// The body between STX and ETX.
std::string frame(const std::string& body);

// The commands of a measurement session, in the order the driver sends them.
namespace command {
inline const char* kLogin = "sMN SetAccessMode 03 F4724744";  // authorised client, SICK's default password
inline const char* kReadScanConfig = "sRN LMPscancfg";
inline const char* kStartMeasuring = "sMN LMCstartmeas";
inline const char* kDeviceState = "sRN STlms";                // ready when its status field is 7
inline const char* kSubscribeScans = "sEN LMDscandata 1";
inline const char* kUnsubscribeScans = "sEN LMDscandata 0";
}  // namespace command

// Splits a byte stream into telegram bodies. Bytes outside STX..ETX are
// dropped and counted; a body that grows past kMaxTelegramBytes without its
// ETX is dropped (and counted) and framing restarts at the next STX.
class Framer {
 public:
  void feed(const char* data, std::size_t n);
  std::optional<std::string> next();  // the oldest complete body
  std::size_t dropped_bytes() const { return dropped_bytes_; }
  std::size_t overlong_telegrams() const { return overlong_; }

 private:
  std::string partial_;
  bool in_telegram_ = false;
  std::vector<std::string> ready_;
  std::size_t read_ = 0, dropped_bytes_ = 0, overlong_ = 0;
};

// One measurement telegram, in the device's units converted to SI.
struct ScanTelegram {
  std::uint32_t telegram_counter = 0, scan_counter = 0;
  std::uint32_t time_since_start_us = 0, time_of_transmission_us = 0;
  double scan_frequency_hz = 0.0, measurement_frequency_hz = 0.0;
  double start_angle_rad = 0.0, angle_step_rad = 0.0;  // of the first beam; the device's angles (90 deg ahead), counter-clockwise
  std::vector<float> ranges_m;                         // DIST1, scaled; 0 (no echo) becomes +inf
  std::vector<float> intensities;                      // RSSI1 when sent, else empty
};

// Parses "sSN LMDscandata ..." or "sRA LMDscandata ..." (the body, without
// STX/ETX). TelegramError naming the field otherwise.
ScanTelegram parse_scan_telegram(const std::string& body);

// As the HAL gives it, stamped `stamp` (the host's clock at reception), in
// the laser frame (x ahead: the device's 90 degrees); range limits those of
// the LMS100 (0.01..20 m).
LaserScan to_laser_scan(const ScanTelegram& t, Stamp stamp);

// The scan counter of consecutive telegrams: the next one, a repeat (the
// same scan again) or a jump (scans lost), so a stale or missing reading is
// reported, never passed off as new.
class ScanSequence {
 public:
  enum class Step { kFirst, kNext, kRepeat, kJump };
  Step add(std::uint32_t scan_counter);
  std::size_t repeats() const { return repeats_; }
  std::size_t lost() const { return lost_; }

 private:
  std::optional<std::uint32_t> last_;
  std::size_t repeats_ = 0, lost_ = 0;
};

}  // namespace aimbot::hal::real
