#include "aimbot/stack/navigation/controller.hpp"

#include "aimbot/hal/pose2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aimbot::stack::navigation {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

hal::Pose2 advance_arc(const hal::Pose2& p, double v, double w, double dt) {
  // Exact constant-twist integration (a straight line when w is ~0).
  hal::Pose2 q = p;
  if (std::abs(w) < 1e-6) {
    q.x_m += v * dt * std::cos(p.yaw_rad);
    q.y_m += v * dt * std::sin(p.yaw_rad);
  } else {
    const double r = v / w;
    q.x_m += r * (std::sin(p.yaw_rad + w * dt) - std::sin(p.yaw_rad));
    q.y_m -= r * (std::cos(p.yaw_rad + w * dt) - std::cos(p.yaw_rad));
  }
  q.yaw_rad = wrap(p.yaw_rad + w * dt);
  return q;
}

double approach(double value, double target, double max_delta) { return value + std::clamp(target - value, -max_delta, max_delta); }

}  // namespace

const char* to_string(ControlStatus s) {
  switch (s) {
    case ControlStatus::kFollowing: return "following";
    case ControlStatus::kTurning: return "turning";
    case ControlStatus::kAligning: return "aligning";
    case ControlStatus::kArrived: return "arrived";
    case ControlStatus::kBlocked: return "blocked";
  }
  return "?";
}

struct Controller::Rollout {
  bool admissible = false;
  double free_m = 0.0;
  hal::Pose2 end_map;
  double max_cost = 0.0;
};

Controller::Controller(const ControllerOptions& options) : options_(options) {}

void Controller::set_path(Path path_map, std::optional<double> goal_yaw_rad) {
  // A replan to the same goal keeps the final alignment going (resetting it
  // at the goal made the base turn toward a point a few cm away instead).
  const bool same_goal = !path_.empty() && !path_map.empty() && (path_.back() - path_map.back()).norm() < 1e-3;
  path_ = densified(path_map, 0.05);
  goal_yaw_ = goal_yaw_rad;
  progress_segment_ = 0;
  aligning_ = aligning_ && same_goal;
}

void Controller::clear() {
  path_.clear();
  goal_yaw_.reset();
  progress_segment_ = 0;
  aligning_ = false;
}

double Controller::free_distance(const hal::Pose2& T_odom_base, double v, double w, const costmap::Costmap& local) const {
  const auto cost = [&](const hal::Pose2& p) { return local.cost_at(Eigen::Vector2d(p.x_m, p.y_m)); };
  // Already inside the inscribed band (a person stepped close, or the
  // estimate moved): only lethal cells stop the base, so it can get out.
  const std::uint8_t limit = cost(T_odom_base) >= costmap::kInscribedObstacle ? costmap::kLethalObstacle : costmap::kInscribedObstacle;
  if (std::abs(v) < 1e-9) return cost(T_odom_base) == costmap::kLethalObstacle ? 0.0 : std::numeric_limits<double>::infinity();
  const double step_s = std::min(options_.rollout_step_s, 0.5 * local.frame().resolution_m / std::abs(v));
  hal::Pose2 p = T_odom_base;
  for (double t = step_s; t <= options_.horizon_s + 1e-9; t += step_s) {
    p = advance_arc(T_odom_base, v, w, t);
    const std::uint8_t c = cost(p);
    if (c >= limit && c != costmap::kNoInformation) return std::abs(v) * (t - step_s);
  }
  return std::numeric_limits<double>::infinity();
}

Controller::Rollout Controller::roll_out(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, double v, double w,
                                         const costmap::Costmap& local, double remaining_m) const {
  Rollout r;
  r.free_m = free_distance(T_odom_base, v, w, local);
  const double brake_m = v * v / (2.0 * options_.brake_decel_mps2) + v * options_.control_period_s + 0.02;
  r.admissible = r.free_m >= brake_m;
  // Score the arc up to where it stops being free, and never past the goal
  // (an arc that overshoots would look like turning back).
  const double horizon_m = std::min(std::abs(v) * options_.horizon_s, remaining_m + 0.01);
  const double t_end = std::abs(v) > 1e-9 ? std::min(horizon_m, r.free_m) / std::abs(v) : options_.horizon_s;
  r.end_map = advance_arc(T_map_base, v, w, t_end);
  const int n = std::max(1, static_cast<int>(std::ceil(t_end / options_.rollout_step_s)));
  for (int k = 1; k <= n; ++k) {
    const hal::Pose2 p = advance_arc(T_odom_base, v, w, t_end * k / n);
    const std::uint8_t c = local.cost_at(Eigen::Vector2d(p.x_m, p.y_m));
    if (c <= costmap::kMaxNonObstacle) r.max_cost = std::max(r.max_cost, static_cast<double>(c));
  }
  return r;
}

