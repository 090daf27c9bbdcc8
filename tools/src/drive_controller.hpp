// The scripted drive used by scenarios and benchmarks: turn toward the
// waypoint, then drive with a heading correction, slowing near the goal so
// the reach radius is not overshot. It steers on the pose it is given (ground
// truth in scenarios: it is the test harness, not the stack).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::tools {

inline hal::Twist2 follow_waypoint(const hal::Pose2& pose, const Eigen::Vector2d& goal, double speed_mps,
                                   double yaw_rate_radps) {
  const Eigen::Vector2d to = goal - Eigen::Vector2d(pose.x_m, pose.y_m);
  const double heading_error = std::remainder(std::atan2(to.y(), to.x()) - pose.yaw_rad, 2.0 * M_PI);
  hal::Twist2 t;
  t.angular_radps = std::clamp(2.0 * heading_error, -yaw_rate_radps, yaw_rate_radps);
  if (std::abs(heading_error) < 0.5) t.linear_mps = std::min(speed_mps, 0.8 * to.norm() + 0.05) * std::cos(heading_error);
  return t;
}

}  // namespace aimbot::tools
