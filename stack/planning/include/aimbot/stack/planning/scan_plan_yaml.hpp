// ScanPlanConfig from YAML (`aimbot plan --config`, a scenario's `plan:`
// block, a mission's planning step): every key checked, errors naming the
// file and key.
#pragma once

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"

namespace aimbot::stack::planning {

// Reads planner settings from a mapping (keys: filter, goals, angles,
// camera, robot, start, coverage_resolution_m). Unknown keys are reported by
// the caller's reject_unknown_keys(). Throws InputError.
void read_plan_config(const io::CheckedYaml& y, ScanPlanConfig& config);

// Defaults with the camera height, pan limits and body radius of the robot.
ScanPlanConfig default_plan_config(const hal::RobotDescription& robot);

}  // namespace aimbot::stack::planning
