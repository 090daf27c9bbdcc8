#include "aimbot/stack/planning/goal_generation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aimbot::stack::planning {

std::vector<Eigen::Vector2d> generate_band_goals(const PreparedMap& map, const BandGoalConfig& cfg) {
  std::vector<Eigen::Vector2d> goals;
  if (map.width <= 0 || map.free_cells == 0) return goals;
  const int bw = std::max(1, static_cast<int>(std::lround(cfg.block_width_m / map.resolution_m)));
  const int bh = std::max(1, static_cast<int>(std::lround(cfg.block_height_m / map.resolution_m)));
  const float lo = static_cast<float>(cfg.min_wall_distance_m), hi = static_cast<float>(cfg.max_wall_distance_m);
  const double spacing2 = cfg.min_goal_spacing_m * cfg.min_goal_spacing_m;
  // Spacing checks against a bucket grid of placed goals (cell = spacing), so
  // each check looks at 3x3 buckets instead of every goal placed so far.
  const double bucket = std::max(cfg.min_goal_spacing_m, map.resolution_m);
  const int nbx = static_cast<int>(std::ceil(map.width * map.resolution_m / bucket)) + 1;
  const int nby = static_cast<int>(std::ceil(map.height * map.resolution_m / bucket)) + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(nbx) * nby);
  for (int br = 0; br < map.height; br += bh) {
    for (int bc = 0; bc < map.width; bc += bw) {
      const int r_end = std::min(map.height, br + bh), c_end = std::min(map.width, bc + bw);
      const double cc = 0.5 * (bc + c_end - 1), cr = 0.5 * (br + r_end - 1);
      int best_c = -1, best_r = -1;
      double best = std::numeric_limits<double>::infinity();
      for (int r = br; r < r_end; ++r) {
        const float* d = &map.wall_distance_m[map.index(0, r)];
        for (int c = bc; c < c_end; ++c) {
          if (d[c] < lo || d[c] > hi) continue;
          const double e = (c - cc) * (c - cc) + (r - cr) * (r - cr);
          if (e < best) best = e, best_c = c, best_r = r;
        }
      }
      if (best_c < 0) continue;
      const Eigen::Vector2d p = map.center(best_c, best_r);
      const Eigen::Vector2d rel = (p - map.origin_m) / bucket;
      const int gx = static_cast<int>(rel.x()), gy = static_cast<int>(rel.y());
      bool ok = true;
      for (int y = std::max(0, gy - 1); ok && y <= std::min(nby - 1, gy + 1); ++y)
        for (int x = std::max(0, gx - 1); ok && x <= std::min(nbx - 1, gx + 1); ++x)
          for (int g : buckets[static_cast<std::size_t>(y) * nbx + x])
            if ((goals[static_cast<std::size_t>(g)] - p).squaredNorm() < spacing2) { ok = false; break; }
      if (!ok) continue;
      buckets[static_cast<std::size_t>(gy) * nbx + gx].push_back(static_cast<int>(goals.size()));
      goals.push_back(p);
    }
  }
  return goals;
}

}  // namespace aimbot::stack::planning
