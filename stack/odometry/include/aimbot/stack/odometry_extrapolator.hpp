// Wheel odometry carried to the robot program's time. A drive read slower
// than the program ticks (a SmartMotor daisy chain at 9600 baud answers its
// positions at about 20 Hz) gives steps: no motion for a few ticks, then all
// of it at once. A filter that fuses a gyro at every tick trusts those zero
// increments (their variance grows with the motion) and loses most of a
// turn. This carries the newest reading forward at the velocity between the
// last two readings, for at most max_s, so increments arrive smoothly; each
// new reading replaces the prediction. Readings stamped at the program's
// time (the simulator's) pass through unchanged.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

class OdometryExtrapolator {
 public:
  explicit OdometryExtrapolator(double max_s = 0.15) : max_s_(max_s) {}
  // `pose` (odom frame) was measured at `stamp`; the pose at `now` (s),
  // which may also lie between the last two readings.
  hal::Pose2 at(const hal::Pose2& pose, hal::Stamp stamp, hal::Stamp now);

 private:
  struct Reading {
    hal::Pose2 pose;
    hal::Stamp stamp = 0.0;
  };
  double max_s_;
  std::optional<Reading> last_, before_;
};

}  // namespace aimbot::stack
