#include "aimbot/stack/robot/robot_config_yaml.hpp"

#include <cmath>

#include "aimbot/stack/costmap/costmap_yaml.hpp"
#include "aimbot/stack/navigation/navigation_yaml.hpp"

namespace aimbot::stack::robot {
namespace {

constexpr double kDeg = M_PI / 180.0;

void read_localization(const io::CheckedYaml& y, LocalizationOptions& o, bool* has_initial_pose) {
  o.mode = y.choice("mode", o.mode,
                    {{"odometry", LocalizationMode::kOdometry}, {"slam", LocalizationMode::kSlam}, {"amcl", LocalizationMode::kAmcl}});
  o.mapping.use_odometry = y.boolean("use_odometry", o.mapping.use_odometry);
  o.mapping.slam.loop_closure = y.boolean("loop_closure", o.mapping.slam.loop_closure);
  o.mapping.slam.refine_scan_graph = y.boolean("scan_graph", o.mapping.slam.refine_scan_graph);
  o.global_start = y.boolean("global_start", o.global_start);
  o.amcl_feed = y.choice("feed", o.amcl_feed, {{"ekf", AmclFeed::kEkf}, {"odometry", AmclFeed::kOdometry}});
  o.map_refresh_period_s = y.number("map_refresh_period_s", o.map_refresh_period_s, 0.1, 3600.0);
  o.map_refinement = y.boolean("map_refinement", o.map_refinement);
  if (has_initial_pose) *has_initial_pose = y.has("initial_pose");
  if (y.has("initial_pose")) {
    const io::CheckedYaml p = y.child("initial_pose");
    o.initial_pose = {p.number("x_m", -1e5, 1e5), p.number("y_m", -1e5, 1e5), p.number("yaw_deg", 0.0, -360.0, 360.0) * kDeg};
  }
}

void read_scans(const io::CheckedYaml& y, ScanSavingOptions& s) {
  s.mode = y.choice("save", s.mode, {{"off", ScanSaving::kOff}, {"every_frame", ScanSaving::kEveryFrame}, {"requested", ScanSaving::kRequested}});
  s.depth_smoothing.radius_px = y.integer("depth_smoothing_px", s.depth_smoothing.radius_px, 0, 10);
  s.depth_smoothing.range_sigma_k = y.number("depth_smoothing_sigma_k", s.depth_smoothing.range_sigma_k, 1e-5, 0.1);
  s.depth_smoothing.gate_sigmas = y.number("depth_smoothing_gate_sigmas", s.depth_smoothing.gate_sigmas, 0.1, 100.0);
}

}  // namespace

void read_robot_config(const io::CheckedYaml& y, RobotConfig& c, bool* has_initial_pose) {
  read_localization(y.child("localization"), c.localization, has_initial_pose);
  costmap::read_costmap_options(y.child("costmap"), c.costmap);
  navigation::read_navigator_options(y.child("navigation"), c.navigation);
  read_scans(y.child("scans"), c.scans);
  c.control_period_s = y.number("control_period_s", c.control_period_s, 0.005, 1.0);
  c.global_costmap_period_s = y.number("global_costmap_period_s", c.global_costmap_period_s, 0.01, 600.0);
  c.sensor_timeout_s = y.number("sensor_timeout_s", c.sensor_timeout_s, 0.01, 60.0);
  c.navigation_tilt_rad = y.number("navigation_tilt_deg", c.navigation_tilt_rad / kDeg, -90.0, 90.0) * kDeg;
  c.map_padding_m = y.number("map_padding_m", c.map_padding_m, 0.0, 100.0);
  c.lost_turn_rate_radps = y.number("lost_turn_rate_deg_s", c.lost_turn_rate_radps / kDeg, 0.0, 90.0) * kDeg;
  c.look_ahead_m = y.number("look_ahead_m", c.look_ahead_m, 0.0, 20.0);
  c.look_ahead_max_pan_rad = y.number("look_ahead_max_pan_deg", c.look_ahead_max_pan_rad / kDeg, 0.0, 180.0) * kDeg;
}

}  // namespace aimbot::stack::robot
