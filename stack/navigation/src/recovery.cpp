#include "aimbot/stack/navigation/recovery.hpp"

#include <cmath>

namespace aimbot::stack::navigation {
namespace {

// Whether the straight drive of `distance_m` (negative: backward) from `p`
// stays out of cells the base centre may not enter.
bool straight_is_free(const hal::Pose2& p, double distance_m, const costmap::Costmap& local) {
  const double step = 0.5 * local.frame().resolution_m;
  const int n = static_cast<int>(std::ceil(std::abs(distance_m) / step));
  for (int k = 1; k <= n; ++k) {
    const double s = distance_m * k / n;
    const Eigen::Vector2d q(p.x_m + s * std::cos(p.yaw_rad), p.y_m + s * std::sin(p.yaw_rad));
    const std::uint8_t c = local.cost_at(q);
    if (c >= costmap::kInscribedObstacle && c != costmap::kNoInformation) return false;
  }
  return true;
}

}  // namespace

const char* to_string(RecoveryKind k) {
  switch (k) {
    case RecoveryKind::kClearCostmaps: return "clear_costmaps";
    case RecoveryKind::kRotate: return "rotate";
    case RecoveryKind::kWait: return "wait";
    case RecoveryKind::kBackUp: return "back_up";
  }
  return "?";
}

bool parse_recovery_kind(const std::string& name, RecoveryKind* out) {
  for (RecoveryKind k : {RecoveryKind::kClearCostmaps, RecoveryKind::kRotate, RecoveryKind::kWait, RecoveryKind::kBackUp})
    if (name == to_string(k)) {
      *out = k;
      return true;
    }
  return false;
}

Recovery::Recovery(RecoveryKind kind, const RecoveryOptions& options, const hal::Pose2& T_odom_base, hal::Stamp now)
    : kind_(kind), options_(options), start_(T_odom_base), start_s_(now), last_yaw_rad_(T_odom_base.yaw_rad) {}

Recovery::Step Recovery::step(const hal::Pose2& T_odom_base, hal::Stamp now, const costmap::Costmap& local) {
  Step s;
  if (now - start_s_ > options_.timeout_s) {
    s.done = true;
    s.detail = "timed out";
    return s;
  }
  switch (kind_) {
    case RecoveryKind::kClearCostmaps:
      s.done = s.succeeded = true;
      s.detail = "sensor layers cleared";
      break;
    case RecoveryKind::kRotate:
      turned_rad_ += std::abs(std::remainder(T_odom_base.yaw_rad - last_yaw_rad_, 2.0 * M_PI));
      last_yaw_rad_ = T_odom_base.yaw_rad;
      if (turned_rad_ >= options_.rotate_rad) {
        s.done = s.succeeded = true;
        s.detail = "turned";
      } else {
        // Slow down for the last part so the turn ends near its angle.
        const double left = options_.rotate_rad - turned_rad_;
        s.twist.angular_radps = std::min(options_.rotate_speed_radps, std::max(0.2, 2.0 * left));
      }
      break;
    case RecoveryKind::kWait:
      if (now - start_s_ >= options_.wait_s) {
        s.done = s.succeeded = true;
        s.detail = "waited";
      }
      break;
    case RecoveryKind::kBackUp: {
      const double moved = std::hypot(T_odom_base.x_m - start_.x_m, T_odom_base.y_m - start_.y_m);
      if (moved >= options_.backup_m) {
        s.done = s.succeeded = true;
        s.detail = "backed up";
      } else if (!straight_is_free(T_odom_base, -(options_.backup_m - moved) - 0.05, local)) {
        s.done = true;
        s.detail = "no room behind";
      } else {
        s.twist.linear_mps = -options_.backup_speed_mps;
      }
      break;
    }
  }
  return s;
}

}  // namespace aimbot::stack::navigation
