// `aimbot emulate SCENARIO.yaml --out DIR`: the real backend's scenario in
// CI. It simulates the scenario's world in real time behind the robot's
// device protocols (sim/devices: the LMS1xx on TCP, the IMU and motors on
// pseudo-terminals, the servos in a sysfs folder), starts the robot program
// as a separate process (`aimbot run SCENARIO --backend real --devices
// DIR/devices.yaml --out DIR/robot`), and when it ends judges its outputs
// against the simulated ground truth: ATE of its SLAM trajectory, its map,
// collisions, the robot's own exit status. The robot process never sees the
// truth; both share only the machine's monotonic clock.
// Writes DIR/metrics.json, DIR/report.html, DIR/groundtruth.tum, DIR/robot.log.
// Returns the exit status: 0 when every criterion passes, 1 otherwise.
// Throws InputError on bad input.
#pragma once

#include <string>

namespace aimbot::tools {

int emulate_command(const std::string& scenario_path, const std::string& out_dir, bool quiet);

}  // namespace aimbot::tools
