#include "aimbot/stack/probability_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace aimbot::stack {

struct ProbabilityGrid::Tile {
  std::array<float, kTileArea> log_odds{};
  std::array<std::uint32_t, kTileArea> last_update{};  // scan counter: one update per cell per scan
  std::array<std::uint8_t, kTileArea> observed{};
  // Sum of hit points (relative to the cell corner) and their count; absent
  // without hit means.
  struct Hits {
    std::array<Eigen::Vector2f, kTileArea> sum;
    std::array<std::uint16_t, kTileArea> count{};
    Hits() { sum.fill(Eigen::Vector2f::Zero()); }
  };
  std::unique_ptr<Hits> hits;
};

ProbabilityGrid::ProbabilityGrid(double resolution_m, const GridUpdate& update, bool keep_hit_means)
    : resolution_m_(resolution_m), update_(update), keep_hit_means_(keep_hit_means) {}
ProbabilityGrid::~ProbabilityGrid() = default;
ProbabilityGrid::ProbabilityGrid(ProbabilityGrid&&) noexcept = default;
ProbabilityGrid& ProbabilityGrid::operator=(ProbabilityGrid&&) noexcept = default;

Eigen::Vector2i ProbabilityGrid::cell_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor(p.x() / resolution_m_)), static_cast<int>(std::floor(p.y() / resolution_m_))};
}

const ProbabilityGrid::Tile* ProbabilityGrid::tile(int ix, int iy) const {
  const int tx = tile_coord(ix) - tx0_, ty = tile_coord(iy) - ty0_;
  if (tx < 0 || ty < 0 || tx >= tiles_x_ || ty >= tiles_y_) return nullptr;
  const std::int32_t t = tile_index_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) + static_cast<std::size_t>(tx)];
  return t < 0 ? nullptr : tiles_[static_cast<std::size_t>(t)].get();
}

ProbabilityGrid::Tile& ProbabilityGrid::tile_or_add(int ix, int iy) {
  const int tx = tile_coord(ix) - tx0_, ty = tile_coord(iy) - ty0_;
  std::int32_t& t = tile_index_[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) + static_cast<std::size_t>(tx)];
  if (t < 0) {
    t = static_cast<std::int32_t>(tiles_.size());
    tiles_.push_back(std::make_unique<Tile>());
    if (keep_hit_means_) tiles_.back()->hits = std::make_unique<Tile::Hits>();
  }
  return *tiles_[static_cast<std::size_t>(t)];
}

void ProbabilityGrid::cover_tiles(int tx_lo, int ty_lo, int tx_hi, int ty_hi) {
  if (tiles_x_ > 0 && tx_lo >= tx0_ && ty_lo >= ty0_ && tx_hi < tx0_ + tiles_x_ && ty_hi < ty0_ + tiles_y_) return;
  // Only the tile index is copied (one entry per tile), never the cells.
  const int nx0 = tiles_x_ ? std::min(tx0_, tx_lo) : tx_lo, ny0 = tiles_y_ ? std::min(ty0_, ty_lo) : ty_lo;
  const int nx1 = tiles_x_ ? std::max(tx0_ + tiles_x_ - 1, tx_hi) : tx_hi, ny1 = tiles_y_ ? std::max(ty0_ + tiles_y_ - 1, ty_hi) : ty_hi;
  const int nw = nx1 - nx0 + 1, nh = ny1 - ny0 + 1;
  std::vector<std::int32_t> index(static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh), -1);
  for (int y = 0; y < tiles_y_; ++y)
    for (int x = 0; x < tiles_x_; ++x)
      index[static_cast<std::size_t>(y + ty0_ - ny0) * nw + (x + tx0_ - nx0)] = tile_index_[static_cast<std::size_t>(y) * tiles_x_ + x];
  tile_index_.swap(index);
  tx0_ = nx0;
  ty0_ = ny0;
  tiles_x_ = nw;
  tiles_y_ = nh;
}

