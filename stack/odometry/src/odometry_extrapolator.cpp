#include "aimbot/stack/odometry_extrapolator.hpp"

#include <algorithm>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::stack {

hal::Pose2 OdometryExtrapolator::at(const hal::Pose2& pose, hal::Stamp stamp, hal::Stamp now) {
  if (!last_ || stamp != last_->stamp) {
    before_ = last_;
    last_ = Reading{pose, stamp};
  }
  const double ahead_s = std::min(now - last_->stamp, max_s_);
  if (!before_ || ahead_s == 0.0) return last_->pose;
  const double dt_s = last_->stamp - before_->stamp;
  if (dt_s <= 0.0 || dt_s > max_s_) return last_->pose;  // no recent velocity to carry
  // The last interval's motion in the body frame, scaled to the time ahead
  // (a constant-velocity arc, to first order); a time between the last two
  // readings is interpolated the same way.
  const hal::Pose2 d = hal::between(before_->pose, last_->pose);
  const double k = std::max(ahead_s, -dt_s) / dt_s;
  return hal::compose(last_->pose, {d.x_m * k, d.y_m * k, d.yaw_rad * k});
}

}  // namespace aimbot::stack
