#include "aimbot/stack/wheel_odometry.hpp"

#include <cmath>

namespace aimbot::stack {

WheelOdometry::WheelOdometry(const WheelOdometryParams& params, const hal::Pose2& start)
    : params_(params), pose_(start) {}

const hal::Pose2& WheelOdometry::update(const hal::WheelTicks& ticks) {
  if (!last_) {
    last_ = ticks;
    return pose_;
  }
  const double m_per_count = 2.0 * M_PI * params_.wheel_radius_m / params_.counts_per_rev;
  const double dl = static_cast<double>(ticks.left - last_->left) * m_per_count;
  const double dr = static_cast<double>(ticks.right - last_->right) * m_per_count;
  last_ = ticks;
  const double ds = 0.5 * (dl + dr);
  const double dth = (dr - dl) / params_.track_m;
  // Arc integration; the midpoint heading is exact for a constant-curvature arc
  // up to the chord-length factor sin(dth/2)/(dth/2).
  const double chord = std::abs(dth) > 1e-9 ? ds * std::sin(0.5 * dth) / (0.5 * dth) : ds;
  const double mid = pose_.yaw_rad + 0.5 * dth;
  pose_.x_m += chord * std::cos(mid);
  pose_.y_m += chord * std::sin(mid);
  pose_.yaw_rad = std::remainder(pose_.yaw_rad + dth, 2.0 * M_PI);
  distance_m_ += std::abs(ds);
  return pose_;
}

}  // namespace aimbot::stack