void ProbabilityGrid::grow_to(int ix, int iy) {
  if (width_ > 0 && ix >= x0_ && iy >= y0_ && ix < x0_ + width_ && iy < y0_ + height_) return;
  // The bounds a dense grid grown with a margin would have (what the maps
  // and fields built from this grid cover), so tiling changes no output.
  const int margin = 64;
  const int nx0 = width_ ? std::min(x0_, ix - margin) : ix - margin;
  const int ny0 = width_ ? std::min(y0_, iy - margin) : iy - margin;
  const int nx1 = width_ ? std::max(x0_ + width_, ix + margin) : ix + margin;
  const int ny1 = width_ ? std::max(y0_ + height_, iy + margin) : iy + margin;
  x0_ = nx0;
  y0_ = ny0;
  width_ = nx1 - nx0;
  height_ = ny1 - ny0;
  cover_tiles(tile_coord(x0_), tile_coord(y0_), tile_coord(x0_ + width_ - 1), tile_coord(y0_ + height_ - 1));
}

bool ProbabilityGrid::mean_hit(int ix, int iy, Eigen::Vector2d* mean) const {
  const Tile* t = tile(ix, iy);
  const int i = in_tile(ix, iy);
  if (!t || !t->hits || t->hits->count[i] == 0) return false;
  *mean = Eigen::Vector2d(ix * resolution_m_, iy * resolution_m_) + (t->hits->sum[i] / t->hits->count[i]).cast<double>();
  return true;
}

bool ProbabilityGrid::observed(int ix, int iy) const {
  const Tile* t = tile(ix, iy);
  return t && t->observed[in_tile(ix, iy)] != 0;
}

float ProbabilityGrid::log_odds(int ix, int iy) const {
  const Tile* t = tile(ix, iy);
  return t ? t->log_odds[in_tile(ix, iy)] : 0.0f;
}

void ProbabilityGrid::add(Tile& t, int i, float delta) {
  if (t.last_update[i] == scan_counter_) return;  // a cell counts once per scan
  t.last_update[i] = scan_counter_;
  t.log_odds[i] = std::clamp(t.log_odds[i] + delta, update_.min_log_odds, update_.max_log_odds);
  t.observed[i] = 1;
}

