// Differential-drive odometry from cumulative encoder ticks (odom frame).
// Integrates each tick interval as a constant-curvature arc (exact for
// constant wheel speeds), so it does not depend on the stamp spacing: it
// never divides by a time difference.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

struct WheelOdometryParams {
  double wheel_radius_m = 0.15;
  double track_m = 0.5;
  int counts_per_rev = 4000;
};

class WheelOdometry {
 public:
  explicit WheelOdometry(const WheelOdometryParams& params, const hal::Pose2& start = {});
  // Feed ticks in time order; the first call only sets the reference.
  // Returns the pose in the odom frame after this reading.
  const hal::Pose2& update(const hal::WheelTicks& ticks);
  const hal::Pose2& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }

 private:
  WheelOdometryParams params_;
  hal::Pose2 pose_;
  std::optional<hal::WheelTicks> last_;
  double distance_m_ = 0.0;
};

}  // namespace aimbot::stack
