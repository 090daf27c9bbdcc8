// Inflator: Nav2's inflation cost over an exact bounded Euclidean distance
// transform (edt_kernel.hpp), processed in bands of rows so that the column
// distances stay in cache; blocks of a row that no lethal cell is within the
// inflation radius of are copied, and the others search only the row
// offsets that can still lower a distance there.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/costmap/layers.hpp"
#include "edt_kernel.hpp"

namespace aimbot::stack::costmap {

namespace {

constexpr int kBandRows = 64;
constexpr int kBlockCols = 32;
// Largest R for int16 squared distances: (R + 1)^2 + R^2 <= 32767.
constexpr int kInt16MaxRadius = 127;
// Radii within this of a distance count as reached (6 * 0.05 is not 0.30 in binary).
constexpr double kDistanceSlack_m = 1e-9;

// Least and largest of the g values of one block (generic form).
template <typename G>
void block_min_max(const G* g, int n, int& lo, int& hi) {
  lo = g[0];
  hi = g[0];
  for (int x = 1; x < n; ++x) {
    lo = std::min<int>(lo, g[x]);
    hi = std::max<int>(hi, g[x]);
  }
}

// The same for a full block of bytes, in vector registers: the maximum as
// the minimum of the complements, both folded in one vector.
inline void block_min_max(const std::uint8_t* g, int n, int& lo, int& hi) {
  static_assert(kBlockCols == 32);
  if (n < kBlockCols) return block_min_max<std::uint8_t>(g, n, lo, hi);
  typedef std::uint8_t V __attribute__((vector_size(16)));
  typedef std::uint16_t W __attribute__((vector_size(16)));
  typedef std::uint32_t D __attribute__((vector_size(16)));
  auto vmin = [](V a, V b) { return a < b ? a : b; };
  V a, b;
  std::memcpy(&a, g, sizeof a);
  std::memcpy(&b, g + 16, sizeof b);
  const V mn = vmin(a, b), not_mx = vmin(~a, ~b);
  // Low 8 lanes: minimum candidates; high 8: complemented maximum ones.
  V v = vmin(__builtin_shuffle(mn, not_mx, V{0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23}),
             __builtin_shuffle(mn, not_mx, V{8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31}));
  v = vmin(v, reinterpret_cast<V>(__builtin_shuffle(reinterpret_cast<D>(v), D{1, 0, 3, 2})));
  v = vmin(v, reinterpret_cast<V>(__builtin_shuffle(reinterpret_cast<W>(v), W{1, 0, 3, 2, 5, 4, 7, 6})));
  v = vmin(v, reinterpret_cast<V>(reinterpret_cast<W>(v) >> 8 | reinterpret_cast<W>(v) << 8));
  lo = v[0];
  hi = static_cast<std::uint8_t>(~v[8]);
}

// Per block of kBlockCols columns of a row, the largest row offset k pass 2
// needs: a candidate k^2 + g^2 improves a cell only if it is below the
// cell's g^2 <= gmax^2, and it is at least k^2 + m^2 with m the least g over
// the columns within R of the block. -1 when m > R: no lethal cell within R
// (the block's output is its input). Returns whether any block is near.
// `blocks_k` holds k_max per block, then scratch for their least and largest g.
// A block whose input is all unknown only needs to know whether a cell is
// within the inscribed radius (unknown stays unknown below 253), so its
// offsets stop at inscribed_cells.
inline bool all_unknown(const std::uint8_t* in, int n) {
  if (n < kBlockCols) return false;
  std::uint64_t w[kBlockCols / 8];
  std::memcpy(w, in, sizeof w);
  return (w[0] & w[1] & w[2] & w[3]) == ~std::uint64_t{0};
}

template <typename G>
bool block_offsets(const G* g, const std::uint8_t* in, int width, int radius, int inscribed_cells,
                   std::vector<int>& blocks_k) {
  const int blocks = static_cast<int>(blocks_k.size()) / 3;
  int* k_max = blocks_k.data();
  int* gmin = k_max + blocks;
  int* gmax = gmin + blocks;
  bool any = false;
  for (int b = 0; b < blocks; ++b) {
    const int x0 = b * kBlockCols;
    block_min_max(g + x0, std::min(width - x0, kBlockCols), gmin[b], gmax[b]);
    any = any || gmin[b] <= radius;
  }
  if (!any) return false;
  const int reach = (radius + kBlockCols - 1) / kBlockCols;
  for (int b = 0; b < blocks; ++b) {
    int m = radius + 1;
    for (int j = std::max(0, b - reach); j <= std::min(blocks - 1, b + reach); ++j) m = std::min(m, gmin[j]);
    const int room = gmax[b] * gmax[b] - m * m;  // k^2 must stay below it
    if (m > radius) {
      k_max[b] = -1;
      continue;
    }
    // k < gmax when m = 0 (the common case: a lethal cell in the window).
    int k = m == 0 ? gmax[b] : static_cast<int>(std::sqrt(static_cast<float>(std::max(room, 0)))) + 1;
    k = std::min(k, all_unknown(in + b * kBlockCols, width - b * kBlockCols) ? inscribed_cells : radius);
    while (k > 0 && k * k >= room) --k;
    k_max[b] = k;
  }
  return true;
}

// The whole transform and cost pass with column distances of type G and
// squared distances of type T. column_scratch holds the band's g, then `up`
// and `down`; row_scratch holds g^2 with R padding cells on each side, then D^2.
template <typename G, typename T>
void inflate_rows(const Costmap& in, Costmap& out, int radius, int inscribed_cells,
                  const std::vector<std::uint8_t>& lut, std::vector<G>& column_scratch, std::vector<T>& row_scratch,
                  std::vector<int>& blocks_k, std::vector<std::uint8_t>& cost_scratch) {
  const int w = in.frame().width, h = in.frame().height;
  const auto ws = static_cast<std::size_t>(w);
  column_scratch.resize(ws * (kBandRows + 2));
  row_scratch.resize(ws * 2 + 2 * static_cast<std::size_t>(radius));
  cost_scratch.resize(ws);
  const int blocks = (w + kBlockCols - 1) / kBlockCols;
  blocks_k.resize(3 * static_cast<std::size_t>(blocks));
  G* g_band = column_scratch.data();
  G* up = g_band + ws * kBandRows;
  G* down = up + ws;
  T* g2 = row_scratch.data();
  T* d2 = g2 + ws + 2 * static_cast<std::size_t>(radius);
  const T far = static_cast<T>((radius + 1) * (radius + 1));
  // The first squared distance from which every cost is 0.
  auto last = std::find_if(lut.rbegin(), lut.rend(), [](std::uint8_t c) { return c != kFreeSpace; });
  const T beyond = static_cast<T>(lut.rend() - last);
  std::fill(g2, g2 + radius, far);
  std::fill(g2 + radius + w, g2 + 2 * radius + w, far);
  std::fill(up, up + w, static_cast<G>(radius + 1));
  const std::uint8_t* src = in.cells().data();
  std::uint8_t* dst = out.cells().data();
  for (int y0 = 0; y0 < h; y0 += kBandRows) {
    const int y1 = std::min(h, y0 + kBandRows);
    detail::column_pass(src, w, h, y0, y1, radius, up, down, g_band);
    for (int y = y0; y < y1; ++y) {
      const G* g = g_band + static_cast<std::size_t>(y - y0) * ws;
      const std::size_t row = static_cast<std::size_t>(y) * ws;
      if (!block_offsets(g, src + row, w, radius, inscribed_cells, blocks_k)) {
        std::memcpy(dst + row, src + row, ws);
        continue;
      }
      detail::square_row(g, w, radius, g2);
      for (int b = 0; b < blocks; ++b) {
        const int k = blocks_k[static_cast<std::size_t>(b)];
        const int x0 = b * kBlockCols, x1 = std::min(w, x0 + kBlockCols);
        if (k < 0) {
          std::memcpy(dst + row + x0, src + row + x0, static_cast<std::size_t>(x1 - x0));
          continue;
        }
        detail::row_min_plus(g2, radius, k, x0, x1, d2);
        detail::apply_costs(src + row, d2, x0, x1, beyond, lut.data(), cost_scratch.data(), dst + row);
      }
    }
  }
}

}  // namespace

Inflator::Inflator(const InflationOptions& options) : options_(options) {
  AIMBOT_CHECK(std::isfinite(options.inscribed_radius_m) && options.inscribed_radius_m >= 0.0, "inscribed_radius_m must be >= 0");
  AIMBOT_CHECK(std::isfinite(options.inflation_radius_m) && options.inflation_radius_m >= options.inscribed_radius_m,
               "inflation_radius_m must be >= inscribed_radius_m");
  AIMBOT_CHECK(std::isfinite(options.cost_scaling_factor) && options.cost_scaling_factor >= 0.0, "cost_scaling_factor must be >= 0");
}

std::uint8_t Inflator::cost_at_distance(double d_m) const {
  if (d_m <= 0.0) return kLethalObstacle;
  if (d_m <= options_.inscribed_radius_m + kDistanceSlack_m) return kInscribedObstacle;
  if (d_m > options_.inflation_radius_m + kDistanceSlack_m) return kFreeSpace;
  // Nav2 (inflation_layer.hpp, computeCost) truncates toward zero.
  const double f = std::exp(-options_.cost_scaling_factor * (d_m - options_.inscribed_radius_m));
  return static_cast<std::uint8_t>((kInscribedObstacle - 1) * f);
}

void Inflator::inflate(const Costmap& in, Costmap& out) {
  AIMBOT_CHECK(&in != &out, "inflate: in and out may not alias");
  const GridFrame& f = in.frame();
  // Costmap has no frame setter: a new frame comes with a copy of the cells
  // (vector assignment reuses out's storage). Every cell is written below.
  if (!(out.frame() == f) || out.cells().size() != f.size()) out = in;
  if (f.size() == 0) return;
  if (f.resolution_m != lut_resolution_m_ || cost_of_distance_sq_.empty()) {
    const double r_cells = options_.inflation_radius_m / f.resolution_m;
    AIMBOT_CHECK(r_cells <= 1000.0, "inflation radius above 1000 cells");
    radius_cells_ = static_cast<int>(std::floor(r_cells + kDistanceSlack_m));
    // Every value pass 2 can yield (up to R^2 + (R + 1)^2). It is exact up to
    // (inflation radius / resolution)^2 (both offsets of such a lethal cell
    // are <= R), and above it only ever overestimates: cost 0 either way.
    const int r = radius_cells_;
    const auto n = static_cast<std::size_t>(r * r + (r + 1) * (r + 1)) + 1;
    cost_of_distance_sq_.resize(n);
    for (std::size_t d2 = 0; d2 < n; ++d2)
      cost_of_distance_sq_[d2] = cost_at_distance(std::sqrt(static_cast<double>(d2)) * f.resolution_m);
    lut_resolution_m_ = f.resolution_m;
  }
  const auto inscribed_cells = static_cast<int>(std::floor(options_.inscribed_radius_m / f.resolution_m + kDistanceSlack_m));
  const auto& lut = cost_of_distance_sq_;
  if (radius_cells_ <= kInt16MaxRadius)
    inflate_rows(in, out, radius_cells_, inscribed_cells, lut, column_distance_, distance_sq_, block_k_max_, cost_row_);
  else
    inflate_rows(in, out, radius_cells_, inscribed_cells, lut, column_distance_wide_, distance_sq_wide_, block_k_max_, cost_row_);
}

}  // namespace aimbot::stack::costmap
