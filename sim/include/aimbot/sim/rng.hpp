// Deterministic random numbers for the simulator: the project's shared
// xoshiro256** (hal/xoshiro.hpp) with per-sensor streams and a fast table
// normal for per-pixel noise. The same seed gives bit-identical logs.
#pragma once

#include <cstdint>

#include "aimbot/hal/xoshiro.hpp"

namespace aimbot::sim {

class Rng : public hal::Xoshiro256 {
 public:
  // `stream` separates the generators of different sensors so that turning
  // one sensor on or off does not change another's noise.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0)
      : hal::Xoshiro256(seed ^ (0x9E3779B97F4A7C15ull * (stream + 1))) {}

  using hal::Xoshiro256::normal;
  double normal(double mean, double std_dev) { return mean + std_dev * normal(); }
  bool bernoulli(double p) { return uniform() < p; }
  // A cheaper standard normal for per-pixel noise: a 2^16-entry inverse-CDF
  // table indexed by 16 random bits (tails clipped at about 4.3 sigma). One
  // 64-bit draw yields four values.
  float table_normal() {
    if (table_bits_left_ == 0) {
      table_bits_ = next_u64();
      table_bits_left_ = 4;
    }
    const auto index = static_cast<std::uint16_t>(table_bits_ & 0xFFFFu);
    table_bits_ >>= 16;
    --table_bits_left_;
    return table_[index];
  }

 private:
  static const float* normal_table();
  const float* table_ = normal_table();
  std::uint64_t table_bits_ = 0;
  int table_bits_left_ = 0;
};

}  // namespace aimbot::sim
