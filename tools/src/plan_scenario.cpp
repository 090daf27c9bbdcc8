#include "plan_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/stack/planning/coverage_grid.hpp"
#include "checked_yaml.hpp"
#include "plan_command.hpp"

namespace aimbot::tools {
namespace {

namespace pl = stack::planning;

struct Eye {
  Eigen::Isometry3d T_world_camera;
  Eigen::Vector3f origin;
};

// Batched occlusion test: is the surface point visible from each origin?
// A hit no nearer than the point (minus a tolerance) counts as visible.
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
      if (!(hits[i].distance_m < len[i] - 0.02f)) return true;
  }
  return false;
}

}  // namespace

void read_plan_spec(const CheckedYaml& y, const std::string& robot_path, PlanScenarioSpec& spec) {
  spec.enabled = y.boolean("enabled", true);
  spec.surface_spacing_m = y.number("surface_spacing_m", spec.surface_spacing_m, 0.01, 1.0);
  spec.config = default_plan_config(robot_path);
  if (y.has("config")) read_plan_config(y.child("config"), spec.config);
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
  report.set("plan_time_s", plan.goal_generation_s + plan.distances_s + plan.tour_s + plan.angles_s);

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

  // Reference viewpoints for "scannable": reachable cells of the true grid.
  pl::MapFilterConfig filter;
  filter.median_filter_m = 0.0;
  const pl::PreparedMap truth = pl::prepare_map(truth_grid, filter);
  const pl::CoverageGrid tg = pl::make_coverage_grid(truth, 0.5, cfg.robot_radius_m,
                                                     Eigen::Vector2d(start_world.x_m, start_world.y_m));
  std::vector<Eigen::Vector3f> ref;
  for (std::size_t i = 0; i < tg.reachable.size(); ++i)
    if (tg.reachable[i]) {
      const Eigen::Vector2d c = tg.center(i);
      ref.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(cfg.camera.height_m));
    }
  const auto points = sim::sample_surface(scene, spec.surface_spacing_m, 7);
  const double th = std::tan(0.5 * camera.hfov_deg * M_PI / 180.0), tv = std::tan(0.5 * camera.vfov_deg * M_PI / 180.0);
  const double half_v = 0.5 * camera.vfov_deg * M_PI / 180.0;
  int walls = 0, scannable = 0, covered = 0;
  std::vector<Eigen::Vector3f> origins;
  for (const auto& sp : points) {
    if (std::abs(sp.normal.z()) >= 0.3f || sp.position_m.z() < 0.0f || sp.position_m.z() > cfg.camera.wall_height_m) continue;
    {
      // Faces looking out of the building (into the grid's unknown outside) are not walls to scan.
      const Eigen::Vector2f q = sp.position_m.head<2>() + 0.1f * sp.normal.head<2>().normalized();
      const int c = static_cast<int>(std::floor((q.x() - truth_grid.origin.x_m) / truth_grid.resolution_m));
      const int r = static_cast<int>(std::floor((q.y() - truth_grid.origin.y_m) / truth_grid.resolution_m));
      if (c < 0 || r < 0 || c >= truth_grid.width || r >= truth_grid.height || truth_grid.at(c, r) < 0) continue;
    }
    ++walls;
    const Eigen::Vector3f p = sp.position_m + 0.005f * sp.normal;  // just off the surface
    origins.clear();
    for (const auto& o : ref) {
      const Eigen::Vector3f v = p - o;
      const double rho = v.norm(), e = std::atan2(v.z(), v.head<2>().norm());
      if (v.head<2>().dot(sp.normal.head<2>()) > 0) continue;  // looking at the back of the surface
      bool ok = false;
      for (double t : cfg.camera.tilts_rad) {
        const double off = e + t;  // angle between the ray and the axis tilted by t (positive down)
        const double depth = rho * std::cos(off);
        ok = ok || (std::abs(off) <= half_v && depth >= camera.range_min_m && depth <= camera.range_max_m);
      }
      if (ok) origins.push_back(o);
    }
    if (!any_visible(rc, p, origins)) continue;
    ++scannable;
    origins.clear();
    for (const auto& s : shots) {
      const Eigen::Vector3d q = s.T_world_camera.inverse() * p.cast<double>();
      if (q.z() < camera.range_min_m || q.z() > camera.range_max_m) continue;
      if (std::abs(q.x()) > th * q.z() || std::abs(q.y()) > tv * q.z()) continue;
      origins.push_back(s.origin);
    }
    if (any_visible(rc, p, origins)) ++covered;
  }
  report.set("plan_wall_points", walls);
  report.set("plan_scannable_points", scannable);
  report.set("plan_coverage", scannable ? static_cast<double>(covered) / scannable : 0.0);
  report.set("plan_coverage_all", walls ? static_cast<double>(covered) / walls : 0.0);
}

std::vector<ScanStop> stops_from_plan(const stack::planning::ScanPlan& plan, bool from_start) {
  std::vector<ScanStop> stops;
  for (std::size_t g = 0; g < plan.goals.size(); ++g) {
    // The leg that arrives at goal g: tour_paths[g] from the start, else [g - 1].
    const std::size_t leg = from_start ? g : g - 1;
    if ((from_start || g > 0) && leg < plan.tour_paths.size()) {
      const auto& path = plan.tour_paths[leg];
      double since_m = 0.0;
      for (std::size_t k = 1; k + 1 < path.size(); ++k) {
        since_m += (path[k] - path[k - 1]).norm();
        if (since_m < 0.5) continue;
        since_m = 0.0;
        ScanStop via;
        via.position_m = path[k];
        via.reach_m = 0.25;
        stops.push_back(via);
      }
    }
    for (const auto& shot : plan.goals[g].shots) {
      ScanStop s;
      s.position_m = plan.goals[g].position_m;
      s.yaw_rad = shot.base_yaw_rad;
      s.shots_deg = {{shot.pan_rad * 180.0 / M_PI, shot.tilt_rad * 180.0 / M_PI}};
      stops.push_back(s);
    }
  }
  return stops;
}

}  // namespace aimbot::tools
