// Planar rigid-transform algebra on hal::Pose2, shared by every module that
// composes poses (io, eval, the stack, tests). Header-only, no Eigen.
// Convention: compose(a, b) = a * b; between(a, b) = a^-1 * b, i.e. b seen
// from a's frame. Angles are wrapped to [-pi, pi] (std::remainder).
#pragma once

#include <cmath>

#include "aimbot/hal/types.hpp"

namespace aimbot::hal {

inline double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, wrap_angle(a.yaw_rad + b.yaw_rad)};
}

inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, wrap_angle(-a.yaw_rad)};
}

inline Pose2 between(const Pose2& a, const Pose2& b) { return compose(inverse(a), b); }

}  // namespace aimbot::hal
