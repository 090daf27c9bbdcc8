#include "aimbot/hal/real/cola_a.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace aimbot::hal::real {
namespace {

constexpr double kTenThousandthDegRad = M_PI / 180.0 / 10000.0;

// The fields of a telegram body, each read once, in order; every read names
// its field when the telegram ends early or the field is not what it must be.
class Fields {
 public:
  explicit Fields(const std::string& body) {
    std::size_t i = 0;
    while (i < body.size()) {
      while (i < body.size() && body[i] == ' ') ++i;
      const std::size_t j = body.find(' ', i);
      const std::size_t end = j == std::string::npos ? body.size() : j;
      if (end > i) tokens_.push_back(body.substr(i, end - i));
      i = end;
    }
  }
  std::size_t left() const { return tokens_.size() - at_; }
  const std::string& word(const char* field) {
    if (at_ >= tokens_.size()) throw TelegramError(std::string("LMDscandata: ends before ") + field);
    return tokens_[at_++];
  }
  // An unsigned hexadecimal field of at most `bits` bits.
  std::uint64_t hex(const char* field, int bits) {
    const std::string& w = word(field);
    if (w.empty() || w.size() > static_cast<std::size_t>(bits / 4)) bad(field, w);
    std::uint64_t v = 0;
    for (const char c : w) {
      int d;
      if (c >= '0' && c <= '9') d = c - '0';
      else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
      else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
      else bad(field, w);
      v = v * 16 + static_cast<std::uint64_t>(d);
    }
    return v;
  }
  // IEEE-754 single precision, sent as its 32 bits in hexadecimal.
  float real32(const char* field) {
    const auto bits = static_cast<std::uint32_t>(hex(field, 32));
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (!std::isfinite(f)) throw TelegramError(std::string("LMDscandata: ") + field + " is not a finite number");
    return f;
  }
  // Two's complement, 32 bits.
  std::int32_t int32(const char* field) {
    const auto bits = static_cast<std::uint32_t>(hex(field, 32));
    std::int32_t v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  void skip(std::uint64_t n, const char* field) {
    if (n > left()) throw TelegramError(std::string("LMDscandata: ") + field + ": " + std::to_string(n) + " fields announced, " +
                                        std::to_string(left()) + " left");
    at_ += static_cast<std::size_t>(n);
  }
  [[noreturn]] static void bad(const char* field, const std::string& w) {
    throw TelegramError(std::string("LMDscandata: ") + field + " '" + w.substr(0, 16) + "' is not a hexadecimal number of its width");
  }

 private:
  std::vector<std::string> tokens_;
  std::size_t at_ = 0;
};

struct Channel {
  std::string name;
  float scale = 1.0f, offset = 0.0f;
  std::int32_t start = 0;
  std::uint32_t step = 0;
  std::vector<std::uint32_t> values;
};

Channel read_channel(Fields& f, int value_bits) {
  Channel c;
  c.name = f.word("channel name");
  c.scale = f.real32("scale factor");
  c.offset = f.real32("scale factor offset");
  c.start = f.int32("start angle");
  c.step = static_cast<std::uint32_t>(f.hex("angular step width", 16));
  const std::uint64_t n = f.hex("number of data", 16);
  if (n > f.left()) throw TelegramError("LMDscandata: " + c.name + ": " + std::to_string(n) + " values announced, " + std::to_string(f.left()) + " left");
  c.values.reserve(static_cast<std::size_t>(n));
  for (std::uint64_t i = 0; i < n; ++i) c.values.push_back(static_cast<std::uint32_t>(f.hex("channel value", value_bits)));
  return c;
}

}  // namespace

std::string frame(const std::string& body) { return std::string(1, kStx) + body + std::string(1, kEtx); }

void Framer::feed(const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const char c = data[i];
    if (!in_telegram_) {
      if (c == kStx) {
        in_telegram_ = true;
        partial_.clear();
      } else {
        ++dropped_bytes_;
      }
    } else if (c == kEtx) {
      ready_.push_back(std::move(partial_));
      partial_.clear();
      in_telegram_ = false;
    } else if (c == kStx) {
      // A new telegram before the last ended: the last was cut off.
      dropped_bytes_ += partial_.size() + 1;
      partial_.clear();
    } else if (partial_.size() >= kMaxTelegramBytes) {
      ++overlong_;
      dropped_bytes_ += partial_.size() + 1;
      partial_.clear();
      in_telegram_ = false;
    } else {
      partial_ += c;
    }
  }
}

std::optional<std::string> Framer::next() {
  if (read_ >= ready_.size()) {
    ready_.clear();
    read_ = 0;
    return std::nullopt;
  }
  return std::move(ready_[read_++]);
}

