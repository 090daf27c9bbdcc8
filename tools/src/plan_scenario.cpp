#include "plan_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/eval/plan_coverage.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/planning/scan_plan_yaml.hpp"
#include "plan_command.hpp"

namespace aimbot::tools {
namespace {

namespace pl = stack::planning;

struct Eye {
  Eigen::Isometry3d T_world_camera;
  Eigen::Vector3f origin;
};

}  // namespace

bool any_visible(const sim::Raycaster& rc, const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& origins) {
  for (std::size_t k = 0; k < origins.size(); k += 8) {
    const int n = static_cast<int>(std::min<std::size_t>(8, origins.size() - k));
    Eigen::Vector3f o[8], d[8];
    float len[8];
    for (int i = 0; i < n; ++i) {
      o[i] = origins[k + static_cast<std::size_t>(i)];
      const Eigen::Vector3f v = p - o[i];
      len[i] = v.norm();
      d[i] = v / std::max(len[i], 1e-6f);
    }
    sim::RayHit hits[8];
    rc.cast8(o, d, n, 0.0f, 50.0f, false, hits);
    for (int i = 0; i < n; ++i)
      if (!(hits[i].distance_m < len[i] - kOcclusionTolerance_m)) return true;
  }
  return false;
}

namespace {

}  // namespace

void read_plan_spec(const io::CheckedYaml& y, const hal::RobotDescription& robot, PlanScenarioSpec& spec) {
  spec.enabled = y.boolean("enabled", true);
  spec.surface_spacing_m = y.number("surface_spacing_m", spec.surface_spacing_m, 0.01, 1.0);
  spec.config = pl::default_plan_config(robot);
  if (y.has("config")) pl::read_plan_config(y.child("config"), spec.config);
}

void run_plan_in_scenario(const PlanScenarioSpec& spec, const hal::OccupancyGrid& map, const Eigen::Isometry3d& T_world_map,
                          bool map_from_slam, const hal::Pose2& start_world, const hal::OccupancyGrid& truth_grid,
                          const sim::Scene& scene, const sim::CameraConfig& camera, const hal::RobotDescription& robot,
                          const std::string& out_dir, eval::MetricsReport& report) {
  pl::ScanPlanConfig cfg = spec.config;
  const Eigen::Vector3d start_map = T_world_map.inverse() * Eigen::Vector3d(start_world.x_m, start_world.y_m, 0.0);
  if (!cfg.start_m) cfg.start_m = start_map.head<2>();
  const pl::ScanPlan plan = pl::plan_scan(map, cfg);
  io::write_file_atomic(out_dir + "/plan.json", plan_json(plan, map_from_slam ? "slam_map.yaml" : "groundtruth_map.yaml"));
  if (plan.status == pl::PlanStatus::kOk) io::write_file_atomic(out_dir + "/plan.png", render_plan_png(map, plan, cfg.start_m));
  report.set("plan_status", static_cast<double>(plan.status));
  report.set("plan_map_from_slam", map_from_slam ? 1.0 : 0.0);
  report.set("plan_goals", static_cast<double>(plan.goals.size()));
  report.set("plan_shots", [&] { double n = 0; for (const auto& g : plan.goals) n += static_cast<double>(g.shots.size()); return n; }());
  report.set("plan_tour_m", plan.tour_length_m);
  report.set("plan_coverage_2d", plan.predicted_coverage_2d);
  report.set("plan_wall_s", plan.goal_generation_s + plan.distances_s + plan.tour_s + plan.angles_s);

  // Shots in the world.
  const sim::Raycaster& rc = scene.raycaster();
  std::vector<Eye> shots;
  int blocked = 0;
  for (const auto& g : plan.goals) {
    const Eigen::Vector3d pw = T_world_map * Eigen::Vector3d(g.position_m.x(), g.position_m.y(), 0.0);
    const double yaw_map = std::atan2(T_world_map.linear()(1, 0), T_world_map.linear()(0, 0));
    // The body cylinder (radius, height from the URDF) against the world:
    // vertical rays at the centre and 8 points of the rim.
    bool hit = false;
    for (int k = 0; k <= 8 && !hit; ++k) {
      const double a = k * M_PI / 4.0, r = k ? robot.body_radius_m : 0.0;
      Eigen::Vector3f o(static_cast<float>(pw.x() + r * std::cos(a)), static_cast<float>(pw.y() + r * std::sin(a)), 0.05f);
      Eigen::Vector3f up(0, 0, 1);
      sim::RayHit h;
      rc.cast(&o, &up, 1, 0.0f, static_cast<float>(robot.body_height_m), false, &h);
      hit = std::isfinite(h.distance_m);
    }
    blocked += hit;
    for (const auto& s : g.shots) {
      Eigen::Isometry3d T_world_foot = Eigen::Isometry3d::Identity();
      T_world_foot.translation() = pw;
      T_world_foot.linear() = Eigen::AngleAxisd(yaw_map + s.base_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Isometry3d T = T_world_foot * Eigen::Translation3d(0, 0, robot.base_link_height_m) * robot.T_base_camera(s.pan_rad, s.tilt_rad);
      shots.push_back({T, T.translation().cast<float>()});
    }
  }
  report.set("plan_goals_blocked", blocked);

  // Scored by the judge's own reachability and the true world's rays.
  std::vector<eval::SurfaceSample> samples;
  for (const auto& sp : sim::sample_surface(scene, spec.surface_spacing_m, 7)) samples.push_back({sp.position_m, sp.normal});
  eval::CoverageCamera cam;
  cam.hfov_rad = camera.hfov_deg * M_PI / 180.0;
  cam.vfov_rad = camera.vfov_deg * M_PI / 180.0;
  cam.range_min_m = camera.range_min_m;
  cam.range_max_m = camera.range_max_m;
  cam.height_m = cfg.camera.height_m;
  cam.wall_height_m = cfg.camera.wall_height_m;
  cam.tilts_rad = cfg.camera.tilts_rad;
  std::vector<Eigen::Isometry3d> T_shots;
  for (const Eye& e : shots) T_shots.push_back(e.T_world_camera);
  const eval::PlanCoverage c = eval::plan_coverage(
      samples, truth_grid, Eigen::Vector2d(start_world.x_m, start_world.y_m), cfg.robot_radius_m, cam, T_shots,
      [&](const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& origins) { return any_visible(rc, p, origins); });
  report.set("plan_wall_points", c.wall_points);
  report.set("plan_scannable_points", c.scannable_points);
  report.set("plan_coverage", c.coverage);
  report.set("plan_coverage_all", c.coverage_all);
}

}  // namespace aimbot::tools
