#include "aimbot/stack/exploration/frontiers.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace aimbot::stack::exploration {

using costmap::Costmap;
using costmap::GridFrame;

namespace {

// Breadth-first chessboard distance (cells) over `mask` cells from the
// cells marked in `seeds`, up to max_cells; 0xffff where not reached.
std::vector<std::uint16_t> chessboard_distance(const GridFrame& f, const std::vector<std::uint8_t>& mask,
                                               const std::vector<std::uint32_t>& seeds, int max_cells) {
  std::vector<std::uint16_t> d(f.size(), 0xffff);
  std::vector<std::uint32_t> now = seeds, next;
  for (std::uint32_t i : seeds) d[i] = 0;
  for (int step = 1; step <= max_cells && !now.empty(); ++step) {
    next.clear();
    for (std::uint32_t i : now) {
      const Eigen::Vector2i cr = cell_of_index(f, i);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = cr.x() + dc, rr = cr.y() + dr;
          if (!f.contains(cc, rr)) continue;
          const std::size_t j = f.index(cc, rr);
          if (!mask[j] || d[j] != 0xffff) continue;
          d[j] = static_cast<std::uint16_t>(step);
          next.push_back(static_cast<std::uint32_t>(j));
        }
    }
    now.swap(next);
  }
  return d;
}

}  // namespace

std::vector<std::uint8_t> wide_unknown(const Costmap& known, double min_unknown_width_m) {
  const GridFrame& f = known.frame();
  const auto& c = known.cells();
  std::vector<std::uint8_t> unknown(f.size(), 0);
  std::vector<std::uint32_t> known_cells;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == costmap::kNoInformation) unknown[i] = 1;
    else known_cells.push_back(static_cast<std::uint32_t>(i));
  }
  // Erode by the disc's radius (an unknown cell survives when no known cell
  // is within it, or when it lies on the grid's edge, beyond which the
  // unknown goes on), then dilate the survivors back over unknown cells:
  // the opening.
  const int r = static_cast<int>(std::lround(0.5 * min_unknown_width_m / f.resolution_m));
  if (r <= 0) return unknown;
  const std::vector<std::uint16_t> to_known = chessboard_distance(f, unknown, known_cells, r);
  std::vector<std::uint32_t> core;
  for (std::size_t i = 0; i < unknown.size(); ++i) {
    const Eigen::Vector2i cr = cell_of_index(f, static_cast<std::uint32_t>(i));
    const bool at_edge = cr.x() == 0 || cr.y() == 0 || cr.x() == f.width - 1 || cr.y() == f.height - 1;
    if (unknown[i] && (to_known[i] >= r || at_edge)) core.push_back(static_cast<std::uint32_t>(i));
  }
  const std::vector<std::uint16_t> to_core = chessboard_distance(f, unknown, core, r);
  std::vector<std::uint8_t> wide(f.size(), 0);
  for (std::size_t i = 0; i < wide.size(); ++i) wide[i] = unknown[i] && to_core[i] <= r;
  return wide;
}

std::vector<Frontier> find_frontiers(const Costmap& known, double min_length_m, double min_unknown_width_m) {
  const GridFrame& f = known.frame();
  const auto& c = known.cells();
  const std::vector<std::uint8_t> open = wide_unknown(known, min_unknown_width_m);
  auto is_frontier = [&](int col, int row) {
    if (c[f.index(col, row)] != costmap::kFreeSpace) return false;
    static constexpr int d4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : d4) {
      const int cc = col + d[0], rr = row + d[1];
      // The grid's edge counts as unknown: beyond it nothing was seen.
      if (!f.contains(cc, rr) || open[f.index(cc, rr)]) return true;
    }
    return false;
  };
  std::vector<std::uint8_t> state(f.size(), 0);  // 1 frontier, 2 grouped
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col)
      if (is_frontier(col, row)) state[f.index(col, row)] = 1;

  std::vector<Frontier> out;
  std::vector<std::uint32_t> stack;
  for (std::size_t seed = 0; seed < state.size(); ++seed) {
    if (state[seed] != 1) continue;
    Frontier fr;
    state[seed] = 2;
    stack.assign(1, static_cast<std::uint32_t>(seed));
    while (!stack.empty()) {
      const std::uint32_t i = stack.back();
      stack.pop_back();
      fr.cells.push_back(i);
      const Eigen::Vector2i cr = cell_of_index(f, i);
    const int col = cr.x(), row = cr.y();
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = col + dc, rr = row + dr;
          if (!f.contains(cc, rr)) continue;
          const std::size_t j = f.index(cc, rr);
          if (state[j] != 1) continue;
          state[j] = 2;
          stack.push_back(static_cast<std::uint32_t>(j));
        }
    }
    fr.length_m = static_cast<double>(fr.cells.size()) * f.resolution_m;
    if (fr.length_m < min_length_m) continue;
    for (std::uint32_t i : fr.cells)
      fr.centroid_m += centre_of_index(f, i);
    fr.centroid_m /= static_cast<double>(fr.cells.size());
    out.push_back(std::move(fr));
  }
  return out;
}

std::vector<float> path_distances(const Costmap& inflated, const Eigen::Vector2d& start_m, bool through_unknown) {
  const GridFrame& f = inflated.frame();
  const auto& c = inflated.cells();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> dist(f.size(), kInf);
  const Eigen::Vector2i s = f.cell_of(start_m);
  if (!f.contains(s.x(), s.y())) return dist;
  auto passable = [&](std::uint8_t v) {
    if (v == costmap::kNoInformation) return through_unknown;
    return v < costmap::kInscribedObstacle;
  };
  // The start's own blocked patch may be crossed outwards, never entered
  // from outside: cells that are not lethal and are reached before any
  // passable cell.
  const float step = static_cast<float>(f.resolution_m), diag = step * static_cast<float>(M_SQRT2);
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::size_t si = f.index(s.x(), s.y());
  dist[si] = 0.0f;
  open.emplace(0.0f, static_cast<std::uint32_t>(si));
  const bool start_blocked = !passable(c[si]);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Eigen::Vector2i cr = cell_of_index(f, i);
    const int col = cr.x(), row = cr.y();
    const bool here_blocked = !passable(c[i]);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const int cc = col + dc, rr = row + dr;
        if (!f.contains(cc, rr)) continue;
        const std::size_t j = f.index(cc, rr);
        const std::uint8_t v = c[j];
        const bool ok = passable(v) || (start_blocked && here_blocked && v < costmap::kLethalObstacle);
        if (!ok) continue;
        const float nd = d + ((dr != 0 && dc != 0) ? diag : step);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.emplace(nd, static_cast<std::uint32_t>(j));
        }
      }
  }
  return dist;
}

}  // namespace aimbot::stack::exploration
