#include "aimbot/stack/probability_grid.hpp"

#include <algorithm>
#include <cmath>

namespace aimbot::stack {

ProbabilityGrid::ProbabilityGrid(double resolution_m, const GridUpdate& update)
    : resolution_m_(resolution_m), update_(update) {}

Eigen::Vector2i ProbabilityGrid::cell_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor(p.x() / resolution_m_)), static_cast<int>(std::floor(p.y() / resolution_m_))};
}

bool ProbabilityGrid::mean_hit(int ix, int iy, Eigen::Vector2d* mean) const {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + width_ || iy >= y0_ + height_) return false;
  const std::size_t i = index(ix, iy);
  if (hit_count_[i] == 0) return false;
  *mean = Eigen::Vector2d(ix * resolution_m_, iy * resolution_m_) + (hit_sum_[i] / hit_count_[i]).cast<double>();
  return true;
}

bool ProbabilityGrid::observed(int ix, int iy) const {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + width_ || iy >= y0_ + height_) return false;
  return observed_[index(ix, iy)] != 0;
}

float ProbabilityGrid::log_odds(int ix, int iy) const {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + width_ || iy >= y0_ + height_) return 0.0f;
  return log_odds_[index(ix, iy)];
}

void ProbabilityGrid::grow_to(int ix, int iy) {
  if (width_ > 0 && ix >= x0_ && iy >= y0_ && ix < x0_ + width_ && iy < y0_ + height_) return;
  // Grow with a margin so a moving robot does not reallocate every scan.
  const int margin = 64;
  int nx0 = width_ ? std::min(x0_, ix - margin) : ix - margin;
  int ny0 = width_ ? std::min(y0_, iy - margin) : iy - margin;
  int nx1 = width_ ? std::max(x0_ + width_, ix + margin) : ix + margin;
  int ny1 = width_ ? std::max(y0_ + height_, iy + margin) : iy + margin;
  const int nw = nx1 - nx0, nh = ny1 - ny0;
  std::vector<float> lo(static_cast<std::size_t>(nw) * nh, 0.0f);
  std::vector<std::uint8_t> ob(lo.size(), 0);
  std::vector<std::uint32_t> lu(lo.size(), 0);
  std::vector<Eigen::Vector2f> hs(lo.size(), Eigen::Vector2f::Zero());
  std::vector<std::uint16_t> hc(lo.size(), 0);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t from = static_cast<std::size_t>(y) * width_ + x;
      const std::size_t to = static_cast<std::size_t>(y + y0_ - ny0) * nw + (x + x0_ - nx0);
      lo[to] = log_odds_[from];
      ob[to] = observed_[from];
      lu[to] = last_update_[from];
      hs[to] = hit_sum_[from];
      hc[to] = hit_count_[from];
    }
  x0_ = nx0;
  y0_ = ny0;
  width_ = nw;
  height_ = nh;
  log_odds_.swap(lo);
  observed_.swap(ob);
  last_update_.swap(lu);
  hit_sum_.swap(hs);
  hit_count_.swap(hc);
}

void ProbabilityGrid::add(int ix, int iy, float delta) {
  const std::size_t i = index(ix, iy);
  if (last_update_[i] == scan_counter_) return;  // a cell counts once per scan
  last_update_[i] = scan_counter_;
  log_odds_[i] = std::clamp(log_odds_[i] + delta, update_.min_log_odds, update_.max_log_odds);
  observed_[i] = 1;
}

bool ProbabilityGrid::insert(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
                             const std::vector<Eigen::Vector2d>& no_return_ends) {
  const auto sane = [](const Eigen::Vector2d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinateM && std::abs(p.y()) <= kMaxCoordinateM;
  };
  if (!sane(origin)) return false;
  // Grow once to the scan's bounding box.
  Eigen::Vector2i lo = cell_of(origin), hi = lo;
  for (const auto* list : {&hits, &no_return_ends})
    for (const auto& p : *list) {
      if (!sane(p)) return false;
      const Eigen::Vector2i c = cell_of(p);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  // The grid it would grow to (the scan's box, the grid's, and grow_to's
  // margin) must stay within the cell budget.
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
    add(c.x(), c.y(), update_.hit_log_odds);
    const std::size_t i = index(c.x(), c.y());
    if (hit_count_[i] < 60000) {  // the mean is settled long before
      hit_sum_[i] += (p - Eigen::Vector2d(c.x() * resolution_m_, c.y() * resolution_m_)).cast<float>();
      ++hit_count_[i];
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
      if (stop_at_occupied && log_odds_[index(c.x(), c.y())] > 0.0f) return false;
      add(c.x(), c.y(), update_.miss_log_odds);
      if (tx < ty) { tx += inv_x; c.x() += sx; } else { ty += inv_y; c.y() += sy; }
    }
    return true;
  };
  for (const auto& p : hits) trace(p, false);
  for (const auto& p : no_return_ends) {
    const Eigen::Vector2i c = cell_of(p);
    if (trace(p, true) && log_odds_[index(c.x(), c.y())] <= 0.0f) add(c.x(), c.y(), update_.miss_log_odds);
  }
  return true;
}

hal::OccupancyGrid ProbabilityGrid::to_occupancy_grid() const {
  hal::OccupancyGrid g;
  g.resolution_m = resolution_m_;
  g.width = width_;
  g.height = height_;
  g.origin.x_m = x0_ * resolution_m_;
  g.origin.y_m = y0_ * resolution_m_;
  g.cells.assign(static_cast<std::size_t>(width_) * height_, -1);
  const float occ = std::log(0.65f / 0.35f), fre = std::log(0.35f / 0.65f);
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    if (!observed_[i]) continue;
    g.cells[i] = log_odds_[i] > occ ? 100 : log_odds_[i] < fre ? 0 : -1;
  }
  return g;
}

}  // namespace aimbot::stack
