#include "aimbot/stack/planning/coverage_goals.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace aimbot::stack::planning {

CoverageGoals generate_coverage_goals(const CoverageGrid& g, const PreparedMap& map, const RangeWindow& window,
                                      const CoverageGoalConfig& cfg) {
  CoverageGoals out;
  out.total_walls = static_cast<int>(g.walls.size());
  out.coverable.assign(g.walls.size(), 0);
  if (g.width <= 0 || !window.valid()) return out;
  // One candidate per block of the lattice: the reachable cell with the most
  // clearance (up to the preferred one), nearest the block centre on ties.
  // Per-block rather than lattice points so narrow corridors get candidates.
  const int s = std::max(1, static_cast<int>(std::lround(cfg.candidate_spacing_m / g.resolution_m)));
  const int f = std::max(1, static_cast<int>(std::lround(g.resolution_m / map.resolution_m)));
  std::vector<Eigen::Vector2d> cand;
  for (int br = 0; br < g.height; br += s)
    for (int bc = 0; bc < g.width; bc += s) {
      double best = -1.0;
      Eigen::Vector2d pick = Eigen::Vector2d::Zero();
      const double cc = bc + 0.5 * (s - 1), cr = br + 0.5 * (s - 1);
      for (int r = br; r < std::min(g.height, br + s); ++r)
        for (int c = bc; c < std::min(g.width, bc + s); ++c) {
          const std::size_t i = g.index(c, r);
          if (!g.reachable[i]) continue;
          const int fc = std::min(map.width - 1, c * f + f / 2), fr = std::min(map.height - 1, r * f + f / 2);
          const double clear = std::min<double>(map.wall_distance_m[map.index(fc, fr)], cfg.preferred_clearance_m);
          const double score = clear - 1e-3 * std::hypot(c - cc, r - cr);
          if (score > best) best = score, pick = g.center(i);
        }
      if (best >= 0.0) cand.push_back(pick);
    }
  const double step = cfg.ray_step_deg * M_PI / 180.0;
  std::vector<std::vector<int>> sees(cand.size());
  std::vector<char>& coverable = out.coverable;
  coverable.assign(g.walls.size(), 0);
  for (std::size_t k = 0; k < cand.size(); ++k) {
    for (const SeenWall& w : visible_walls(g, cand[k], window.min_m, window.max_m, step, cfg.max_incidence_deg * M_PI / 180.0)) {
      sees[k].push_back(w.wall);
      coverable[static_cast<std::size_t>(w.wall)] = 1;
    }
  }
  out.coverable_walls = static_cast<int>(std::count(coverable.begin(), coverable.end(), 1));
  // Greedy set cover with lazy gains (a candidate's gain only shrinks).
  std::vector<char> covered(g.walls.size(), 0);
  std::priority_queue<std::pair<int, int>> heap;
  for (std::size_t k = 0; k < cand.size(); ++k) heap.push({static_cast<int>(sees[k].size()), static_cast<int>(k)});
  std::vector<int> chosen;
  const int goal_cells = static_cast<int>(std::ceil(cfg.target_coverage * out.coverable_walls));
  while (!heap.empty() && out.covered_walls < goal_cells) {
    auto [gain, k] = heap.top();
    heap.pop();
    int now = 0;
    for (int w : sees[static_cast<std::size_t>(k)]) now += !covered[static_cast<std::size_t>(w)];
    if (now != gain) { heap.push({now, k}); continue; }
    if (gain < cfg.min_gain_cells) break;
    chosen.push_back(k);
    for (int w : sees[static_cast<std::size_t>(k)]) covered[static_cast<std::size_t>(w)] = 1;
    out.covered_walls += gain;
  }
  // Drop goals made redundant by later choices (every cell seen twice).
  std::vector<int> times(g.walls.size(), 0);
  for (int k : chosen) for (int w : sees[static_cast<std::size_t>(k)]) ++times[static_cast<std::size_t>(w)];
  for (auto it = chosen.begin(); it != chosen.end();) {
    const auto& ws = sees[static_cast<std::size_t>(*it)];
    if (std::all_of(ws.begin(), ws.end(), [&](int w) { return times[static_cast<std::size_t>(w)] >= 2; })) {
      for (int w : ws) --times[static_cast<std::size_t>(w)];
      it = chosen.erase(it);
    } else {
      ++it;
    }
  }
  for (int k : chosen) out.goals.push_back(cand[static_cast<std::size_t>(k)]);
  return out;
}

}  // namespace aimbot::stack::planning
