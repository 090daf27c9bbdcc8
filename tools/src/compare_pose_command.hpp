// `aimbot compare-pose SCENARIO.yaml`: drives a scenario once and feeds the
// same readings to every pose estimator of the stack, then prints one table
// row per estimator (final position and heading error, ATE after SE(2)
// alignment) against ground truth. Reproduces the original robot's
// comparison: odometry alone, scan matcher alone (no odometry), EKF
// (odometry + scan matcher + IMU), and graph SLAM.
#pragma once

#include <string>

namespace aimbot::tools {

int compare_pose_command(const std::string& scenario_path);

}  // namespace aimbot::tools