ScanTelegram parse_scan_telegram(const std::string& body) {
  Fields f(body);
  const std::string& type = f.word("command type");
  if (type != "sSN" && type != "sRA") throw TelegramError("LMDscandata: command type '" + type.substr(0, 16) + "', not sSN or sRA");
  if (f.word("command") != "LMDscandata") throw TelegramError("not an LMDscandata telegram");
  ScanTelegram t;
  f.hex("version number", 16);
  f.hex("device number", 16);
  f.hex("serial number", 32);
  f.hex("device status", 8);
  f.hex("device status", 8);
  t.telegram_counter = static_cast<std::uint32_t>(f.hex("telegram counter", 16));
  t.scan_counter = static_cast<std::uint32_t>(f.hex("scan counter", 16));
  t.time_since_start_us = static_cast<std::uint32_t>(f.hex("time since start-up", 32));
  t.time_of_transmission_us = static_cast<std::uint32_t>(f.hex("time of transmission", 32));
  for (const char* field : {"input status", "input status", "output status", "output status", "reserved byte"}) f.hex(field, 16);
  t.scan_frequency_hz = static_cast<double>(f.hex("scanning frequency", 32)) / 100.0;
  t.measurement_frequency_hz = static_cast<double>(f.hex("measurement frequency", 32)) * 100.0;
  const std::uint64_t encoders = f.hex("number of encoders", 16);
  f.skip(2 * encoders, "encoder position and speed");
  const std::uint64_t channels16 = f.hex("number of 16-bit channels", 16);
  std::optional<Channel> dist;
  std::optional<Channel> rssi;
  for (std::uint64_t i = 0; i < channels16; ++i) {
    Channel c = read_channel(f, 16);
    if (c.name == "DIST1" && !dist) dist = std::move(c);
    else if (c.name == "RSSI1" && !rssi) rssi = std::move(c);
  }
  if (f.left() > 0) {
    const std::uint64_t channels8 = f.hex("number of 8-bit channels", 16);
    for (std::uint64_t i = 0; i < channels8; ++i) {
      Channel c = read_channel(f, 8);
      if (c.name == "RSSI1" && !rssi) rssi = std::move(c);
    }
  }
  if (!dist) throw TelegramError("LMDscandata: no DIST1 channel");
  if (dist->values.empty()) throw TelegramError("LMDscandata: DIST1 has no values");
  if (dist->step == 0) throw TelegramError("LMDscandata: DIST1 angular step width is 0");
  if (dist->scale <= 0.0f) throw TelegramError("LMDscandata: DIST1 scale factor is not positive");
  t.start_angle_rad = dist->start * kTenThousandthDegRad;
  t.angle_step_rad = dist->step * kTenThousandthDegRad;
  t.ranges_m.reserve(dist->values.size());
  for (const std::uint32_t v : dist->values)
    t.ranges_m.push_back(v == 0 ? std::numeric_limits<float>::infinity() : (static_cast<float>(v) * dist->scale + dist->offset) / 1000.0f);
  if (rssi) {
    if (rssi->values.size() != dist->values.size())
      throw TelegramError("LMDscandata: RSSI1 has " + std::to_string(rssi->values.size()) + " values, DIST1 " + std::to_string(dist->values.size()));
    for (const std::uint32_t v : rssi->values) t.intensities.push_back(static_cast<float>(v) * rssi->scale + rssi->offset);
  }
  return t;
}

LaserScan to_laser_scan(const ScanTelegram& t, Stamp stamp) {
  LaserScan s;
  s.stamp = stamp;
  // The device counts 90 degrees straight ahead; the laser frame's x axis is
  // ahead (REP-103), as in the ROS LMS1xx driver.
  const double min_rad = t.start_angle_rad - M_PI / 2.0;
  s.angle_min_rad = static_cast<float>(min_rad);
  s.angle_increment_rad = static_cast<float>(t.angle_step_rad);
  s.angle_max_rad = static_cast<float>(min_rad + t.angle_step_rad * static_cast<double>(t.ranges_m.size() - 1));
  if (t.scan_frequency_hz > 0.0) {
    s.scan_time_s = static_cast<float>(1.0 / t.scan_frequency_hz);
    // The mirror turns a full circle per scan; a beam every step of it.
    s.time_increment_s = static_cast<float>(t.angle_step_rad / (2.0 * M_PI) / t.scan_frequency_hz);
  }
  s.range_min_m = 0.01f;
  s.range_max_m = 20.0f;
  s.ranges_m = t.ranges_m;
  s.intensities = t.intensities;
  return s;
}

ScanSequence::Step ScanSequence::add(std::uint32_t scan_counter) {
  const std::optional<std::uint32_t> last = last_;
  last_ = scan_counter;
  if (!last) return Step::kFirst;
  // 16-bit counter, wrapping; a step of more than half the range is the
  // counter going back (a device restarted), not scans lost.
  const std::uint32_t d = (scan_counter - *last) & 0xFFFFu;
  if (d == 1) return Step::kNext;
  if (d == 0) {
    ++repeats_;
    return Step::kRepeat;
  }
  if (d < 0x8000u) lost_ += d - 1;
  return Step::kJump;
}

}  // namespace aimbot::hal::real
