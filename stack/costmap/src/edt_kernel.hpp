// The bounded, separable Euclidean distance transform behind Inflator.
//
// Squared distances (in cells^2, cell centre to cell centre) to the nearest
// lethal cell are exact up to R cells and "beyond" (> R^2) otherwise:
//  1. per column, the vertical distance g to the nearest lethal cell, capped
//     at C = R + 1 (two sweeps over rows, vectorized across columns);
//  2. per row, D^2(x) = min over |k| <= R of k^2 + g(x + k)^2. A lethal cell
//     within R has |dx| <= R and |dy| <= R, so its column holds g <= R and the
//     bounded minimum is exact (the brute-force form of the lower envelope in
//     Felzenszwalb & Huttenlocher 2012, which wins here because R is small
//     and 2R + 1 min passes over a row vectorize).
// G is the column-distance type (uint8_t while C fits), T the squared one.
// Internal to the costmap module.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace aimbot::stack::costmap::detail {

inline constexpr std::uint8_t kLethal = 254;

// One row of the column sweep: dist := in lethal ? 0 : min(dist + 1, cap),
// in G arithmetic so that it vectorizes at full width (dist <= cap < max(G)).
template <typename G>
void sweep_row(const std::uint8_t* __restrict in, int width, G cap, G* __restrict dist) {
  for (int x = 0; x < width; ++x) {
    const G next = static_cast<G>(dist[x] + 1);
    dist[x] = in[x] == kLethal ? G{0} : std::min(next, cap);
  }
}

// Pass 1 over the band of rows [y0, y1) of a width x height grid: g (band
// rows, row-major) := capped vertical distance to the nearest lethal cell.
// `up` carries the distance to the nearest lethal cell at or below the
// current row from band to band; `down` is scratch. Rows beyond y1 + R - 1
// cannot be within R of the band, so the backward sweep starts there.
template <typename G>
void column_pass(const std::uint8_t* in, int width, int height, int y0, int y1, int radius, G* up, G* down, G* g) {
  const auto cap = static_cast<G>(radius + 1);
  const auto w = static_cast<std::size_t>(width);
  for (int y = y0; y < y1; ++y) {
    sweep_row(in + static_cast<std::size_t>(y) * w, width, cap, up);
    std::copy(up, up + width, g + static_cast<std::size_t>(y - y0) * w);
  }
  std::fill(down, down + width, cap);
  for (int y = std::min(height, y1 + radius) - 1; y >= y1; --y) sweep_row(in + static_cast<std::size_t>(y) * w, width, cap, down);
  for (int y = y1 - 1; y >= y0; --y) {
    sweep_row(in + static_cast<std::size_t>(y) * w, width, cap, down);
    G* __restrict row = g + static_cast<std::size_t>(y - y0) * w;
    for (int x = 0; x < width; ++x) row[x] = std::min(row[x], down[x]);
  }
}

// Squares g into g2 (which has `radius` padding cells on both sides, kept at
// the "far" value by the caller).
template <typename G, typename T>
void square_row(const G* __restrict g, int width, int radius, T* __restrict g2) {
  T* out = g2 + radius;
  for (int x = 0; x < width; ++x) out[x] = static_cast<T>(static_cast<T>(g[x]) * static_cast<T>(g[x]));
}

