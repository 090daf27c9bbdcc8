// The real robot's protocol parsers as fuzz targets (see fuzz_targets.hpp):
// the SICK's CoLa-A telegrams and the 3DM-GX1's 0x31 reply. Their refusal is
// the protocol's own (TelegramError, nullopt), never another exception.
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include "aimbot/hal/real/cola_a.hpp"
#include "aimbot/hal/real/microstrain_gx1.hpp"
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"

namespace aimbot::fuzz {
namespace {

using hal::real::TelegramError;

void parse_telegram(const std::string& body) {
  check_contract<TelegramError>("cola_a", [&] {
    const hal::real::ScanTelegram t = hal::real::parse_scan_telegram(body);
    expect(!t.ranges_m.empty(), "cola_a", "a scan has beams");
    expect(t.intensities.empty() || t.intensities.size() == t.ranges_m.size(), "cola_a", "one intensity per beam or none");
    for (const float r : t.ranges_m) expect(!std::isnan(r), "cola_a", "ranges are numbers (0 becomes +inf)");
    const hal::LaserScan s = hal::real::to_laser_scan(t, 1.0);
    expect(std::isfinite(s.angle_min_rad) && std::isfinite(s.angle_max_rad) && s.angle_increment_rad > 0.0f, "cola_a",
           "the scan geometry is finite and increasing");
  });
}

}  // namespace

void fuzz_cola_a(const std::uint8_t* data, std::size_t size) {
  const auto* bytes = reinterpret_cast<const char*>(data);
  // As the driver sees a TCP stream: framed, in two reads split mid-way.
  hal::real::Framer framer;
  check_contract("cola_a", [&] {
    framer.feed(bytes, size / 2);
    framer.feed(bytes + size / 2, size - size / 2);
    int telegrams = 0;
    while (const std::optional<std::string> body = framer.next()) {
      expect(body->size() <= hal::real::kMaxTelegramBytes, "cola_a", "a framed body is at most kMaxTelegramBytes");
      parse_telegram(*body);
      ++telegrams;
    }
    expect(telegrams <= static_cast<int>(size / 2), "cola_a", "each telegram takes an STX and an ETX");
  });
  // The whole input as one body, so mutations need not keep the framing.
  std::string body(bytes, size);
  if (!body.empty() && body.front() == hal::real::kStx) body.erase(0, 1);
  if (!body.empty() && body.back() == hal::real::kEtx) body.pop_back();
  parse_telegram(body);
}

void fuzz_gx1(const std::uint8_t* data, std::size_t size) {
  std::array<std::uint8_t, hal::real::kGx1EulerAccelRateBytes> reply{};
  std::memcpy(reply.data(), data, std::min(size, reply.size()));
  if (size > reply.size() && (data[reply.size()] & 1)) {
    // The checksum as the device computes it: header byte plus the ten words.
    std::uint16_t sum = reply[0];
    for (std::size_t i = 1; i + 2 < reply.size(); i += 2) sum = static_cast<std::uint16_t>(sum + (reply[i] << 8 | reply[i + 1]));
    reply[21] = static_cast<std::uint8_t>(sum >> 8);
    reply[22] = static_cast<std::uint8_t>(sum & 0xff);
  }
  check_contract("gx1", [&] {
    const std::optional<hal::ImuSample> s = hal::real::decode_gx1_euler_accel_rate(reply, hal::real::Gx1Config{}, 2.0);
    if (!s) return;
    expect(s->linear_acceleration_mps2.allFinite() && s->angular_velocity_radps.allFinite(), "gx1", "rates and accelerations are finite");
    expect(s->orientation.coeffs().allFinite() && std::abs(s->orientation.norm() - 1.0) < 1e-9, "gx1", "the orientation is a unit quaternion");
  });
}

}  // namespace aimbot::fuzz
