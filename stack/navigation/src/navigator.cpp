// The navigator's state machine: safety gates, following, progress and the
// recovery chain (planning is navigator_plan.cpp).
#include "aimbot/stack/navigation/navigator.hpp"

#include <algorithm>
#include <cmath>

#include "navigator_util.hpp"

namespace aimbot::stack::navigation {

const char* to_string(NavStatus s) {
  switch (s) {
    case NavStatus::kIdle: return "idle";
    case NavStatus::kActive: return "active";
    case NavStatus::kSucceeded: return "succeeded";
    case NavStatus::kFailed: return "failed";
    case NavStatus::kCanceled: return "canceled";
  }
  return "?";
}

const char* to_string(NavFailure f) {
  switch (f) {
    case NavFailure::kNone: return "none";
    case NavFailure::kNoMap: return "no_map";
    case NavFailure::kGoalOffMap: return "goal_off_map";
    case NavFailure::kGoalOccupied: return "goal_occupied";
    case NavFailure::kStartOccupied: return "start_occupied";
    case NavFailure::kNoPath: return "no_path";
    case NavFailure::kPlannerTimeout: return "planner_timeout";
    case NavFailure::kBlocked: return "blocked";
    case NavFailure::kLocalizationLost: return "localization_lost";
    case NavFailure::kSensorTimeout: return "sensor_timeout";
  }
  return "?";
}

Navigator::Navigator(const NavigatorOptions& options)
    : options_(options), planner_(global_planner::make_global_planner(options.planner)), controller_(options.controller) {}

Navigator::~Navigator() = default;

void Navigator::log(hal::Stamp t, std::string what) { events_.push_back({t, std::move(what)}); }

void Navigator::start(const NavGoal& goal, hal::Stamp now) {
  goal_ = goal;
  status_ = NavStatus::kActive;
  failure_ = NavFailure::kNone;
  message_.clear();
  phase_ = Phase::kPlan;
  recovery_.reset();
  chain_index_ = 0;
  rounds_ = 0;
  goal_recoveries_ = 0;
  recovery_cause_ = NavFailure::kNone;
  substitute_goal_ = false;
  goal_occupied_since_s_ = -1.0;
  last_plan_s_ = -1e9;
  blocked_since_s_ = lost_since_s_ = silent_since_s_ = -1.0;
  progress_mark_s_ = started_s_ = now;
  best_goal_distance_m_ = best_yaw_error_rad_ = 1e18;
  controller_.clear();
  log(now, detail::format("goal (%.2f, %.2f) yaw %.0f deg", goal.T_map_goal.x_m, goal.T_map_goal.y_m, goal.T_map_goal.yaw_rad * 180.0 / M_PI));
}

void Navigator::cancel(hal::Stamp now) {
  if (status_ == NavStatus::kActive) finish(now, NavStatus::kCanceled, NavFailure::kNone, "canceled");
}

void Navigator::finish(hal::Stamp t, NavStatus status, NavFailure failure, std::string message) {
  status_ = status;
  failure_ = failure;
  message_ = std::move(message);
  recovery_.reset();
  controller_.clear();
  log(t, std::string(to_string(status)) + (failure != NavFailure::kNone ? std::string(" (") + to_string(failure) + ")" : "") +
             (message_.empty() ? "" : ": " + message_));
}

hal::Twist2 Navigator::stop(const hal::Twist2&) const { return hal::Twist2{}; }

hal::Twist2 Navigator::step(const NavInput& in) {
  if (status_ != NavStatus::kActive) return stop(in.current);
  // Never move blind: a silent LiDAR or a lost estimate stops the base.
  if (!in.sensors_fresh) {
    if (silent_since_s_ < 0) {
      silent_since_s_ = in.now;
      log(in.now, "stopped: LiDAR silent");
    }
    if (in.now - silent_since_s_ > options_.sensor_grace_s) finish(in.now, NavStatus::kFailed, NavFailure::kSensorTimeout, "no LiDAR scan");
    return stop(in.current);
  }
  silent_since_s_ = -1.0;
  if (!in.localized && phase_ != Phase::kRecover) {
    if (lost_since_s_ < 0) {
      lost_since_s_ = in.now;
      log(in.now, "stopped: localization lost");
    }
    if (in.now - lost_since_s_ > options_.localization_grace_s) begin_recovery(in, NavFailure::kLocalizationLost, "localization lost");
    return stop(in.current);
  }
  if (in.localized) lost_since_s_ = -1.0;
  if (!in.global_inflated || in.global_inflated->empty() || !in.local_inflated) {
    if (in.now - started_s_ > options_.map_grace_s) finish(in.now, NavStatus::kFailed, NavFailure::kNoMap, "no costmap");
    return stop(in.current);
  }
  switch (phase_) {
    case Phase::kPlan:
      if (!plan(in)) return stop(in.current);
      phase_ = Phase::kFollow;
      progress_mark_s_ = in.now;
      best_goal_distance_m_ = best_yaw_error_rad_ = 1e18;
      return follow(in);
    case Phase::kFollow: return follow(in);
    case Phase::kRecover: return recover(in);
  }
  return stop(in.current);
}

hal::Twist2 Navigator::follow(const NavInput& in) {
  bool replan = in.now - last_plan_s_ >= options_.replan_period_s;
  if (!replan && in.now - last_path_check_s_ >= options_.path_check_period_s) {
    last_path_check_s_ = in.now;
    replan = path_blocked(*in.global_inflated);
  }
  if (replan) {
    // Replan from where the base is; a failure keeps the current path (the
    // controller and the blocked timer decide whether it still serves).
    const std::size_t events_before = events_.size();
    const Phase before = phase_;
    if (!plan(in)) {
      if (status_ != NavStatus::kActive || phase_ != before) return stop(in.current);
      events_.resize(events_before);
    }
  }
  const ControlCommand c = controller_.step(in.T_map_base, in.T_odom_base, in.current, *in.local_inflated);
  if (c.status == ControlStatus::kArrived && substitute_goal_) {
    // Beside the occupied goal: look again every second.
    if (in.now - last_plan_s_ >= 1.0) last_plan_s_ = -1e9;
    progress_mark_s_ = in.now;
    return stop(in.current);
  }
  if (c.status == ControlStatus::kArrived) {
    finish(in.now, NavStatus::kSucceeded, NavFailure::kNone, "");
    return stop(in.current);
  }
  if (c.status == ControlStatus::kBlocked) {
    if (blocked_since_s_ < 0) blocked_since_s_ = in.now;
    const double blocked_s = in.now - blocked_since_s_;
    if (blocked_s > options_.blocked_recover_s) {
      begin_recovery(in, NavFailure::kBlocked, detail::format("blocked for %.0f s", blocked_s));
      return stop(in.current);
    }
    if (blocked_s > options_.blocked_replan_s && in.now - last_plan_s_ > options_.blocked_replan_s) last_plan_s_ = -1e9;
  } else {
    blocked_since_s_ = -1.0;
  }
  // Progress: the base moved (a detour counts), got closer along the path,
  // or turned closer to the goal's heading at the end. One that turns back
  // and forth in place makes none.
  const Eigen::Vector2d here(in.T_map_base.x_m, in.T_map_base.y_m);
  const double yaw_error = std::abs(std::remainder(goal_.T_map_goal.yaw_rad - in.T_map_base.yaw_rad, 2.0 * M_PI));
  const bool moved = (here - progress_mark_position_).norm() >= options_.progress_min_m;
  const bool closer = c.remaining_m < best_goal_distance_m_ - options_.progress_min_m;
  const bool turned = c.status == ControlStatus::kAligning && yaw_error < best_yaw_error_rad_ - 10.0 * M_PI / 180.0;
  if (moved || closer || turned) {
    progress_mark_s_ = in.now;
    progress_mark_position_ = here;
    best_goal_distance_m_ = std::min(best_goal_distance_m_, c.remaining_m);
    if (turned) best_yaw_error_rad_ = yaw_error;
  } else if (in.now - progress_mark_s_ > options_.progress_window_s) {
    begin_recovery(in, NavFailure::kBlocked, detail::format("no progress for %.0f s", in.now - progress_mark_s_));
    return stop(in.current);
  }
  return c.twist;
}

void Navigator::begin_recovery(const NavInput& in, NavFailure cause, const std::string& why) {
  // Costmap clearing and waiting are what can change a failed plan; turning
  // and backing up serve a blocked base or a lost estimate.
  std::vector<RecoveryKind> chain = options_.recovery.chain;
  if (cause == NavFailure::kNoPath || cause == NavFailure::kGoalOccupied || cause == NavFailure::kPlannerTimeout) {
    std::erase_if(chain, [](RecoveryKind k) { return k == RecoveryKind::kRotate || k == RecoveryKind::kBackUp; });
  } else if (cause == NavFailure::kLocalizationLost) {
    std::erase_if(chain, [](RecoveryKind k) { return k != RecoveryKind::kRotate; });
  }
  if (cause != recovery_cause_) {
    chain_index_ = 0;
    rounds_ = 0;
  }
  const int max_rounds = cause == NavFailure::kNoPath ? 1 : options_.recovery.max_rounds;
  if (chain.empty() || rounds_ >= max_rounds || goal_recoveries_ >= options_.recovery.max_per_goal) {
    finish(in.now, NavStatus::kFailed, cause, why + " (recoveries exhausted)");
    return;
  }
  const RecoveryKind kind = chain[chain_index_ % chain.size()];
  recovery_.emplace(kind, options_.recovery, in.T_odom_base, in.now);
  recovery_cause_ = cause;
  recovery_reason_ = why;
  if (kind == RecoveryKind::kClearCostmaps) clear_request_ = true;
  ++recoveries_;
  ++goal_recoveries_;
  log(in.now, std::string("recovery ") + to_string(kind) + ": " + why);
  if (++chain_index_ >= chain.size()) {
    chain_index_ = 0;
    ++rounds_;
  }
  phase_ = Phase::kRecover;
}

hal::Twist2 Navigator::recover(const NavInput& in) {
  const Recovery::Step s = recovery_->step(in.T_odom_base, in.now, *in.local_inflated);
  if (!s.done) return s.twist;
  log(in.now, std::string(to_string(recovery_->kind())) + ": " + s.detail);
  recovery_.reset();
  phase_ = Phase::kPlan;
  last_plan_s_ = -1e9;
  blocked_since_s_ = -1.0;
  lost_since_s_ = -1.0;
  return stop(in.current);
}

}  // namespace aimbot::stack::navigation