// Pass 2 over columns [x0, x1) of one row: d2[x] := min over |k| <= k_max of
// k^2 + g2[x + k] (g2 indexed with its padding offset of `radius`; offsets
// beyond k_max <= radius are known not to improve any cell). d2 before x0
// may be overwritten. Each k is a
// branch-free min (pminsw for int16 under SSE2). GCC's vector extension keeps
// a chunk of 4 vectors in registers across all k (plain arrays end up on
// the stack, one store-to-load round trip per k).
template <typename T>
void row_min_plus(const T* g2, int radius, int k_max, int x0, int x1, T* d2) {
  typedef T V __attribute__((vector_size(16)));
  constexpr int kLanes = 16 / sizeof(T), kChunk = 4 * kLanes;
  auto load = [](const T* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  auto vmin = [](V a, V b) { return a < b ? a : b; };
  const T* base = g2 + radius;
  auto chunk = [&](int x) {
    const T* b = base + x;
    V a0 = load(b), a1 = load(b + kLanes), a2 = load(b + 2 * kLanes), a3 = load(b + 3 * kLanes);
    V kk = V{} + T{1}, step = V{} + T{3};  // k^2, then (k + 1)^2 - k^2 = 2k + 1
    for (int k = 1; k <= k_max; ++k) {
      const T* lo = b - k;
      const T* hi = b + k;
      a0 = vmin(a0, vmin(load(lo), load(hi)) + kk);
      a1 = vmin(a1, vmin(load(lo + kLanes), load(hi + kLanes)) + kk);
      a2 = vmin(a2, vmin(load(lo + 2 * kLanes), load(hi + 2 * kLanes)) + kk);
      a3 = vmin(a3, vmin(load(lo + 3 * kLanes), load(hi + 3 * kLanes)) + kk);
      kk += step;
      step += T{2};
    }
    std::memcpy(d2 + x, &a0, sizeof a0);
    std::memcpy(d2 + x + kLanes, &a1, sizeof a1);
    std::memcpy(d2 + x + 2 * kLanes, &a2, sizeof a2);
    std::memcpy(d2 + x + 3 * kLanes, &a3, sizeof a3);
  };
  int x = x0;
  for (; x + kChunk <= x1; x += kChunk) chunk(x);
  if (x == x1) return;
  // A short tail: one more chunk ending at x1 when the row allows (it
  // rewrites cells before x0, which the caller has consumed), else scalar.
  if (x1 >= kChunk) return chunk(x1 - kChunk);
  for (; x < x1; ++x) {
    T m = base[x];
    for (int k = 1; k <= k_max; ++k) m = std::min(m, static_cast<T>(std::min(base[x - k], base[x + k]) + k * k));
    d2[x] = m;
  }
}

// Final pass over columns [x0, x1): the cost of each squared distance (a
// LUT covering every value pass 2 can produce, so no clamp) combined with the
// input per the Inflator contract. The LUT lookup is a gather SSE2 lacks: a
// lean scalar loop into `cost`, skipping groups of cells all beyond R (cost
// 0). The combination then runs over the whole run as a vector loop, well
// after the byte stores it reads (a vector load right behind them stalls).
template <typename T>
void apply_costs(const std::uint8_t* __restrict in, const T* __restrict d2, int x0, int x1, T beyond_sq,
                 const std::uint8_t* __restrict lut, std::uint8_t* __restrict cost, std::uint8_t* __restrict out) {
  constexpr int kGroup = 32;
  typedef T V __attribute__((vector_size(16)));
  constexpr int kLanes = 16 / sizeof(T);
  const V beyond = V{} + beyond_sq;
  for (int g0 = x0; g0 < x1; g0 += kGroup) {
    const int g1 = std::min(x1, g0 + kGroup);
    if (g1 - g0 == kGroup) {
      V near{};
      for (int j = 0; j < kGroup; j += kLanes) {
        V v;
        std::memcpy(&v, d2 + g0 + j, sizeof v);
        near |= v < beyond;
      }
      std::uint64_t bits[2];
      std::memcpy(bits, &near, sizeof bits);
      if ((bits[0] | bits[1]) == 0) {
        std::memset(cost + g0, 0, kGroup);
        continue;
      }
    }
#pragma GCC unroll 8
    for (int x = g0; x < g1; ++x) cost[x] = lut[d2[x]];
  }
  for (int x = x0; x < x1; ++x) {
    const std::uint8_t c = cost[x], v = in[x];
    const std::uint8_t m = std::max(v, c);
    out[x] = (v == 255 && c >= 253) ? c : m;
  }
}

}  // namespace aimbot::stack::costmap::detail
