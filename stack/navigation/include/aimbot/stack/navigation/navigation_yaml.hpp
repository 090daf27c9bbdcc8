// NavigatorOptions from YAML (`stack.navigation:`), every key checked;
// errors name the file and key.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/navigation/navigator.hpp"

namespace aimbot::stack::navigation {

// Keys: replan_period_s, path_check_period_s, blocked_replan_s, blocked_recover_s,
// progress_window_s, progress_min_m, localization_grace_s, sensor_grace_s,
// controller: {...ControllerOptions fields...}, planner: {global planner
// keys}, recovery: {chain: [clear_costmaps, rotate, wait, back_up], ...},
// teleop: {timeout_s, max_linear_mps, max_angular_radps,
// max_linear_decel_mps2, lookahead_s}.
void read_navigator_options(const io::CheckedYaml& y, NavigatorOptions& o);

}  // namespace aimbot::stack::navigation
