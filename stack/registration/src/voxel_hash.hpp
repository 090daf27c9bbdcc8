// A compact open-addressing hash map from voxel cell keys to indices (linear
// probing, power-of-two capacity, Fibonacci hashing). Several times faster
// than std::unordered_map for the million look-ups of a voxel grid: no node
// allocation, one cache line per probe.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aimbot::stack::detail {

// 21 bits per axis (cells -2^20..2^20-1): +-10 km at 1 cm. Never equals kEmpty.
inline std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  auto c = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
  return (c(x) << 42) | (c(y) << 21) | c(z);
}
inline Eigen::Vector3i cell_of(const Eigen::Vector3f& p, float inv_voxel) {
  return {static_cast<int>(std::floor(p.x() * inv_voxel)), static_cast<int>(std::floor(p.y() * inv_voxel)),
          static_cast<int>(std::floor(p.z() * inv_voxel))};
}

class VoxelHash {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  explicit VoxelHash(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap *= 2;
    keys_.assign(cap, kEmpty);
    values_.resize(cap);
    mask_ = cap - 1;
    for (std::size_t c = cap; c > 1; c >>= 1) --shift_;
  }

  // The value stored for key, inserting `value` when absent; `fresh` tells which.
  std::int32_t find_or_insert(std::uint64_t key, std::int32_t value, bool& fresh) {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) { fresh = false; return values_[i]; }
      if (keys_[i] == kEmpty) {
        keys_[i] = key;
        values_[i] = value;
        fresh = true;
        if (++size_ * 2 > keys_.size()) grow();
        return value;
      }
    }
  }
  // -1 when absent.
  std::int32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return -1;
    }
  }

 private:
  std::size_t slot(std::uint64_t key) const { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  void grow() {
    std::vector<std::uint64_t> k;
    std::vector<std::int32_t> v;
    k.swap(keys_);
    v.swap(values_);
    keys_.assign(2 * k.size(), kEmpty);
    values_.resize(2 * k.size());
    mask_ = keys_.size() - 1;
    --shift_;
    size_ = 0;
    bool fresh;
    for (std::size_t i = 0; i < k.size(); ++i)
      if (k[i] != kEmpty) find_or_insert(k[i], v[i], fresh);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace aimbot::stack::detail
