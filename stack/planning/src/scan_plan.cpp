#include "aimbot/stack/planning/scan_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::stack::planning {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ScanPlan fail(ScanPlan p, PlanStatus s, std::string msg) {
  p.status = s;
  p.message = std::move(msg);
  p.goals.clear();
  return p;
}

// Walls each goal sees inside the range window, with their bearings.
std::vector<std::vector<SeenWall>> seen_by_goals(const CoverageGrid& g, const std::vector<Eigen::Vector2d>& goals,
                                                 const RangeWindow& w, double step_rad, double max_incidence_rad) {
  std::vector<std::vector<SeenWall>> out;
  for (const auto& p : goals) out.push_back(visible_walls(g, p, w.min_m, w.max_m, step_rad, max_incidence_rad));
  return out;
}

bool in_fov(double bearing, double heading, double half_fov) {
  return std::abs(hal::wrap_angle(bearing - heading)) <= half_fov;
}

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kEmptyMap: return "empty_map";
    case PlanStatus::kNoFreeCell: return "no_free_cell";
    case PlanStatus::kNoReachableGoal: return "no_reachable_goal";
  }
  return "unknown";
}

ScanPlan plan_scan(const hal::OccupancyGrid& grid, const ScanPlanConfig& cfg) {
  ScanPlan plan;
  if (grid.width <= 0 || grid.height <= 0 || grid.cells.empty())
    return fail(plan, PlanStatus::kEmptyMap, "the map has no cells");
  auto t0 = Clock::now();
  const PreparedMap map = prepare_map(grid, cfg.filter);
  if (map.width <= 0) return fail(plan, PlanStatus::kEmptyMap, "the crop region holds no cell of the map");
  if (map.free_cells == 0) return fail(plan, PlanStatus::kNoFreeCell, "no free cell after filtering (unknown counts as obstacle)");
  const CoverageGrid g = make_coverage_grid(map, cfg.coverage_resolution_m, cfg.robot_radius_m + cfg.inflation_margin_m, cfg.start_m);
  plan.total_walls = static_cast<int>(g.walls.size());
  if (g.reachable_component < 0)
    return fail(plan, PlanStatus::kNoReachableGoal,
                cfg.start_m ? "no free space wide enough for the robot within 1 m of the start"
                            : "no free space is wide enough for the robot");
  const CameraModel& cam = cfg.camera;
  const double half_eff = 0.5 * (cam.hfov_rad - cfg.angles.overlap_deg * M_PI / 180.0);
  plan.range_window = full_column_window(cam, half_eff);
  if (!plan.range_window.valid()) {
    plan.range_window = {cam.min_depth_m, cam.max_depth_m};
    plan.message = "no distance lets the tilt sweep see a whole wall column; planning on the depth range";
  }
  std::vector<Eigen::Vector2d> goals;
  const CoverageGoals cover = generate_coverage_goals(g, map, plan.range_window, cfg.coverage);
  plan.coverable_walls = cover.coverable_walls;
  if (cfg.goal_method == GoalMethod::kBand) goals = generate_band_goals(map, cfg.band);
  else goals = cover.goals;
  plan.goal_generation_s = since(t0);

  // Keep the goals the robot can reach (its component of the inflated map).
  std::vector<Eigen::Vector2d> reachable;
  for (const auto& p : goals) {
    int c = 0, r = 0;
    bool ok = false;
    if (g.cell_of(p, &c, &r)) {
      const int k = static_cast<int>(std::ceil(0.5 / g.resolution_m));
      for (int rr = std::max(0, r - k); !ok && rr <= std::min(g.height - 1, r + k); ++rr)
        for (int cc = std::max(0, c - k); !ok && cc <= std::min(g.width - 1, c + k); ++cc)
          ok = g.reachable[g.index(cc, rr)] && (g.center(g.index(cc, rr)) - p).norm() <= 0.5;
    }
    if (ok) reachable.push_back(p);
    else ++plan.unreachable_goals;
  }
  for (int k = 0; k < g.traversable_components; ++k)
    if (k != g.reachable_component && g.component_cells[static_cast<std::size_t>(k)] * g.resolution_m * g.resolution_m >= 0.25)
      ++plan.unreachable_islands;
  if (reachable.empty())
    return fail(plan, PlanStatus::kNoReachableGoal,
                goals.empty() ? "no goal was generated (no cell in the wall-distance band or no wall in range)"
                              : std::to_string(goals.size()) + " goals generated, none reachable by the robot");
  if (plan.unreachable_islands > 0 || plan.unreachable_goals > 0)
    plan.message = std::to_string(plan.unreachable_islands) + " unreachable island(s) of free space, " +
                   std::to_string(plan.unreachable_goals) + " goal(s) dropped as unreachable";

  // Distances; the robot's start, when given, is node 0 and fixed.
  t0 = Clock::now();
  std::vector<Eigen::Vector2d> nodes;
  if (cfg.start_m) nodes.push_back(*cfg.start_m);
  nodes.insert(nodes.end(), reachable.begin(), reachable.end());
  const DistanceMatrix d = path_distances(g, nodes);
  plan.distances_s = since(t0);
  t0 = Clock::now();
  const int start = cfg.start_m ? 0 : -1;
  const Order ours = best_path(d, start);
  plan.orderings = {{"mst_walk", path_length(d, mst_walk(d, start))},
                    {"prim", path_length(d, prim_order(d, start))},
                    {"dgsp", path_length(d, dgsp(d, start))},
                    {"brute_force_dgsp", path_length(d, brute_force_dgsp(d, start))},
                    {"ours", path_length(d, ours)}};
  if (static_cast<int>(d.size()) <= kExactMaxGoals) plan.exact_optimum_m = path_length(d, exact_path(d, start));
  plan.tour_length_m = path_length(d, ours);
  plan.tour_s = since(t0);

  // Shots. K-nearest walls first for every goal, then complementary headings
  // for the walls still uncovered, goal by goal in tour order.
  t0 = Clock::now();
  std::vector<Eigen::Vector2d> ordered;
  for (int i : ours)
    if (!cfg.start_m || i != 0) ordered.push_back(nodes[static_cast<std::size_t>(i)]);
  const double step = cfg.angles.ray_step_deg * M_PI / 180.0;
  const auto seen = seen_by_goals(g, ordered, plan.range_window, step, cfg.coverage.max_incidence_deg * M_PI / 180.0);
  std::vector<std::vector<double>> headings(ordered.size());
  std::vector<std::size_t> knw_count(ordered.size());
  std::vector<char> covered(g.walls.size(), 0);
  auto mark = [&](std::size_t k, double heading) {
    for (const SeenWall& w : seen[k])
      if (in_fov(w.bearing_rad, heading, half_eff)) covered[static_cast<std::size_t>(w.wall)] = 1;
  };
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    headings[k] = k_nearest_wall_headings(g, ordered[k], cfg.angles);
    for (double h : headings[k]) mark(k, h);
  }
  // Dedupe K-nearest headings closer than 2 degrees (parallel walls).
  for (auto& hs : headings) {
    std::vector<double> kept;
    for (double h : hs)
      if (std::none_of(kept.begin(), kept.end(), [&](double k) { return std::abs(hal::wrap_angle(h - k)) < 2.0 * M_PI / 180.0; }))
        kept.push_back(h);
    hs = kept;
  }
  for (std::size_t k = 0; k < ordered.size(); ++k) knw_count[k] = headings[k].size();
  if (cfg.angles.complete_coverage) {
    // Uncovered walls per 1-degree bearing bin; a heading's gain is the sum
    // over the bins inside its (overlap-reduced) field of view.
    const int bins = 360, half = static_cast<int>(std::floor(half_eff / (M_PI / 180.0)));
    std::vector<int> hist(bins);
    auto bin_of = [&](double a) { return (static_cast<int>(std::floor((a + M_PI) / (2.0 * M_PI) * bins)) % bins + bins) % bins; };
    for (std::size_t k = 0; k < ordered.size(); ++k)
      for (;;) {
        std::fill(hist.begin(), hist.end(), 0);
        for (const SeenWall& w : seen[k])
          if (!covered[static_cast<std::size_t>(w.wall)]) ++hist[static_cast<std::size_t>(bin_of(w.bearing_rad))];
        int window = 0;
        for (int b = -half; b <= half; ++b) window += hist[static_cast<std::size_t>((b + bins) % bins)];
        int best = 0, best_bin = 0;
        for (int c = 0; c < bins; ++c) {  // window centred on bin c
          if (window > best) best = window, best_bin = c;
          window += hist[static_cast<std::size_t>((c + half + 1) % bins)] - hist[static_cast<std::size_t>((c - half + bins) % bins)];
        }
        if (best < cfg.angles.min_new_walls) break;
        headings[k].push_back(-M_PI + (best_bin + 0.5) * 2.0 * M_PI / bins);
        // Mark exactly the walls counted (by bin), so every round covers at
        // least min_new_walls more and the loop ends.
        for (const SeenWall& w : seen[k]) {
          const int off = ((bin_of(w.bearing_rad) - best_bin) % bins + bins + bins / 2) % bins - bins / 2;
          if (std::abs(off) <= half) covered[static_cast<std::size_t>(w.wall)] = 1;
        }
      }
  }
  // Paths between consecutive stops (drawn, and the direction to leave in).
  if (cfg.start_m && !ordered.empty()) plan.tour_paths.push_back(grid_path(g, *cfg.start_m, ordered.front()));
  for (std::size_t k = 0; k + 1 < ordered.size(); ++k) plan.tour_paths.push_back(grid_path(g, ordered[k], ordered[k + 1]));
  const std::size_t leg0 = cfg.start_m ? 1 : 0;
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    double next_dir = std::nan("");
    if (k + 1 < ordered.size()) {
      const auto& path = plan.tour_paths[leg0 + k];
      // About 0.5 m along the path: the way the robot will actually leave.
      const std::size_t ahead = std::min<std::size_t>(path.size() ? path.size() - 1 : 0, static_cast<std::size_t>(0.5 / g.resolution_m));
      const Eigen::Vector2d to = path.size() > 1 ? path[ahead] : ordered[k + 1];
      next_dir = std::atan2(to.y() - ordered[k].y(), to.x() - ordered[k].x());
    }
    PlannedGoal pg;
    pg.position_m = ordered[k];
    pg.shots = split_base_pan(headings[k], cam, next_dir);
    for (Shot& s : pg.shots)
      for (std::size_t h = 0; h < knw_count[k]; ++h)
        if (std::abs(hal::wrap_angle(s.heading_rad - headings[k][h])) < 1e-9) s.knw = true;
    pg.base_yaw_rad = pg.shots.empty() ? (std::isfinite(next_dir) ? next_dir : 0.0) : pg.shots.front().base_yaw_rad;
    plan.goals.push_back(std::move(pg));
  }
  // Predicted 2D coverage with the full field of view.
  std::fill(covered.begin(), covered.end(), 0);
  for (std::size_t k = 0; k < ordered.size(); ++k)
    for (double h : headings[k])
      for (const SeenWall& w : seen[k])
        if (cover.coverable[static_cast<std::size_t>(w.wall)] && in_fov(w.bearing_rad, h, 0.5 * cam.hfov_rad)) covered[static_cast<std::size_t>(w.wall)] = 1;
  plan.covered_walls = static_cast<int>(std::count(covered.begin(), covered.end(), 1));
  for (std::size_t w = 0; w < g.walls.size(); ++w) {
    const Eigen::Vector2d p = g.center(static_cast<std::size_t>(g.walls[w]));
    if (!cover.coverable[w]) plan.uncoverable_walls_m.push_back(p);
    else if (!covered[w]) plan.uncovered_walls_m.push_back(p);
  }
  plan.predicted_coverage_2d = plan.coverable_walls > 0 ? static_cast<double>(plan.covered_walls) / plan.coverable_walls : 0.0;
  plan.angles_s = since(t0);
  return plan;
}

}  // namespace aimbot::stack::planning