hal::Twist2 Controller::turn_toward(double e, const hal::Twist2& current) const {
  const double dt = options_.control_period_s, a = options_.max_angular_accel_radps2;
  // Fastest turn that can still stop at the target (w^2 <= 2 a |e|).
  const double w_target = std::copysign(std::min({options_.max_angular_radps, 0.9 * std::sqrt(2.0 * a * std::abs(e)), 3.0 * std::abs(e)}), e);
  hal::Twist2 t;
  t.linear_mps = std::max(0.0, approach(current.linear_mps, 0.0, options_.max_linear_accel_mps2 * dt));
  t.angular_radps = approach(current.angular_radps, w_target, a * dt);
  return t;
}

ControlCommand Controller::align(const hal::Pose2& T_map_base, const hal::Twist2& current, double yaw_goal) const {
  ControlCommand c;
  const double e = wrap(yaw_goal - T_map_base.yaw_rad);
  if (std::abs(e) < options_.yaw_tolerance_rad && std::abs(current.angular_radps) < 0.1 && std::abs(current.linear_mps) < 0.02) {
    c.status = ControlStatus::kArrived;
    return c;
  }
  c.twist = turn_toward(e, current);
  c.status = ControlStatus::kAligning;
  return c;
}

double Controller::speed_limit(const hal::Pose2& T_map_base, const PathPoint& nearest, double remaining_m, std::uint8_t cost_here) const {
  double v = options_.max_linear_mps;
  if (cost_here <= costmap::kMaxNonObstacle) v *= 1.0 / (1.0 + static_cast<double>(cost_here) / options_.slow_cost);
  // Pure-pursuit radius toward the look-ahead point: slow in tight turns.
  const Eigen::Vector2d carrot = point_along(path_, nearest, options_.lookahead_m);
  const double c = std::cos(T_map_base.yaw_rad), s = std::sin(T_map_base.yaw_rad);
  const Eigen::Vector2d d = carrot - Eigen::Vector2d(T_map_base.x_m, T_map_base.y_m);
  const double lateral = -s * d.x() + c * d.y();
  if (std::abs(lateral) > 1e-6) {
    const double radius = d.squaredNorm() / (2.0 * std::abs(lateral));
    if (radius < options_.min_turn_radius_m) v *= std::max(0.2, radius / options_.min_turn_radius_m);
  }
  // Arrive without overshoot.
  v = std::min({v, options_.approach_gain_per_s * remaining_m + 0.02, std::sqrt(2.0 * options_.brake_decel_mps2 * remaining_m)});
  return v;
}

Eigen::Vector2d Controller::pursuit_carrot(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, const PathPoint& nearest,
                                           double remaining_m, const costmap::Costmap& local) const {
  // The look-ahead point, brought closer until the straight line to it is
  // clear of the inscribed band: past a door the path turns, and a far
  // carrot would pull the base across the jamb (pure pursuit cuts corners
  // by about the look-ahead). The line is checked in the odom frame.
  const hal::Pose2 T_odom_map = hal::compose(T_odom_base, hal::inverse(T_map_base));
  const auto to_odom = [&](const Eigen::Vector2d& p) {
    const hal::Pose2 q = hal::compose(T_odom_map, hal::Pose2{p.x(), p.y(), 0.0});
    return Eigen::Vector2d(q.x_m, q.y_m);
  };
  const Eigen::Vector2d from = to_odom(Eigen::Vector2d(T_map_base.x_m, T_map_base.y_m));
  const bool inside = local.cost_at(from) >= costmap::kInscribedObstacle;
  double look = std::min(options_.lookahead_m, std::max(remaining_m, 0.05));
  Eigen::Vector2d carrot = point_along(path_, nearest, look);
  for (int tries = 0; tries < 4 && !inside && look > 0.15; ++tries) {
    const Eigen::Vector2d to = to_odom(carrot);
    const double step = 0.5 * local.frame().resolution_m;
    const int n = static_cast<int>(std::ceil((to - from).norm() / step));
    bool clear = true;
    for (int i = 1; i <= n && clear; ++i) {
      const std::uint8_t c = local.cost_at(from + (to - from) * (static_cast<double>(i) / n));
      clear = c < costmap::kInscribedObstacle || c == costmap::kNoInformation;
    }
    if (clear) break;
    look *= 0.5;
    carrot = point_along(path_, nearest, look);
  }
  return carrot;
}

