#include "grid_astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace aimbot::stack::global_planner {
namespace {

// Octile distance in cells: admissible and consistent for 8-connected steps
// whose cost per cell of length is at least 1.
double octile(int dx, int dy) {
  const int a = std::abs(dx), b = std::abs(dy);
  return std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b);
}

}  // namespace

PlanStatus GridAStar::search(const GridModel& grid, const MapPrep&, const Query& q, std::vector<Eigen::Vector2d>* path_m,
                             std::string* message) {
  const auto& f = grid.frame();
  if (g_.size() != f.size()) {
    g_.assign(f.size(), 0.0);
    parent_.assign(f.size(), 0);
    stamp_.assign(f.size(), 0);
    query_ = 0;
  }
  if (++query_ == 0) {  // stamps wrapped: forget them all once
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
  const double res = f.resolution_m;
  const std::uint32_t start = static_cast<std::uint32_t>(grid.index(q.start_cell.x(), q.start_cell.y()));
  const std::uint32_t goal = static_cast<std::uint32_t>(grid.index(q.goal_cell.x(), q.goal_cell.y()));
  const int gx = q.goal_cell.x(), gy = q.goal_cell.y();
  // Min-heap on f; among equal f the deeper node (larger g) first.
  const auto later = [](const Open& a, const Open& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); };
  heap_.clear();
  g_[start] = 0.0;
  parent_[start] = start;
  stamp_[start] = query_;
  heap_.push_back({octile(q.start_cell.x() - gx, q.start_cell.y() - gy) * res, 0.0, start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::size_t expanded = 0;
  bool found = false, capped = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Open top = heap_.back();
    heap_.pop_back();
    if (top.g > g_[top.cell]) continue;  // stale entry
    if (top.cell == goal) {
      found = true;
      break;
    }
    if ((++expanded & 4095) == 0 && std::chrono::steady_clock::now() > q.deadline) {
      capped = true;
      break;
    }
    const int col = static_cast<int>(top.cell % f.width), row = static_cast<int>(top.cell / f.width);
    const double m0 = grid.multiplier(top.cell);
    for (int k = 0; k < 8; ++k) {
      const int nc = col + kDx[k], nr = row + kDy[k];
      if (!grid.cell_valid(nc, nr)) continue;
      if (k >= 4 && (!grid.cell_valid(nc, row) || !grid.cell_valid(col, nr))) continue;
      const std::uint32_t n = static_cast<std::uint32_t>(grid.index(nc, nr));
      const double step_m = (k >= 4 ? std::sqrt(2.0) : 1.0) * res;
      const double g = top.g + step_m * 0.5 * (m0 + grid.multiplier(n));
      if (stamp_[n] == query_ && g >= g_[n]) continue;
      stamp_[n] = query_;
      g_[n] = g;
      parent_[n] = top.cell;
      heap_.push_back({g + octile(nc - gx, nr - gy) * res, g, n});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  if (!found) {
    // Unreachable with start and goal in one component; kept as a typed answer.
    *message = capped ? "grid A*: wall-time cap reached" : "grid A*: the open list ran empty";
    return capped ? PlanStatus::kTimeout : PlanStatus::kNoPath;
  }
  std::vector<Eigen::Vector2d> reversed{q.goal_m};
  for (std::uint32_t c = goal;; c = parent_[c]) {
    reversed.push_back(grid.center_of(static_cast<int>(c % f.width), static_cast<int>(c / f.width)));
    if (c == start) break;
  }
  reversed.push_back(q.start_m);
  path_m->assign(reversed.rbegin(), reversed.rend());
  return PlanStatus::kOk;
}

}  // namespace aimbot::stack::global_planner
