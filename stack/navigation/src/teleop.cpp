#include "aimbot/stack/navigation/teleop.hpp"

#include <algorithm>
#include <cmath>

namespace aimbot::stack::navigation {
namespace {

// Whether driving `twist` from `start` for `horizon_s` is refused. From a
// free start: when it enters an inscribed (or lethal) cell. From a start
// already within the inscribed band, where every nearby cell costs the same:
// unless it ends on a cheaper cell (backing away) without touching a lethal
// one. Sampled every 2.5 cm of travel (and 0.05 rad of turn), so no 5 cm
// cell is stepped over; cells without information never block.
bool path_blocked(const hal::Pose2& start, const hal::Twist2& twist, double horizon_s, const costmap::Costmap& map) {
  auto known = [](std::uint8_t c) { return c != costmap::kNoInformation; };
  const std::uint8_t here = map.cost_at({start.x_m, start.y_m});
  const bool in_band = known(here) && here >= costmap::kInscribedObstacle;
  const double travel = std::abs(twist.linear_mps) * horizon_s, turn = std::abs(twist.angular_radps) * horizon_s;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(travel / 0.025, turn / 0.05))));
  const double dt = horizon_s / steps;
  hal::Pose2 p = start;
  for (int k = 0; k < steps; ++k) {
    p.x_m += twist.linear_mps * dt * std::cos(p.yaw_rad + 0.5 * twist.angular_radps * dt);
    p.y_m += twist.linear_mps * dt * std::sin(p.yaw_rad + 0.5 * twist.angular_radps * dt);
    p.yaw_rad += twist.angular_radps * dt;
    const std::uint8_t c = map.cost_at({p.x_m, p.y_m});
    if (!known(c)) continue;
    if (c >= (in_band ? costmap::kLethalObstacle : costmap::kInscribedObstacle)) return true;
  }
  if (!in_band) return false;
  const std::uint8_t end = map.cost_at({p.x_m, p.y_m});
  return !(known(end) && end < here);
}

}  // namespace

void Teleop::command(const hal::Twist2& twist, hal::Stamp now) {
  if (!std::isfinite(twist.linear_mps) || !std::isfinite(twist.angular_radps) || !std::isfinite(now)) {
    ++dropped_;
    return;
  }
  twist_.linear_mps = std::clamp(twist.linear_mps, -options_.max_linear_mps, options_.max_linear_mps);
  twist_.angular_radps = std::clamp(twist.angular_radps, -options_.max_angular_radps, options_.max_angular_radps);
  received_s_ = now;
  received_ = true;
  ++commands_;
}

TeleopStep Teleop::step(hal::Stamp now, const hal::Pose2& T_odom_base, const costmap::Costmap& local_inflated) {
  TeleopStep out;
  if (!active(now)) return out;  // stop: no command holds
  out.command = twist_;
  if (twist_.linear_mps == 0.0 || local_inflated.empty()) return out;
  const double v = std::abs(twist_.linear_mps);
  const double horizon_s = v / options_.max_linear_decel_mps2 + options_.lookahead_s;
  if (path_blocked(T_odom_base, twist_, horizon_s, local_inflated)) {
    out.command.linear_mps = 0.0;
    out.blocked = true;
    ++blocked_steps_;
  }
  return out;
}

}  // namespace aimbot::stack::navigation
