// GlobalPlannerOptions from YAML (`stack.navigation.planner:`), every key
// checked; errors name the file and key.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/global_planner/global_planner.hpp"

namespace aimbot::stack::global_planner {

// Keys: kind (ompl | grid_astar), clearance_weight, allow_unknown,
// unknown_cost, seed, iteration_budget, wall_time_cap_s.
void read_global_planner_options(const io::CheckedYaml& y, GlobalPlannerOptions& o);

}  // namespace aimbot::stack::global_planner