bool ProbabilityGrid::insert(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
                             const std::vector<Eigen::Vector2d>& no_return_ends) {
  const auto sane = [](const Eigen::Vector2d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinateM && std::abs(p.y()) <= kMaxCoordinateM;
  };
  if (!sane(origin)) return false;
  Eigen::Vector2i lo = cell_of(origin), hi = lo;
  for (const auto* list : {&hits, &no_return_ends})
    for (const auto& p : *list) {
      if (!sane(p)) return false;
      const Eigen::Vector2i c = cell_of(p);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  // The bounds it would grow to (the scan's box, the grid's, and grow_to's
  // margin) must stay within the cell budget: that also bounds the tiles.
  Eigen::Vector2i all_lo = lo, all_hi = hi;
  if (width_ > 0) {
    all_lo = all_lo.cwiseMin(Eigen::Vector2i(x0_, y0_));
    all_hi = all_hi.cwiseMax(Eigen::Vector2i(x0_ + width_ - 1, y0_ + height_ - 1));
  }
  if (static_cast<long long>(all_hi.x() - all_lo.x() + 129) * static_cast<long long>(all_hi.y() - all_lo.y() + 129) > kMaxCells) return false;
  grow_to(lo.x(), lo.y());
  grow_to(hi.x(), hi.y());
  ++scan_counter_;
  // Hits first, so a ray passing through another beam's hit cell in the same
  // scan does not erase it.
  for (const auto& p : hits) {
    const Eigen::Vector2i c = cell_of(p);
    Tile& t = tile_or_add(c.x(), c.y());
    const int i = in_tile(c.x(), c.y());
    add(t, i, update_.hit_log_odds);
    if (t.hits && t.hits->count[i] < 60000) {  // the mean is settled long before
      t.hits->sum[i] += (p - Eigen::Vector2d(c.x() * resolution_m_, c.y() * resolution_m_)).cast<float>();
      ++t.hits->count[i];
    }
  }
  // Misses along each ray by a DDA walk (Amanatides & Woo), excluding the end cell.
  // A beam with no return says nothing beyond a wall the grid already
  // holds (a dropout there is the sensor's, not a hole in the wall), so its
  // ray stops at the first cell more likely occupied than free; otherwise
  // spurious no-returns clear free space behind every wall near the robot.
  auto trace = [&](const Eigen::Vector2d& end, bool stop_at_occupied) {
    const Eigen::Vector2d a = origin / resolution_m_, b = end / resolution_m_;
    Eigen::Vector2i c(static_cast<int>(std::floor(a.x())), static_cast<int>(std::floor(a.y())));
    const Eigen::Vector2i goal(static_cast<int>(std::floor(b.x())), static_cast<int>(std::floor(b.y())));
    const Eigen::Vector2d d = b - a;
    const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
    const double inv_x = d.x() != 0 ? std::abs(1.0 / d.x()) : 1e30, inv_y = d.y() != 0 ? std::abs(1.0 / d.y()) : 1e30;
    double tx = d.x() != 0 ? ((sx > 0 ? c.x() + 1 - a.x() : a.x() - c.x()) * inv_x) : 1e30;
    double ty = d.y() != 0 ? ((sy > 0 ? c.y() + 1 - a.y() : a.y() - c.y()) * inv_y) : 1e30;
    // Stop one cell short of the end: the cell before a hit is often the
    // wall itself at grazing incidence.
    const int max_steps = std::abs(goal.x() - c.x()) + std::abs(goal.y() - c.y()) - 1;
    for (int s = 0; s < max_steps && c != goal; ++s) {
      Tile& t = tile_or_add(c.x(), c.y());
      const int i = in_tile(c.x(), c.y());
      if (stop_at_occupied && t.log_odds[i] > 0.0f) return false;
      add(t, i, update_.miss_log_odds);
      if (tx < ty) { tx += inv_x; c.x() += sx; } else { ty += inv_y; c.y() += sy; }
    }
    return true;
  };
  for (const auto& p : hits) trace(p, false);
  for (const auto& p : no_return_ends) {
    const Eigen::Vector2i c = cell_of(p);
    if (!trace(p, true)) continue;
    Tile& t = tile_or_add(c.x(), c.y());
    const int i = in_tile(c.x(), c.y());
    if (t.log_odds[i] <= 0.0f) add(t, i, update_.miss_log_odds);
  }
  return true;
}

std::size_t ProbabilityGrid::memory_bytes() const {
  std::size_t bytes = tile_index_.capacity() * sizeof(std::int32_t) + tiles_.capacity() * sizeof(tiles_[0]);
  for (const auto& t : tiles_) bytes += sizeof(Tile) + (t->hits ? sizeof(Tile::Hits) : 0);
  return bytes;
}

hal::OccupancyGrid ProbabilityGrid::to_occupancy_grid() const {
  hal::OccupancyGrid g;
  g.resolution_m = resolution_m_;
  g.width = width_;
  g.height = height_;
  g.origin.x_m = x0_ * resolution_m_;
  g.origin.y_m = y0_ * resolution_m_;
  g.cells.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), -1);
  const float occ = std::log(0.65f / 0.35f), fre = std::log(0.35f / 0.65f);
  for (int ty = 0; ty < tiles_y_; ++ty)
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::int32_t k = tile_index_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
      if (k < 0) continue;
      const Tile& t = *tiles_[static_cast<std::size_t>(k)];
      for (int y = 0; y < kTileCells; ++y)
        for (int x = 0; x < kTileCells; ++x) {
          const int i = y * kTileCells + x;
          if (!t.observed[i]) continue;
          const int col = (tx0_ + tx) * kTileCells + x - x0_, row = (ty0_ + ty) * kTileCells + y - y0_;
          if (col < 0 || row < 0 || col >= width_ || row >= height_) continue;  // (observed cells lie inside)
          g.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(col)] =
              t.log_odds[i] > occ ? 100 : t.log_odds[i] < fre ? 0 : -1;
        }
    }
  return g;
}

}  // namespace aimbot::stack
