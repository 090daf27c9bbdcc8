#include "plan_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "scenario.hpp"

namespace aimbot::tools {
namespace {

namespace pl = stack::planning;
constexpr double kDeg = M_PI / 180.0;

void read_camera(const CheckedYaml& y, pl::CameraModel& c) {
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

void read_plan_config(const CheckedYaml& y, pl::ScanPlanConfig& c) {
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
    const std::string method = g.string("method", c.goal_method == pl::GoalMethod::kBand ? "band" : "coverage");
    if (method != "band" && method != "coverage") throw input_error(y.file(), g.where("method"), "must be 'band' or 'coverage'");
    c.goal_method = method == "band" ? pl::GoalMethod::kBand : pl::GoalMethod::kCoverage;
    c.band.min_wall_distance_m = g.number("min_wall_distance_m", c.band.min_wall_distance_m, 0.0, 100.0);
    c.band.max_wall_distance_m = g.number("max_wall_distance_m", c.band.max_wall_distance_m, 0.0, 100.0);
    if (c.band.min_wall_distance_m > c.band.max_wall_distance_m)
      throw input_error(y.file(), g.where("min_wall_distance_m"), "must not exceed max_wall_distance_m");
    c.band.block_width_m = g.number("block_width_m", c.band.block_width_m, 0.01, 100.0);
    c.band.block_height_m = g.number("block_height_m", c.band.block_height_m, 0.01, 100.0);
    c.band.min_goal_spacing_m = g.number("min_goal_spacing_m", c.band.min_goal_spacing_m, 0.0, 100.0);
    c.coverage.candidate_spacing_m = g.number("candidate_spacing_m", c.coverage.candidate_spacing_m, 0.05, 10.0);
    c.coverage.target_coverage = g.number("target_coverage", c.coverage.target_coverage, 0.0, 1.0);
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

pl::ScanPlanConfig default_plan_config(const std::string& urdf_path) {
  pl::ScanPlanConfig c;
  const hal::RobotDescription robot = hal::load_robot_description(urdf_path);
  c.camera = pl::camera_from_robot(robot, c.camera);
  c.robot_radius_m = robot.body_radius_m;
  return c;
}

std::string plan_json(const pl::ScanPlan& p, const std::string& map_path) {
  nlohmann::ordered_json j;
  j["map"] = map_path;
  j["status"] = pl::to_string(p.status);
  j["message"] = p.message;
  j["failures"] = nlohmann::ordered_json::array();
  if (p.status != pl::PlanStatus::kOk) j["failures"].push_back(pl::to_string(p.status));
  if (p.unreachable_islands > 0) j["failures"].push_back("unreachable_island");
  j["unreachable_islands"] = p.unreachable_islands;
  j["unreachable_goals"] = p.unreachable_goals;
  j["tour_length_m"] = p.tour_length_m;
  j["exact_optimum_m"] = p.exact_optimum_m >= 0 ? nlohmann::ordered_json(p.exact_optimum_m) : nlohmann::ordered_json();
  nlohmann::ordered_json ord = nlohmann::ordered_json::object();
  for (const auto& o : p.orderings) ord[o.name] = o.length_m;
  j["ordering_lengths_m"] = ord;
  j["range_window_m"] = {p.range_window.min_m, p.range_window.max_m};
  j["walls"] = {{"total_cells", p.total_walls}, {"coverable_cells", p.coverable_walls}, {"covered_cells", p.covered_walls},
                {"predicted_coverage_2d", p.predicted_coverage_2d}};
  j["timing_s"] = {{"goal_generation", p.goal_generation_s}, {"distances", p.distances_s}, {"tour", p.tour_s}, {"angles", p.angles_s}};
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const auto& g : p.goals) {
    nlohmann::ordered_json shots = nlohmann::ordered_json::array();
    for (const auto& s : g.shots)
      shots.push_back({{"base_yaw_deg", s.base_yaw_rad / kDeg}, {"pan_deg", s.pan_rad / kDeg}, {"tilt_deg", s.tilt_rad / kDeg},
                       {"heading_deg", s.heading_rad / kDeg}, {"knw", s.knw}});
    goals.push_back({{"x_m", g.position_m.x()}, {"y_m", g.position_m.y()}, {"base_yaw_deg", g.base_yaw_rad / kDeg}, {"shots", shots}});
  }
  j["goals"] = goals;
  return j.dump(2) + "\n";
}

std::string render_plan_png(const hal::OccupancyGrid& grid, const pl::ScanPlan& plan, const std::optional<Eigen::Vector2d>& start_m) {
  if (grid.width <= 0 || grid.height <= 0) return {};
  // Scale small or fine maps to a readable size (about 1200 px on the long side).
  const double scale = std::clamp(1200.0 / std::max(grid.width, grid.height), 0.25, 8.0);
  cv::Mat base(grid.height, grid.width, CV_8UC3);
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      const int v = grid.at(c, r);
      const std::uint8_t g = v < 0 ? 200 : v >= 50 ? 30 : 255;
      base.at<cv::Vec3b>(grid.height - 1 - r, c) = {g, g, g};
    }
  cv::Mat img;
  cv::resize(base, img, cv::Size(), scale, scale, scale >= 1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  auto px = [&](const Eigen::Vector2d& p) {
    const double c = (p.x() - grid.origin.x_m) / grid.resolution_m, r = (p.y() - grid.origin.y_m) / grid.resolution_m;
    return cv::Point(static_cast<int>(std::lround(c * scale)), static_cast<int>(std::lround((grid.height - r) * scale)));
  };
  const int thick = std::max(1, static_cast<int>(scale * grid.resolution_m / 0.05));
  for (const auto& path : plan.tour_paths)
    for (std::size_t i = 1; i < path.size(); ++i) cv::line(img, px(path[i - 1]), px(path[i]), {220, 90, 30}, thick, cv::LINE_AA);
  const double ray_m = 0.8;
  for (const auto& g : plan.goals)
    for (const auto& s : g.shots) {
      const Eigen::Vector2d tip = g.position_m + ray_m * Eigen::Vector2d(std::cos(s.heading_rad), std::sin(s.heading_rad));
      cv::line(img, px(g.position_m), px(tip), s.knw ? cv::Scalar(40, 160, 40) : cv::Scalar(40, 200, 200), thick, cv::LINE_AA);
    }
  const int radius = std::max(3, static_cast<int>(0.15 / grid.resolution_m * scale));
  for (std::size_t i = 0; i < plan.goals.size(); ++i) {
    const cv::Point p = px(plan.goals[i].position_m);
    cv::circle(img, p, radius, {30, 30, 220}, cv::FILLED, cv::LINE_AA);
    cv::putText(img, std::to_string(i + 1), p + cv::Point(radius, -radius), cv::FONT_HERSHEY_SIMPLEX, 0.4, {30, 30, 160}, 1, cv::LINE_AA);
  }
  if (start_m) cv::drawMarker(img, px(*start_m), {200, 40, 200}, cv::MARKER_CROSS, 4 * radius, 2);
  std::vector<std::uint8_t> png;
  cv::imencode(".png", img, png);
  return std::string(png.begin(), png.end());
}

int plan_command(const PlanCommandOptions& o) {
  pl::ScanPlanConfig cfg = default_plan_config(default_robot_path());
  if (!o.config_path.empty()) {
    const CheckedYaml y = CheckedYaml::load_file(o.config_path);
    read_plan_config(y, cfg);
    y.reject_unknown_keys();
  }
  if (o.start_m) cfg.start_m = o.start_m;
  const hal::OccupancyGrid grid = io::read_map(o.map_path);
  const pl::ScanPlan plan = pl::plan_scan(grid, cfg);
  std::filesystem::create_directories(o.out_dir);
  io::write_file_atomic(o.out_dir + "/plan.json", plan_json(plan, o.map_path));
  if (plan.status != pl::PlanStatus::kOk) throw input_error(o.map_path, "planning", std::string(pl::to_string(plan.status)) + ": " + plan.message);
  io::write_file_atomic(o.out_dir + "/plan.png", render_plan_png(grid, plan, cfg.start_m));
  std::printf("plan: %zu goals, tour %.2f m, predicted 2D wall coverage %.3f\n", plan.goals.size(), plan.tour_length_m,
              plan.predicted_coverage_2d);
  for (const auto& ord : plan.orderings) std::printf("  %-18s %.2f m\n", ord.name.c_str(), ord.length_m);
  if (plan.exact_optimum_m >= 0) std::printf("  %-18s %.2f m\n", "exact_optimum", plan.exact_optimum_m);
  if (!plan.message.empty()) std::printf("warning: %s\n", plan.message.c_str());
  std::printf("wrote %s/plan.json and %s/plan.png\n", o.out_dir.c_str(), o.out_dir.c_str());
  return 0;
}

}  // namespace aimbot::tools
