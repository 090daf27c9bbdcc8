#include "aimbot/stack/navigation/navigation_yaml.hpp"

#include <cmath>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/global_planner/global_planner_yaml.hpp"

namespace aimbot::stack::navigation {
namespace {

constexpr double kDeg = M_PI / 180.0;

void read_controller(const io::CheckedYaml& y, ControllerOptions& c) {
  c.max_linear_mps = y.number("max_linear_mps", c.max_linear_mps, 0.01, 5.0);
  c.max_angular_radps = y.number("max_angular_dps", c.max_angular_radps / kDeg, 1.0, 600.0) * kDeg;
  c.max_linear_accel_mps2 = y.number("max_linear_accel_mps2", c.max_linear_accel_mps2, 0.01, 20.0);
  c.max_angular_accel_radps2 = y.number("max_angular_accel_dps2", c.max_angular_accel_radps2 / kDeg, 1.0, 3000.0) * kDeg;
  c.brake_decel_mps2 = y.number("brake_decel_mps2", c.brake_decel_mps2, 0.01, 20.0);
  c.horizon_s = y.number("horizon_s", c.horizon_s, 0.1, 10.0);
  c.rollout_step_s = y.number("rollout_step_s", c.rollout_step_s, 0.01, 1.0);
  c.linear_samples = y.integer("linear_samples", c.linear_samples, 2, 50);
  c.angular_samples = y.integer("angular_samples", c.angular_samples, 3, 100);
  c.lookahead_m = y.number("lookahead_m", c.lookahead_m, 0.05, 5.0);
  c.rotate_in_place_rad = y.number("rotate_in_place_deg", c.rotate_in_place_rad / kDeg, 5.0, 180.0) * kDeg;
  c.slow_cost = y.number("slow_cost", c.slow_cost, 1.0, 1e4);
  c.min_turn_radius_m = y.number("min_turn_radius_m", c.min_turn_radius_m, 0.0, 10.0);
  c.approach_gain_per_s = y.number("approach_gain_per_s", c.approach_gain_per_s, 0.01, 100.0);
  c.xy_tolerance_m = y.number("xy_tolerance_m", c.xy_tolerance_m, 0.005, 5.0);
  c.yaw_tolerance_rad = y.number("yaw_tolerance_deg", c.yaw_tolerance_rad / kDeg, 0.1, 180.0) * kDeg;
  c.w_progress = y.number("w_progress", c.w_progress, 0.0, 1e3);
  c.w_path_distance = y.number("w_path_distance", c.w_path_distance, 0.0, 1e3);
  c.w_heading = y.number("w_heading", c.w_heading, 0.0, 1e3);
  c.w_obstacle = y.number("w_obstacle", c.w_obstacle, 0.0, 1e3);
}

void read_recovery(const io::CheckedYaml& y, RecoveryOptions& r) {
  if (y.has("chain")) {
    r.chain.clear();
    for (const std::string& name : y.strings("chain")) {
      RecoveryKind k;
      if (!parse_recovery_kind(name, &k))
        throw input_error(y.file(), y.where("chain"), "unknown recovery '" + name + "' (clear_costmaps, rotate, wait, back_up)");
      r.chain.push_back(k);
    }
  }
  r.max_rounds = y.integer("max_rounds", r.max_rounds, 0, 100);
  r.max_per_goal = y.integer("max_per_goal", r.max_per_goal, 0, 1000);
  r.rotate_rad = y.number("rotate_deg", r.rotate_rad / kDeg, 1.0, 1080.0) * kDeg;
  r.rotate_speed_radps = y.number("rotate_speed_dps", r.rotate_speed_radps / kDeg, 1.0, 600.0) * kDeg;
  r.wait_s = y.number("wait_s", r.wait_s, 0.0, 600.0);
  r.backup_m = y.number("backup_m", r.backup_m, 0.0, 5.0);
  r.backup_speed_mps = y.number("backup_speed_mps", r.backup_speed_mps, 0.01, 2.0);
  r.timeout_s = y.number("timeout_s", r.timeout_s, 0.1, 600.0);
}

void read_teleop(const io::CheckedYaml& y, TeleopOptions& o) {
  o.timeout_s = y.number("timeout_s", o.timeout_s, 0.05, 10.0);
  o.max_linear_mps = y.number("max_linear_mps", o.max_linear_mps, 0.0, 5.0);
  o.max_angular_radps = y.number("max_angular_radps", o.max_angular_radps, 0.0, 10.0);
  o.max_linear_decel_mps2 = y.number("max_linear_decel_mps2", o.max_linear_decel_mps2, 0.05, 20.0);
  o.lookahead_s = y.number("lookahead_s", o.lookahead_s, 0.0, 10.0);
}

}  // namespace

void read_navigator_options(const io::CheckedYaml& y, NavigatorOptions& o) {
  o.replan_period_s = y.number("replan_period_s", o.replan_period_s, 0.05, 600.0);
  o.path_check_period_s = y.number("path_check_period_s", o.path_check_period_s, 0.01, 600.0);
  o.blocked_replan_s = y.number("blocked_replan_s", o.blocked_replan_s, 0.0, 600.0);
  o.blocked_recover_s = y.number("blocked_recover_s", o.blocked_recover_s, 0.0, 600.0);
  o.progress_window_s = y.number("progress_window_s", o.progress_window_s, 0.5, 3600.0);
  o.progress_min_m = y.number("progress_min_m", o.progress_min_m, 0.0, 10.0);
  o.map_grace_s = y.number("map_grace_s", o.map_grace_s, 0.0, 600.0);
  o.localization_grace_s = y.number("localization_grace_s", o.localization_grace_s, 0.0, 600.0);
  o.sensor_grace_s = y.number("sensor_grace_s", o.sensor_grace_s, 0.0, 600.0);
  o.goal_search_radius_m = y.number("goal_search_radius_m", o.goal_search_radius_m, 0.0, 10.0);
  o.goal_occupied_wait_s = y.number("goal_occupied_wait_s", o.goal_occupied_wait_s, 0.0, 3600.0);
  o.start_search_radius_m = y.number("start_search_radius_m", o.start_search_radius_m, 0.0, 5.0);
  read_controller(y.child("controller"), o.controller);
  global_planner::read_global_planner_options(y.child("planner"), o.planner);
  read_recovery(y.child("recovery"), o.recovery);
  read_teleop(y.child("teleop"), o.teleop);
}

}  // namespace aimbot::stack::navigation
