#include "aimbot/stack/global_planner/global_planner.hpp"

#include <limits>

#include "grid_astar.hpp"
#include "ompl_planner.hpp"
#include "planner_common.hpp"

namespace aimbot::stack::global_planner {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kStartOffMap: return "start_off_map";
    case PlanStatus::kGoalOffMap: return "goal_off_map";
    case PlanStatus::kStartOccupied: return "start_occupied";
    case PlanStatus::kGoalOccupied: return "goal_occupied";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kTimeout: return "timeout";
  }
  return "?";
}

const char* to_string(PlannerKind kind) { return kind == PlannerKind::kOmpl ? "ompl" : "grid_astar"; }

bool parse_planner_kind(const std::string& name, PlannerKind* out) {
  if (name == "ompl") *out = PlannerKind::kOmpl;
  else if (name == "grid_astar") *out = PlannerKind::kGridAStar;
  else return false;
  return true;
}

std::unique_ptr<GlobalPlanner> make_global_planner(const GlobalPlannerOptions& options) {
  if (options.kind == PlannerKind::kGridAStar)
    return std::make_unique<CheckedPlanner<GridAStar>>(options, GridAStar());
  return make_ompl_planner(options, OmplTuning());
}

double path_cost(const costmap::Costmap& inflated, const std::vector<Eigen::Vector2d>& path_m, const PathCostModel& model) {
  const GridModel grid(inflated, model);
  if (path_m.empty()) return 0.0;
  if (!grid.point_valid(path_m.front())) return std::numeric_limits<double>::infinity();
  double cost = 0.0;
  for (std::size_t i = 1; i < path_m.size(); ++i) cost += grid.segment_cost(path_m[i - 1], path_m[i]);
  return cost;
}

}  // namespace aimbot::stack::global_planner
