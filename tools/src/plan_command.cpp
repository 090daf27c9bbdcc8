#include "plan_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/io/png.hpp"
#include "aimbot/stack/planning/scan_plan_yaml.hpp"
#include "scenario.hpp"

namespace aimbot::tools {
namespace {
namespace pl = stack::planning;
constexpr double kDeg = M_PI / 180.0;
}  // namespace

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
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string render_plan_png(const hal::OccupancyGrid& grid, const pl::ScanPlan& plan, const std::optional<Eigen::Vector2d>& start_m) {
  if (grid.width <= 0 || grid.height <= 0) return {};
  // Only the known part of the map and 0.5 m around it (a SLAM map's
  // margin of unknown cells would leave the plan a speck).
  int c0 = grid.width, c1 = -1, r0 = grid.height, r1 = -1;
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c)
      if (grid.at(c, r) >= 0) c0 = std::min(c0, c), c1 = std::max(c1, c), r0 = std::min(r0, r), r1 = std::max(r1, r);
  if (c1 < 0) c0 = 0, c1 = grid.width - 1, r0 = 0, r1 = grid.height - 1;
  const int margin = static_cast<int>(std::lround(0.5 / grid.resolution_m));
  c0 = std::max(0, c0 - margin), r0 = std::max(0, r0 - margin);
  c1 = std::min(grid.width - 1, c1 + margin), r1 = std::min(grid.height - 1, r1 + margin);
  const int w = c1 - c0 + 1, h = r1 - r0 + 1;
  // Scale small or fine maps to a readable size (about 1200 px on the long side).
  const double scale = std::clamp(1200.0 / std::max(w, h), 0.25, 8.0);
  cv::Mat base(h, w, CV_8UC3);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const int v = grid.at(c, r);
      const std::uint8_t g = v < 0 ? 200 : v >= 50 ? 30 : 255;
      base.at<cv::Vec3b>(r1 - r, c - c0) = {g, g, g};
    }
  cv::Mat img;
  cv::resize(base, img, cv::Size(), scale, scale, scale >= 1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  auto px = [&](const Eigen::Vector2d& p) {
    const double c = (p.x() - grid.origin.x_m) / grid.resolution_m - c0, r = (p.y() - grid.origin.y_m) / grid.resolution_m - r0;
    return cv::Point(static_cast<int>(std::lround(c * scale)), static_cast<int>(std::lround((h - r) * scale)));
  };
  // Walls the shots will miss: left uncovered orange, seen from nowhere
  // the robot can stand magenta.
  const int dot = std::max(2, static_cast<int>(0.04 / grid.resolution_m * scale));
  for (const auto& p : plan.uncovered_walls_m) cv::circle(img, px(p), dot, {0, 140, 255}, cv::FILLED);
  for (const auto& p : plan.uncoverable_walls_m) cv::circle(img, px(p), dot, {200, 0, 200}, cv::FILLED);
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
  return io::encode_png(io::PngPixels{img.cols, img.rows, img.channels(), 8, img.channels() >= 3, img.data, img.step});
}

int plan_command(const PlanCommandOptions& o) {
  io::make_output_dir(o.out_dir);
  pl::ScanPlanConfig cfg = pl::default_plan_config(hal::load_robot_description(default_robot_path()));
  if (!o.config_path.empty()) {
    const io::CheckedYaml y = io::CheckedYaml::load_file(o.config_path);
    pl::read_plan_config(y, cfg);
    y.reject_unknown_keys();
  }
  if (o.start_m) cfg.start_m = o.start_m;
  const hal::OccupancyGrid grid = io::read_map(o.map_path);
  const pl::ScanPlan plan = pl::plan_scan(grid, cfg);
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
