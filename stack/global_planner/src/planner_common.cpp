#include "planner_common.hpp"

#include <cmath>

namespace aimbot::stack::global_planner {

PlanStatus check_query(const GridModel& grid, const MapPrep& prep, Query* q, std::string* message) {
  q->start_cell = grid.cell_of(q->start_m);
  q->goal_cell = grid.cell_of(q->goal_m);
  const bool finite = q->start_m.allFinite() && q->goal_m.allFinite();
  if (!q->start_m.allFinite() || !grid.contains(q->start_cell)) {
    *message = "start is outside the costmap";
    return PlanStatus::kStartOffMap;
  }
  if (!finite || !grid.contains(q->goal_cell)) {
    *message = "goal is outside the costmap";
    return PlanStatus::kGoalOffMap;
  }
  if (!grid.cell_valid(q->start_cell.x(), q->start_cell.y())) {
    *message = "start cell is inscribed, lethal or (not allowed) unknown";
    return PlanStatus::kStartOccupied;
  }
  if (!grid.cell_valid(q->goal_cell.x(), q->goal_cell.y())) {
    *message = "goal cell is inscribed, lethal or (not allowed) unknown";
    return PlanStatus::kGoalOccupied;
  }
  const std::int32_t a = prep.component_of(grid.index(q->start_cell.x(), q->start_cell.y()));
  const std::int32_t b = prep.component_of(grid.index(q->goal_cell.x(), q->goal_cell.y()));
  if (a != b) {
    *message = "start and goal are in different connected components of valid cells";
    return PlanStatus::kNoPath;
  }
  q->component = a;
  return PlanStatus::kOk;
}

std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& path_m, double max_spacing_m) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : path_m) {
    if (!out.empty() && p == out.back()) continue;
    if (!out.empty()) {
      const Eigen::Vector2d a = out.back();
      const int pieces = static_cast<int>(std::ceil((p - a).norm() / max_spacing_m - 1e-9));
      for (int k = 1; k < pieces; ++k) out.push_back(a + (p - a) * (double(k) / pieces));
    }
    out.push_back(p);
  }
  if (out.size() == 1 && path_m.size() > 1) out.push_back(out.front());  // start == goal: keep "start ... goal"
  return out;
}

void fill_figures(const GridModel& grid, const MapPrep& prep, PlanResult& r) {
  r.length_m = 0.0;
  r.cost = 0.0;
  for (std::size_t i = 1; i < r.path_m.size(); ++i) {
    r.length_m += (r.path_m[i] - r.path_m[i - 1]).norm();
    r.cost += grid.segment_cost(r.path_m[i - 1], r.path_m[i]);
  }
  r.min_clearance_m = path_clearance_m(grid, prep, r.path_m);
}

}  // namespace aimbot::stack::global_planner
