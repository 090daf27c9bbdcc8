#include "aimbot/stack/exploration/exploration_yaml.hpp"

namespace aimbot::stack::exploration {

void read_exploration_options(const io::CheckedYaml& y, ExplorationOptions& o) {
  o.min_frontier_length_m = y.number("min_frontier_length_m", o.min_frontier_length_m, 0.0, 100.0);
  o.min_unknown_width_m = y.number("min_unknown_width_m", o.min_unknown_width_m, 0.0, 10.0);
  o.gain_per_m = y.number("gain_per_m", o.gain_per_m, 0.0, 100.0);
  o.gain_cap_m = y.number("gain_cap_m", o.gain_cap_m, 0.0, 1000.0);
  o.approach_m = y.number("approach_m", o.approach_m, 0.0, 5.0);
  o.retarget_period_s = y.number("retarget_period_s", o.retarget_period_s, 0.1, 600.0);
  o.switch_margin_m = y.number("switch_margin_m", o.switch_margin_m, 0.0, 1000.0);
  o.track_radius_m = y.number("track_radius_m", o.track_radius_m, 0.0, 100.0);
  o.reaim_m = y.number("reaim_m", o.reaim_m, 0.0, 100.0);
  o.blacklist_radius_m = y.number("blacklist_radius_m", o.blacklist_radius_m, 0.0, 100.0);
  o.goal_timeout_s = y.number("goal_timeout_s", o.goal_timeout_s, 1.0, 86400.0);
  o.time_budget_s = y.number("time_budget_s", o.time_budget_s, 1.0, 864000.0);
}

}  // namespace aimbot::stack::exploration
