#include "aimbot/stack/planning/scan_plan_yaml.hpp"

#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::planning {
namespace {

using io::CheckedYaml;
constexpr double kDeg = M_PI / 180.0;

void read_camera(const CheckedYaml& y, CameraModel& c) {
  c.hfov_rad = y.number("hfov_deg", c.hfov_rad / kDeg, 1.0, 170.0) * kDeg;
  c.vfov_rad = y.number("vfov_deg", c.vfov_rad / kDeg, 1.0, 170.0) * kDeg;
  c.min_depth_m = y.number("min_depth_m", c.min_depth_m, 0.0, 20.0);
  c.max_depth_m = y.number("max_depth_m", c.max_depth_m, 0.1, 50.0);
  if (c.min_depth_m >= c.max_depth_m) throw input_error(y.file(), y.where("min_depth_m"), "must be below max_depth_m");
  c.height_m = y.number("height_m", c.height_m, 0.0, 10.0);
  c.wall_height_m = y.number("wall_height_m", c.wall_height_m, 0.0, 20.0);
  if (y.has("tilt_sweep")) {
    const CheckedYaml t = y.child("tilt_sweep");
    const double lo = t.number("min_deg", -30.0, -90.0, 90.0), hi = t.number("max_deg", 30.0, -90.0, 90.0);
    const int n = t.integer("count", 3, 1, 15);
    if (lo > hi) throw input_error(y.file(), t.where("min_deg"), "must not exceed max_deg");
    c.tilts_rad.clear();
    for (int i = 0; i < n; ++i) c.tilts_rad.push_back((n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1)) * kDeg);
  }
}

}  // namespace

void read_plan_config(const CheckedYaml& y, ScanPlanConfig& c) {
  if (y.has("filter")) {
    const CheckedYaml f = y.child("filter");
    c.filter.median_filter_m = f.number("median_filter_m", c.filter.median_filter_m, 0.0, 10.0);
    c.filter.occupied_threshold = f.integer("occupied_threshold", c.filter.occupied_threshold, 1, 100);
    c.filter.keep_seen_obstacles = f.boolean("keep_seen_obstacles", c.filter.keep_seen_obstacles);
    if (f.has("crop")) {
      const CheckedYaml k = f.child("crop");
      c.filter.crop = true;
      c.filter.crop_x_m = k.number("x_m", -1e5, 1e5);
      c.filter.crop_y_m = k.number("y_m", -1e5, 1e5);
      c.filter.crop_width_m = k.number("width_m", 0.0, 0.0, 1e5);
      c.filter.crop_height_m = k.number("height_m", 0.0, 0.0, 1e5);
    }
  }
  if (y.has("goals")) {
    const CheckedYaml g = y.child("goals");
    const std::string method = g.string("method", c.goal_method == GoalMethod::kBand ? "band" : "coverage");
    if (method != "band" && method != "coverage") throw input_error(y.file(), g.where("method"), "must be 'band' or 'coverage'");
    c.goal_method = method == "band" ? GoalMethod::kBand : GoalMethod::kCoverage;
    c.band.min_wall_distance_m = g.number("min_wall_distance_m", c.band.min_wall_distance_m, 0.0, 100.0);
    c.band.max_wall_distance_m = g.number("max_wall_distance_m", c.band.max_wall_distance_m, 0.0, 100.0);
    if (c.band.min_wall_distance_m > c.band.max_wall_distance_m)
      throw input_error(y.file(), g.where("min_wall_distance_m"), "must not exceed max_wall_distance_m");
    c.band.block_width_m = g.number("block_width_m", c.band.block_width_m, 0.01, 100.0);
    c.band.block_height_m = g.number("block_height_m", c.band.block_height_m, 0.01, 100.0);
    c.band.min_goal_spacing_m = g.number("min_goal_spacing_m", c.band.min_goal_spacing_m, 0.0, 100.0);
    c.coverage.candidate_spacing_m = g.number("candidate_spacing_m", c.coverage.candidate_spacing_m, 0.05, 10.0);
    c.coverage.target_coverage = g.number("target_coverage", c.coverage.target_coverage, 0.0, 1.0);
    c.coverage.max_incidence_deg = g.number("max_incidence_deg", c.coverage.max_incidence_deg, 1.0, 180.0);
  }
  if (y.has("angles")) {
    const CheckedYaml a = y.child("angles");
    c.angles.search_radius_m = a.number("search_radius_m", c.angles.search_radius_m, 0.05, 50.0);
    c.angles.suppression_radius_m = a.number("suppression_radius_m", c.angles.suppression_radius_m, 0.01, 50.0);
    c.angles.complete_coverage = a.boolean("complete_coverage", c.angles.complete_coverage);
    c.angles.overlap_deg = a.number("overlap_deg", c.angles.overlap_deg, 0.0, 50.0);
  }
  if (y.has("camera")) read_camera(y.child("camera"), c.camera);
  if (y.has("robot")) {
    const CheckedYaml r = y.child("robot");
    c.robot_radius_m = r.number("radius_m", c.robot_radius_m, 0.0, 5.0);
    c.inflation_margin_m = r.number("inflation_margin_m", c.inflation_margin_m, 0.0, 5.0);
  }
  if (y.has("start")) {
    const CheckedYaml s = y.child("start");
    c.start_m = Eigen::Vector2d(s.number("x_m", -1e5, 1e5), s.number("y_m", -1e5, 1e5));
  }
  c.coverage_resolution_m = y.number("coverage_resolution_m", c.coverage_resolution_m, 0.01, 1.0);
}

ScanPlanConfig default_plan_config(const hal::RobotDescription& robot) {
  ScanPlanConfig c;
  c.camera = camera_from_robot(robot, c.camera);
  c.robot_radius_m = robot.body_radius_m;
  return c;
}

}  // namespace aimbot::stack::planning
