#include "aimbot/stack/global_planner/global_planner_yaml.hpp"

namespace aimbot::stack::global_planner {

void read_global_planner_options(const io::CheckedYaml& y, GlobalPlannerOptions& o) {
  o.kind = y.choice("kind", o.kind, {{"ompl", PlannerKind::kOmpl}, {"grid_astar", PlannerKind::kGridAStar}});
  o.cost.clearance_weight = y.number("clearance_weight", o.cost.clearance_weight, 0.0, 100.0);
  o.cost.allow_unknown = y.boolean("allow_unknown", o.cost.allow_unknown);
  o.cost.unknown_cost = y.number("unknown_cost", o.cost.unknown_cost, 0.0, 252.0);
  o.seed = static_cast<std::uint64_t>(y.number("seed", static_cast<double>(o.seed), 0.0, 9.0e15));
  o.iteration_budget = y.integer("iteration_budget", o.iteration_budget, 0, 100000000);
  o.wall_time_cap_s = y.number("wall_time_cap_s", o.wall_time_cap_s, 0.001, 600.0);
}

}  // namespace aimbot::stack::global_planner
