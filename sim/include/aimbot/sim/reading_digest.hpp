// A running FNV-1a-style (64-bit) hash over every reading the simulator
// produced, eight bytes at a step (frames are 1.5 MB each):
// two runs with the same seed and the same commands give the same digest
// (bit-identical readings).
#pragma once

#include <cstdint>
#include <cstring>

#include "aimbot/hal/types.hpp"

namespace aimbot::sim {

class ReadingDigest {
 public:
  void add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h_ = (h_ ^ w) * 0x100000001B3ull;
    }
    for (; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ull;
  }
  template <typename T>
  void add_pod(const T& v) { add_bytes(&v, sizeof(T)); }
  void add(const hal::WheelTicks& t) { add_pod(t.stamp); add_pod(t.left); add_pod(t.right); }
  void add(const hal::LaserScan& s) {
    add_pod(s.stamp);
    add_bytes(s.ranges_m.data(), s.ranges_m.size() * sizeof(float));
    add_bytes(s.intensities.data(), s.intensities.size() * sizeof(float));
  }
  void add(const hal::ImuSample& s) {
    add_pod(s.stamp);
    add_bytes(s.angular_velocity_radps.data(), 3 * sizeof(double));
    add_bytes(s.linear_acceleration_mps2.data(), 3 * sizeof(double));
    add_bytes(s.orientation.coeffs().data(), 4 * sizeof(double));
  }
  void add(const hal::RgbdFrame& f) {
    add_pod(f.stamp);
    add_bytes(f.depth_m.data(), f.depth_m.size() * sizeof(float));
    add_bytes(f.rgb.data(), f.rgb.size());
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace aimbot::sim
