#include "aimbot/stack/planning/path_distances.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace aimbot::stack::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The reachable cell nearest p within radius, or -1 (reachable, not merely
// traversable: the nearest free cell may lie in another component).
long snap(const CoverageGrid& g, const Eigen::Vector2d& p, double radius_m) {
  const int k = static_cast<int>(std::ceil(radius_m / g.resolution_m));
  const int c0 = static_cast<int>(std::floor((p.x() - g.origin_m.x()) / g.resolution_m));
  const int r0 = static_cast<int>(std::floor((p.y() - g.origin_m.y()) / g.resolution_m));
  long best = -1;
  double best_d = radius_m + 1e-9;
  for (int r = std::max(0, r0 - k); r <= std::min(g.height - 1, r0 + k); ++r)
    for (int c = std::max(0, c0 - k); c <= std::min(g.width - 1, c0 + k); ++c) {
      const std::size_t i = g.index(c, r);
      if (!g.reachable[i]) continue;
      const double d = (g.center(i) - p).norm();
      if (d < best_d) best_d = d, best = static_cast<long>(i);
    }
  return best;
}

// Dijkstra over traversable cells (8-connected, metres). Stops once every
// cell in `targets` is settled; `parent` is filled when given.
// With a single target and `astar`, the octile distance to it guides the
// search (A*), which is what grid_path needs.
void dijkstra(const CoverageGrid& g, std::size_t source, std::vector<double>& dist, const std::vector<long>& targets,
              std::vector<long>* parent, bool astar = false) {
  dist.assign(g.traversable.size(), kInf);
  if (parent) parent->assign(g.traversable.size(), -1);
  std::vector<char> is_target(g.traversable.size(), 0);
  int remaining = 0;
  for (long t : targets)
    if (t >= 0 && !is_target[static_cast<std::size_t>(t)]) is_target[static_cast<std::size_t>(t)] = 1, ++remaining;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  const double h = g.resolution_m, dg = h * std::sqrt(2.0);
  const bool guided = astar && targets.size() == 1 && targets[0] >= 0;
  const int tc = guided ? static_cast<int>(targets[0] % g.width) : 0, tr = guided ? static_cast<int>(targets[0] / g.width) : 0;
  auto heuristic = [&](std::size_t i) {
    if (!guided) return 0.0;
    const int dx = std::abs(static_cast<int>(i % g.width) - tc), dy = std::abs(static_cast<int>(i / g.width) - tr);
    return h * std::max(dx, dy) + (dg - h) * std::min(dx, dy);
  };
  dist[source] = 0.0;
  q.push({heuristic(source), source});
  while (!q.empty() && remaining > 0) {
    const auto [key, i] = q.top();
    q.pop();
    const double d = key - heuristic(i);
    if (d > dist[i] + 1e-9) continue;
    if (is_target[i]) is_target[i] = 0, --remaining;
    const int c = static_cast<int>(i % g.width), r = static_cast<int>(i / g.width);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dr && !dc) continue;
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= g.width || rr >= g.height) continue;
        const std::size_t j = g.index(cc, rr);
        if (!g.traversable[j]) continue;
        // No corner cutting: a diagonal step needs both side cells free.
        if (dr && dc && (!g.traversable[g.index(c + dc, r)] || !g.traversable[g.index(c, r + dr)])) continue;
        const double nd = d + ((dr && dc) ? dg : h);
        if (nd < dist[j]) {
          dist[j] = nd;
          if (parent) (*parent)[j] = static_cast<long>(i);
          q.push({nd + heuristic(j), j});
        }
      }
  }
}

}  // namespace

DistanceMatrix path_distances(const CoverageGrid& g, const std::vector<Eigen::Vector2d>& goals, double snap_radius_m) {
  const std::size_t n = goals.size();
  DistanceMatrix d(n, std::vector<double>(n, kInf));
  if (g.width <= 0) return d;
  std::vector<long> cell(n);
  for (std::size_t i = 0; i < n; ++i) cell[i] = snap(g, goals[i], snap_radius_m);
  std::vector<double> dist;
  for (std::size_t i = 0; i < n; ++i) {
    d[i][i] = 0.0;
    if (cell[i] < 0) continue;
    // Only the goals after i: the matrix is symmetric.
    std::vector<long> targets(cell.begin() + static_cast<long>(i) + 1, cell.end());
    dijkstra(g, static_cast<std::size_t>(cell[i]), dist, targets, nullptr);
    for (std::size_t j = i + 1; j < n; ++j)
      if (cell[j] >= 0) d[i][j] = d[j][i] = dist[static_cast<std::size_t>(cell[j])];
  }
  return d;
}

std::vector<Eigen::Vector2d> grid_path(const CoverageGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                       double snap_radius_m) {
  std::vector<Eigen::Vector2d> path;
  if (g.width <= 0) return path;
  const long ca = snap(g, a, snap_radius_m), cb = snap(g, b, snap_radius_m);
  if (ca < 0 || cb < 0) return path;
  std::vector<double> dist;
  std::vector<long> parent;
  dijkstra(g, static_cast<std::size_t>(ca), dist, {cb}, &parent, true);
  if (!std::isfinite(dist[static_cast<std::size_t>(cb)])) return path;
  for (long i = cb; i >= 0; i = parent[static_cast<std::size_t>(i)]) path.push_back(g.center(static_cast<std::size_t>(i)));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace aimbot::stack::planning
