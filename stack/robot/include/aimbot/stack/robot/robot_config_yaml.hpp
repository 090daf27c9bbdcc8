// RobotConfig from YAML (the `stack:` block of a scenario or mission), every
// key checked by the module that owns it; errors name the file and key.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/robot/robot_config.hpp"

namespace aimbot::stack::robot {

// Keys: localization: {mode: odometry|slam|amcl, use_odometry, loop_closure,
// scan_graph (SLAM's final scan-level refinement, scan_graph.hpp),
// global_start, feed: ekf|odometry, initial_pose: {x_m, y_m, yaw_deg}},
// costmap: {costmap_yaml.hpp}, navigation: {navigation_yaml.hpp},
// scans: {save: off|every_frame|requested, depth_smoothing_px,
// depth_smoothing_sigma_k, depth_smoothing_gate_sigmas}, control_period_s,
// global_costmap_period_s, sensor_timeout_s, navigation_tilt_deg,
// map_padding_m. `has_initial_pose` tells whether the file gave one.
void read_robot_config(const io::CheckedYaml& y, RobotConfig& config, bool* has_initial_pose = nullptr);

}  // namespace aimbot::stack::robot