ControlCommand Controller::step(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, const hal::Twist2& current,
                                const costmap::Costmap& local) {
  ControlCommand out;
  if (path_.empty()) {
    out.status = ControlStatus::kBlocked;
    return out;
  }
  const Eigen::Vector2d pos(T_map_base.x_m, T_map_base.y_m);
  const PathPoint nearest = nearest_on_path(path_, pos, progress_segment_, progress_segment_ + 60);
  progress_segment_ = nearest.segment;
  out.remaining_m = length_from(path_, nearest);
  const double to_goal_m = (path_.back() - pos).norm();
  // At the goal: within the tolerance, or beside it at the end of the path
  // (a lateral offset of a few cm that only a manoeuvre could remove).
  const bool at_goal = (to_goal_m < options_.xy_tolerance_m && out.remaining_m < 2.0 * options_.xy_tolerance_m + 0.05) ||
                       (to_goal_m < 2.0 * options_.xy_tolerance_m && out.remaining_m < 0.5 * options_.xy_tolerance_m);
  if (at_goal || (aligning_ && to_goal_m < 4.0 * options_.xy_tolerance_m)) {
    aligning_ = true;
    if (std::abs(current.linear_mps) > 0.02) {  // stop first
      out.twist.linear_mps = approach(current.linear_mps, 0.0, options_.max_linear_accel_mps2 * options_.control_period_s);
      out.twist.angular_radps = approach(current.angular_radps, 0.0, options_.max_angular_accel_radps2 * options_.control_period_s);
      out.status = ControlStatus::kAligning;
      return out;
    }
    if (goal_yaw_) return align(T_map_base, current, *goal_yaw_);
    out.status = ControlStatus::kArrived;
    return out;
  }
  aligning_ = false;

  const Eigen::Vector2d carrot = pursuit_carrot(T_map_base, T_odom_base, nearest, out.remaining_m, local);
  const Eigen::Vector2d to_carrot = carrot - pos;
  const double heading_error = to_carrot.norm() > 1e-6 ? wrap(std::atan2(to_carrot.y(), to_carrot.x()) - T_map_base.yaw_rad) : 0.0;
  if (std::abs(heading_error) > options_.rotate_in_place_rad) {
    out.twist = turn_toward(heading_error, current);
    out.status = ControlStatus::kTurning;
    return out;
  }

  const double dt = options_.control_period_s;
  const std::uint8_t cost_here = local.cost_at(Eigen::Vector2d(T_odom_base.x_m, T_odom_base.y_m));
  const double v_limit = speed_limit(T_map_base, nearest, out.remaining_m, cost_here);
  const double v_lo = std::max(0.0, current.linear_mps - options_.max_linear_accel_mps2 * dt);
  const double v_hi = std::max(v_lo, std::min(v_limit, current.linear_mps + options_.max_linear_accel_mps2 * dt));
  const double w_lo = std::max(-options_.max_angular_radps, current.angular_radps - options_.max_angular_accel_radps2 * dt);
  const double w_hi = std::min(options_.max_angular_radps, current.angular_radps + options_.max_angular_accel_radps2 * dt);
  // Pure pursuit first (it follows the path closely, through doors): the arc
  // through the look-ahead point at the regulated speed, kept if the base can
  // brake on it before anything; else the dynamic window looks for a way round.
  {
    const double curvature = 2.0 * std::sin(heading_error) / std::max(to_carrot.norm(), 0.05);
    double v = v_hi;
    double w = std::clamp(v * curvature, w_lo, w_hi);
    if (std::abs(curvature) > 1e-6 && std::abs(w) < std::abs(v * curvature)) v = std::max(v_lo, std::abs(w / curvature));
    const double brake_m = v * v / (2.0 * options_.brake_decel_mps2) + v * options_.control_period_s + 0.02;
    if (v > 0.005 && free_distance(T_odom_base, v, w, local) >= brake_m) {
      out.twist = {v, w};
      out.status = ControlStatus::kFollowing;
      return out;
    }
  }
  double best_score = -std::numeric_limits<double>::infinity();
  hal::Twist2 best;
  bool found = false;
  const int nv = std::max(2, options_.linear_samples), nw = std::max(3, options_.angular_samples);
  for (int i = 0; i < nv; ++i) {
    const double v = v_lo + (v_hi - v_lo) * i / (nv - 1);
    for (int j = 0; j < nw; ++j) {
      const double w = w_lo + (w_hi - w_lo) * j / (nw - 1);
      const Rollout r = roll_out(T_map_base, T_odom_base, v, w, local, out.remaining_m);
      if (!r.admissible) continue;
      const Eigen::Vector2d end(r.end_map.x_m, r.end_map.y_m);
      const PathPoint end_near = nearest_on_path(path_, end, nearest.segment, nearest.segment + 80);
      const double progress = out.remaining_m - length_from(path_, end_near);
      const Eigen::Vector2d ahead = point_along(path_, end_near, options_.lookahead_m) - end;
      // At the goal the heading is the final alignment's business.
      const double heading = ahead.norm() > 0.05 ? std::abs(wrap(std::atan2(ahead.y(), ahead.x()) - r.end_map.yaw_rad)) : 0.0;
      const double score = options_.w_progress * progress - options_.w_path_distance * end_near.distance_m -
                           options_.w_heading * heading - options_.w_obstacle * r.max_cost / 252.0;
      if (score > best_score) {
        best_score = score;
        best = {v, w};
        found = true;
      }
    }
  }
  if (!found || best.linear_mps < 0.005) {
    // Nothing moves the base forward safely: brake (and report it).
    out.twist.linear_mps = std::max(0.0, approach(current.linear_mps, 0.0, options_.brake_decel_mps2 * dt));
    out.twist.angular_radps = found ? best.angular_radps : approach(current.angular_radps, 0.0, options_.max_angular_accel_radps2 * dt);
    out.status = found && std::abs(best.angular_radps) > 0.05 ? ControlStatus::kFollowing : ControlStatus::kBlocked;
    if (!found) out.status = ControlStatus::kBlocked;
    return out;
  }
  out.twist = best;
  out.status = ControlStatus::kFollowing;
  return out;
}

}  // namespace aimbot::stack::navigation
