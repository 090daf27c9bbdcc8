#include "aimbot/stack/planning/scan_angles.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::stack::planning {

std::vector<double> k_nearest_wall_headings(const CoverageGrid& g, const Eigen::Vector2d& goal,
                                            const ScanAngleConfig& cfg) {
  std::vector<SeenWall> seen = visible_walls(g, goal, 0.0, cfg.search_radius_m, cfg.ray_step_deg * M_PI / 180.0);
  std::sort(seen.begin(), seen.end(), [](const SeenWall& a, const SeenWall& b) { return a.distance_m < b.distance_m; });
  std::vector<char> removed(seen.size(), 0);
  std::vector<double> headings;
  const double r2 = cfg.suppression_radius_m * cfg.suppression_radius_m;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (removed[k]) continue;
    const std::size_t w = static_cast<std::size_t>(seen[k].wall);
    const Eigen::Vector2d n = g.wall_normal[w];
    // Look against the wall's normal: the optical axis perpendicular to it.
    headings.push_back(std::atan2(-n.y(), -n.x()));
    const Eigen::Vector2d p = g.center(static_cast<std::size_t>(g.walls[w]));
    for (std::size_t j = k; j < seen.size(); ++j)
      if (!removed[j] && (g.center(static_cast<std::size_t>(g.walls[static_cast<std::size_t>(seen[j].wall)])) - p).squaredNorm() <= r2)
        removed[j] = 1;
  }
  return headings;
}

std::vector<Shot> split_base_pan(const std::vector<double>& headings_in, const CameraModel& cam,
                                 double next_direction_rad) {
  std::vector<Shot> shots;
  if (headings_in.empty()) return shots;
  std::vector<double> h;
  for (double a : headings_in) h.push_back(hal::wrap_angle(a));
  std::sort(h.begin(), h.end());
  // Start after the largest gap so the sweep never crosses it.
  std::size_t start = 0;
  double gap = -1.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double next = i + 1 < h.size() ? h[i + 1] : h[0] + 2.0 * M_PI;
    if (next - h[i] > gap) gap = next - h[i], start = (i + 1) % h.size();
  }
  std::vector<double> u;  // unwrapped, increasing
  for (std::size_t k = 0; k < h.size(); ++k) {
    double a = h[(start + k) % h.size()];
    while (!u.empty() && a < u.back()) a += 2.0 * M_PI;
    u.push_back(a);
  }
  const double span = cam.pan_max_rad - cam.pan_min_rad;
  for (std::size_t i = 0; i < u.size();) {
    std::size_t j = i;
    while (j + 1 < u.size() && u[j + 1] - u[i] <= span + 1e-9) ++j;
    // Base yaws keeping every heading of the window within the pan limits.
    const double lo = u[j] - cam.pan_max_rad, hi = u[i] - cam.pan_min_rad;
    double yaw = 0.5 * (lo + hi);
    if (j + 1 == u.size() && std::isfinite(next_direction_rad)) {
      // Leave facing the next goal if the window allows (the original robot
      // turned toward the next goal after scanning).
      const double want = yaw + hal::wrap_angle(next_direction_rad - yaw);
      yaw = std::clamp(want, lo, hi);
    }
    for (std::size_t k = i; k <= j; ++k)
      for (double tilt : cam.tilts_rad) {
        Shot s;
        s.base_yaw_rad = hal::wrap_angle(yaw);
        s.pan_rad = u[k] - yaw;
        s.tilt_rad = tilt;
        s.heading_rad = hal::wrap_angle(u[k]);
        shots.push_back(s);
      }
    i = j + 1;
  }
  return shots;
}

}  // namespace aimbot::stack::planning
