// Recovery behaviours (after Nav2's): what the navigator tries, in a bounded
// chain, when the base is blocked, makes no progress or cannot plan. Each is
// a small state machine stepped at the control rate; it ends with a result
// and a reason, never by itself looping.
//  - clear costmaps: forget the sensor layers (stale marks of a person who
//    left); done at once (the navigator does the clearing);
//  - rotate: turn in place by rotate_rad (a round base cannot hit anything
//    turning; the sensors see around it, and AMCL gets new views);
//  - wait: stand still for wait_s (a person in a doorway walks on);
//  - back up: drive backward backup_m when the local costmap behind is free
//    for it (fails otherwise: the LiDAR does not see behind, so only what
//    was seen before counts).
#pragma once

#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::navigation {

enum class RecoveryKind { kClearCostmaps, kRotate, kWait, kBackUp };
const char* to_string(RecoveryKind kind);
// "clear_costmaps", "rotate", "wait", "back_up"; false otherwise.
bool parse_recovery_kind(const std::string& name, RecoveryKind* out);

struct RecoveryOptions {
  std::vector<RecoveryKind> chain = {RecoveryKind::kClearCostmaps, RecoveryKind::kRotate, RecoveryKind::kWait,
                                     RecoveryKind::kBackUp};
  int max_rounds = 2;  // passes over the chain for one cause before the goal fails
  int max_per_goal = 10;  // recoveries of any cause for one goal
  double rotate_rad = 2.0 * M_PI;
  double rotate_speed_radps = 0.8;
  double wait_s = 4.0;
  double backup_m = 0.25;
  double backup_speed_mps = 0.1;
  double timeout_s = 20.0;  // any behaviour
};

class Recovery {
 public:
  struct Step {
    hal::Twist2 twist;
    bool done = false;
    bool succeeded = false;
    std::string detail;  // why it ended (when done)
  };

  Recovery(RecoveryKind kind, const RecoveryOptions& options, const hal::Pose2& T_odom_base, hal::Stamp now);
  RecoveryKind kind() const { return kind_; }
  // One control period with the base's odometry pose and the local costmap.
  Step step(const hal::Pose2& T_odom_base, hal::Stamp now, const costmap::Costmap& local_inflated);

 private:
  RecoveryKind kind_;
  RecoveryOptions options_;
  hal::Pose2 start_;
  hal::Stamp start_s_;
  double turned_rad_ = 0.0;
  double last_yaw_rad_;
};

}  // namespace aimbot::stack::navigation
