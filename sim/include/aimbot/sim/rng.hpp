// Deterministic random numbers for the simulator. xoshiro256** seeded through
// SplitMix64 (Blackman & Vigna); normals by Box-Muller. We avoid <random>'s
// distributions because their output differs between standard libraries, and
// the same seed must give bit-identical logs everywhere.
#pragma once

#include <cmath>
#include <cstdint>

namespace aimbot::sim {

class Rng {
 public:
  // `stream` separates the generators of different sensors so that turning
  // one sensor on or off does not change another's noise.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ull * (stream + 1));
    for (auto& s : s_) s = splitmix(x);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal; caches the second Box-Muller value.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }
  double normal(double mean, double std_dev) { return mean + std_dev * normal(); }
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
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static const float* normal_table();
  std::uint64_t s_[4];
  const float* table_ = normal_table();
  std::uint64_t table_bits_ = 0;
  int table_bits_left_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace aimbot::sim
