// `aimbot run --backend real`: the robot program on the robot's own devices
// (hal/real), in the robot's time. The same robot program and tasks as in
// simulation (a mission, a scan tour); no ground truth exists here, so the
// run reports what the robot itself knows: its map and trajectory, how its
// task ended, and every device's counters. A judge with ground truth (such
// as `aimbot emulate`) scores those outputs from outside.
#pragma once

#include <chrono>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "backend_factory.hpp"
#include "run_scenario.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

// Runs until the task ends, duration_s passes on the robot's clock, or
// SIGINT/SIGTERM; writes slam_trajectory.tum, slam_map.*, task.txt,
// metrics.json and report.html into options.out_dir. Its pass criteria are
// the task's own (task_completed, mission_completed); the scenario's criteria
// are its judge's.
eval::MetricsReport run_real(const Scenario& sc, const RunOptions& options, const hal::RobotDescription& robot, BackendHandle& backend,
                             std::chrono::steady_clock::time_point wall_start);

}  // namespace aimbot::tools
