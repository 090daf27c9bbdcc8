#include "aimbot/eval/plan_coverage.hpp"

#include <cmath>

#include "aimbot/eval/navigation_metrics.hpp"

namespace aimbot::eval {
namespace {

// Reachable viewpoints: a 0.5 m lattice of true cells the robot's centre can
// reach from the start.
std::vector<Eigen::Vector3f> viewpoints(const hal::OccupancyGrid& g, const Eigen::Vector2d& start, double radius_m, double height_m) {
  std::vector<Eigen::Vector3f> out;
  const TruthPaths paths(g, radius_m);
  const double step = 0.5;
  const double x1 = g.origin.x_m + g.width * g.resolution_m, y1 = g.origin.y_m + g.height * g.resolution_m;
  for (double y = g.origin.y_m + 0.5 * step; y < y1; y += step)
    for (double x = g.origin.x_m + 0.5 * step; x < x1; x += step)
      if (std::isfinite(paths.distance_m(start, Eigen::Vector2d(x, y))))
        out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(height_m));
  return out;
}

bool faces_inside(const SurfaceSample& s, const hal::OccupancyGrid& g) {
  const Eigen::Vector2f q = s.position_m.head<2>() + 0.1f * s.normal.head<2>().normalized();
  const int c = static_cast<int>(std::floor((q.x() - g.origin.x_m) / g.resolution_m));
  const int r = static_cast<int>(std::floor((q.y() - g.origin.y_m) / g.resolution_m));
  return c >= 0 && r >= 0 && c < g.width && r < g.height && g.at(c, r) >= 0;
}

bool is_wall(const SurfaceSample& sp, const CoverageCamera& camera, const hal::OccupancyGrid& g) {
  if (std::abs(sp.normal.z()) >= 0.3f || sp.position_m.z() < 0.0f || sp.position_m.z() > camera.wall_height_m) return false;
  return faces_inside(sp, g);
}

}  // namespace

std::vector<std::uint8_t> scannable_walls(const std::vector<SurfaceSample>& samples, const hal::OccupancyGrid& truth_grid,
                                          const Eigen::Vector2d& start_m, double robot_radius_m, const CoverageCamera& camera,
                                          const AnyVisible& any_visible) {
  std::vector<std::uint8_t> mask(samples.size(), 0);
  const std::vector<Eigen::Vector3f> ref = viewpoints(truth_grid, start_m, robot_radius_m, camera.height_m);
  const double half_v = 0.5 * camera.vfov_rad;
  std::vector<Eigen::Vector3f> origins;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& sp = samples[i];
    if (!is_wall(sp, camera, truth_grid)) continue;
    mask[i] = 1;
    const Eigen::Vector3f p = sp.position_m + 0.005f * sp.normal;  // just off the surface
    origins.clear();
    for (const Eigen::Vector3f& o : ref) {
      const Eigen::Vector3f v = p - o;
      if (v.head<2>().dot(sp.normal.head<2>()) > 0) continue;  // the back of the surface
      const double rho = v.norm(), e = std::atan2(v.z(), v.head<2>().norm());
      bool ok = false;
      for (double t : camera.tilts_rad) {
        const double off = e + t;  // angle between the ray and the axis tilted by t
        const double depth = rho * std::cos(off);
        ok = ok || (std::abs(off) <= half_v && depth >= camera.range_min_m && depth <= camera.range_max_m);
      }
      if (ok) origins.push_back(o);
    }
    if (any_visible(p, origins)) mask[i] = 2;
  }
  return mask;
}

PlanCoverage plan_coverage(const std::vector<SurfaceSample>& samples, const hal::OccupancyGrid& truth_grid,
                           const Eigen::Vector2d& start_m, double robot_radius_m, const CoverageCamera& camera,
                           const std::vector<Eigen::Isometry3d>& T_world_shots, const AnyVisible& any_visible) {
  PlanCoverage out;
  const std::vector<std::uint8_t> mask = scannable_walls(samples, truth_grid, start_m, robot_radius_m, camera, any_visible);
  const double th = std::tan(0.5 * camera.hfov_rad), tv = std::tan(0.5 * camera.vfov_rad);
  std::vector<Eigen::Vector3f> origins;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (mask[i] == 0) continue;
    ++out.wall_points;
    if (mask[i] != 2) continue;
    ++out.scannable_points;
    const Eigen::Vector3f p = samples[i].position_m + 0.005f * samples[i].normal;
    origins.clear();
    for (const Eigen::Isometry3d& T : T_world_shots) {
      const Eigen::Vector3d q = T.inverse() * p.cast<double>();
      if (q.z() < camera.range_min_m || q.z() > camera.range_max_m) continue;
      if (std::abs(q.x()) > th * q.z() || std::abs(q.y()) > tv * q.z()) continue;
      origins.push_back(T.translation().cast<float>());
    }
    if (any_visible(p, origins)) ++out.covered_points;
  }
  out.coverage = out.scannable_points ? static_cast<double>(out.covered_points) / out.scannable_points : 0.0;
  out.coverage_all = out.wall_points ? static_cast<double>(out.covered_points) / out.wall_points : 0.0;
  return out;
}

}  // namespace aimbot::eval
