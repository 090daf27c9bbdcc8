#include "aimbot/eval/rooms.hpp"

#include <cmath>
#include <deque>
#include <limits>

namespace aimbot::eval {
namespace {

// Chamfer (3-4) distance from every free cell to the nearest non-free one,
// in cells: two passes, exact enough to cut doors.
std::vector<double> distance_to_walls(const hal::OccupancyGrid& g) {
  const int w = g.width, h = g.height;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(static_cast<std::size_t>(w) * h, inf);
  for (std::size_t i = 0; i < d.size(); ++i)
    if (g.cells[i] != 0) d[i] = 0.0;
  const auto relax = [&](int c, int r, int dc, int dr, double cost) {
    const int cc = c + dc, rr = r + dr;
    const double other = (cc < 0 || rr < 0 || cc >= w || rr >= h) ? 0.0 : d[static_cast<std::size_t>(rr) * w + cc];
    double& here = d[static_cast<std::size_t>(r) * w + c];
    here = std::min(here, other + cost);
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) relax(c, r, -1, 0, 1.0), relax(c, r, 0, -1, 1.0), relax(c, r, -1, -1, 4.0 / 3.0), relax(c, r, 1, -1, 4.0 / 3.0);
  for (int r = h - 1; r >= 0; --r)
    for (int c = w - 1; c >= 0; --c) relax(c, r, 1, 0, 1.0), relax(c, r, 0, 1, 1.0), relax(c, r, 1, 1, 4.0 / 3.0), relax(c, r, -1, 1, 4.0 / 3.0);
  return d;
}

}  // namespace

int RoomLabels::at(const Eigen::Vector2d& p) const {
  const int c = static_cast<int>(std::floor((p.x() - grid.origin.x_m) / grid.resolution_m));
  const int r = static_cast<int>(std::floor((p.y() - grid.origin.y_m) / grid.resolution_m));
  if (c < 0 || r < 0 || c >= grid.width || r >= grid.height) return -1;
  return label[static_cast<std::size_t>(r) * grid.width + c];
}

RoomLabels segment_rooms(const hal::OccupancyGrid& free_area, double door_half_width_m, double min_room_m2) {
  RoomLabels out;
  out.grid = free_area;
  out.grid.cells.clear();
  const int w = free_area.width, h = free_area.height;
  out.label.assign(static_cast<std::size_t>(w) * h, -1);
  const std::vector<double> dist = distance_to_walls(free_area);
  const double core_cells = door_half_width_m / free_area.resolution_m;
  const double min_cells = min_room_m2 / (free_area.resolution_m * free_area.resolution_m);
  const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  // Cores: connected parts of the eroded area (cells deeper than the doors' half width).
  std::vector<int> core(out.label.size(), -1);
  int next = 0;
  std::deque<std::size_t> queue;
  for (std::size_t seed = 0; seed < core.size(); ++seed) {
    if (core[seed] != -1 || dist[seed] <= core_cells) continue;
    std::vector<std::size_t> cells{seed};
    core[seed] = next;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const int c = static_cast<int>(cells[k] % w), r = static_cast<int>(cells[k] / w);
      for (int n = 0; n < 4; ++n) {
        const int cc = c + dc[n], rr = r + dr[n];
        if (cc < 0 || rr < 0 || cc >= w || rr >= h) continue;
        const std::size_t j = static_cast<std::size_t>(rr) * w + cc;
        if (core[j] == -1 && dist[j] > core_cells) core[j] = next, cells.push_back(j);
      }
    }
    if (static_cast<double>(cells.size()) < min_cells) {
      for (const std::size_t j : cells) core[j] = -2;  // too small for a room (a niche)
      continue;
    }
    for (const std::size_t j : cells) out.label[j] = next, queue.push_back(j);
    ++next;
  }
  // Grow the rooms back over the free cells, nearest room first.
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    const int c = static_cast<int>(i % w), r = static_cast<int>(i / w);
    for (int n = 0; n < 4; ++n) {
      const int cc = c + dc[n], rr = r + dr[n];
      if (cc < 0 || rr < 0 || cc >= w || rr >= h) continue;
      const std::size_t j = static_cast<std::size_t>(rr) * w + cc;
      if (out.label[j] == -1 && free_area.cells[j] == 0) out.label[j] = out.label[i], queue.push_back(j);
    }
  }
  std::vector<Eigen::Vector2d> sum(static_cast<std::size_t>(next), Eigen::Vector2d::Zero());
  std::vector<double> count(static_cast<std::size_t>(next), 0.0);
  for (std::size_t i = 0; i < out.label.size(); ++i) {
    if (out.label[i] < 0) continue;
    const auto k = static_cast<std::size_t>(out.label[i]);
    sum[k] += Eigen::Vector2d(free_area.origin.x_m + (static_cast<double>(i % w) + 0.5) * free_area.resolution_m,
                              free_area.origin.y_m + (static_cast<double>(i / w) + 0.5) * free_area.resolution_m);
    count[k] += 1.0;
  }
  for (int k = 0; k < next; ++k) out.centre_m.push_back(sum[static_cast<std::size_t>(k)] / count[static_cast<std::size_t>(k)]);
  return out;
}

}  // namespace aimbot::eval
