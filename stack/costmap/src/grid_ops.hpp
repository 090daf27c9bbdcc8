// Operations shared by the sensor layers on per-cell buffers: rolling-window
// shifts, re-gridding onto another frame, clearing a disc, and the 2D cell
// traversal of a segment. Internal to the costmap module.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::costmap::detail {

// The whole-cell shift taking `frame`'s origin closest to new_origin_m.
inline Eigen::Vector2i shift_cells_to(const GridFrame& frame, const Eigen::Vector2d& new_origin_m) {
  const Eigen::Vector2d d = (new_origin_m - frame.origin_m) / frame.resolution_m;
  return {static_cast<int>(std::lround(d.x())), static_cast<int>(std::lround(d.y()))};
}

// In place: new (c, r) := old (c + dx, r + dy), `fill` where that is outside.
// Rows are visited in the order that never overwrites a row still to be read.
template <typename T>
void shift_buffer(std::vector<T>& cells, int width, int height, int dx, int dy, T fill) {
  const auto w = static_cast<std::size_t>(width);
  if (std::abs(dx) >= width || std::abs(dy) >= height) {
    std::fill(cells.begin(), cells.end(), fill);
    return;
  }
  const int n = width - std::abs(dx);
  const int dst_col = std::max(0, -dx), src_col = std::max(0, dx);
  auto move_row = [&](int r) {
    T* dst = cells.data() + static_cast<std::size_t>(r) * w;
    const int src_row = r + dy;
    if (src_row < 0 || src_row >= height) {
      std::fill(dst, dst + width, fill);
      return;
    }
    const T* src = cells.data() + static_cast<std::size_t>(src_row) * w;
    std::memmove(dst + dst_col, src + src_col, static_cast<std::size_t>(n) * sizeof(T));
    std::fill(dst, dst + dst_col, fill);
    std::fill(dst + dst_col + n, dst + width, fill);
  };
  if (dy >= 0)
    for (int r = 0; r < height; ++r) move_row(r);
  else
    for (int r = height - 1; r >= 0; --r) move_row(r);
}

// The buffer of `from` re-gridded onto `to`: each new cell takes the old cell
// holding its centre, `fill` outside the old grid.
template <typename T>
std::vector<T> regrid_buffer(const std::vector<T>& cells, const GridFrame& from, const GridFrame& to, T fill) {
  std::vector<int> col_of(static_cast<std::size_t>(to.width)), row_of(static_cast<std::size_t>(to.height));
  for (int c = 0; c < to.width; ++c) {
    const int oc = from.cell_of(to.center_of(c, 0)).x();
    col_of[static_cast<std::size_t>(c)] = oc >= 0 && oc < from.width ? oc : -1;
  }
  for (int r = 0; r < to.height; ++r) {
    const int orow = from.cell_of(to.center_of(0, r)).y();
    row_of[static_cast<std::size_t>(r)] = orow >= 0 && orow < from.height ? orow : -1;
  }
  std::vector<T> out(to.size(), fill);
  for (int r = 0; r < to.height; ++r) {
    const int orow = row_of[static_cast<std::size_t>(r)];
    if (orow < 0) continue;
    for (int c = 0; c < to.width; ++c) {
      const int oc = col_of[static_cast<std::size_t>(c)];
      if (oc >= 0) out[to.index(c, r)] = cells[from.index(oc, orow)];
    }
  }
  return out;
}

// Calls f(index) for every cell whose centre is within radius of center_m.
template <typename F>
void for_cells_in_disc(const GridFrame& frame, const Eigen::Vector2d& center_m, double radius_m, F&& f) {
  if (!(radius_m >= 0.0)) return;
  const Eigen::Vector2i lo = frame.cell_of(center_m - Eigen::Vector2d::Constant(radius_m));
  const Eigen::Vector2i hi = frame.cell_of(center_m + Eigen::Vector2d::Constant(radius_m));
  const double r2 = radius_m * radius_m;
  for (int r = std::max(0, lo.y()); r <= std::min(frame.height - 1, hi.y()); ++r)
    for (int c = std::max(0, lo.x()); c <= std::min(frame.width - 1, hi.x()); ++c)
      if ((frame.center_of(c, r) - center_m).squaredNorm() <= r2) f(frame.index(c, r));
}

// Clips the segment a + t (b - a), t in [t0, t1], to the box [0, w] x [0, h]
// (Liang & Barsky 1984). False when nothing is left.
inline bool clip_to_box(const Eigen::Vector2d& a, const Eigen::Vector2d& d, double w, double h, double& t0, double& t1) {
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x(), w - a.x(), a.y(), h - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// Visits f(index) for every cell the segment a_m -> b_m crosses inside the
// grid, in order (Amanatides & Woo 1987: each step crosses one cell border, so
// the cells form a 4-connected path; a diagonal corner adds one of its two
// neighbours). The part outside the grid is clipped away. With exclude_end,
// the cell holding b_m (when inside the grid) is not visited.
template <typename F>
void trace_segment(const GridFrame& frame, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, bool exclude_end, F&& f) {
  const Eigen::Vector2d a = (a_m - frame.origin_m) / frame.resolution_m;
  const Eigen::Vector2d d = (b_m - a_m) / frame.resolution_m;
  double t0 = 0.0, t1 = 1.0;
  if (!clip_to_box(a, d, frame.width, frame.height, t0, t1)) return;
  const bool end_inside = t1 >= 1.0;
  const Eigen::Vector2d p = a + t0 * d, q = a + t1 * d;
  auto cell = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
  int x = cell(p.x(), frame.width), y = cell(p.y(), frame.height);
  const int ex = cell(q.x(), frame.width), ey = cell(q.y(), frame.height);
  const int sx = ex > x ? 1 : -1, sy = ey > y ? 1 : -1;
  int nx = std::abs(ex - x), ny = std::abs(ey - y);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Segment parameters (over p -> q) at the next x and y cell borders.
  const Eigen::Vector2d pq = q - p;
  const double dtx = pq.x() != 0.0 ? std::abs(1.0 / pq.x()) : kInf;
  const double dty = pq.y() != 0.0 ? std::abs(1.0 / pq.y()) : kInf;
  double tx = pq.x() != 0.0 ? ((x + (sx > 0)) - p.x()) / pq.x() : kInf;
  double ty = pq.y() != 0.0 ? ((y + (sy > 0)) - p.y()) / pq.y() : kInf;
  const std::size_t w = static_cast<std::size_t>(frame.width);
  // Counting the remaining steps per axis guarantees ending in (ex, ey).
  while (nx + ny > 0) {
    f(static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x));
    if (nx > 0 && (ny == 0 || tx < ty)) {
      x += sx;
      tx += dtx;
      --nx;
    } else {
      y += sy;
      ty += dty;
      --ny;
    }
  }
  if (!(exclude_end && end_inside)) f(static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x));
}

}  // namespace aimbot::stack::costmap::detail
