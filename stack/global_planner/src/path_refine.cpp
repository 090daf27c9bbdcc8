#include "path_refine.hpp"

#include <limits>

#include "planner_common.hpp"

namespace aimbot::stack::global_planner {
namespace {
// A move must gain at least this much cost (metre-equivalents): smaller
// gains are the tail of a converging sweep and not worth the sweeps.
constexpr double kMinGain = 1e-5;
}  // namespace

std::vector<Eigen::Vector2d> shortcut(const GridModel& grid, const std::vector<Eigen::Vector2d>& path_m) {
  // A shortest path over the "shortcut DAG" of the vertices (edge i -> j for
  // i < j, weighted by the exact segment cost). Unlike random shortcutting
  // (e.g. OMPL's PathSimplifier) it is deterministic and never accepts a
  // shortcut that is shorter but costlier (hugging a wall). The Euclidean
  // bound prunes most pairs before their cells are walked.
  const std::size_t n = path_m.size();
  if (n <= 2) return path_m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(n, kInf);
  std::vector<std::size_t> prev(n, 0);
  best[0] = 0.0;
  for (std::size_t j = 1; j < n; ++j) {
    for (std::size_t i = j; i-- > 0;) {
      if (best[i] + (path_m[j] - path_m[i]).norm() >= best[j]) continue;
      const double c = best[i] + grid.segment_cost(path_m[i], path_m[j]);
      if (c < best[j]) {
        best[j] = c;
        prev[j] = i;
      }
    }
  }
  if (!std::isfinite(best[n - 1])) return path_m;  // an invalid input: leave it to the caller's checks
  std::vector<Eigen::Vector2d> out;
  for (std::size_t j = n - 1;; j = prev[j]) {
    out.push_back(path_m[j]);
    if (j == 0) break;
  }
  return {out.rbegin(), out.rend()};
}

void relax(const GridModel& grid, std::vector<Eigen::Vector2d>& path_m, double spacing_m, int sweeps) {
  // Coordinate-wise descent on the path cost, vertex by vertex: a move is
  // kept only when the two segments at the vertex get cheaper and stay
  // valid, so the whole cost falls monotonically and validity is kept. The
  // midpoint candidate is Laplacian smoothing; the axis steps let a vertex
  // slide away from a wall where the cost field asks for it. OMPL's
  // smoothBSpline is not used: it checks validity only and may raise the
  // cost by pulling the path toward obstacles.
  path_m = densify(path_m, spacing_m);
  const double res = grid.resolution_m();
  double step_m = 0.25 * spacing_m;
  // Only vertices whose neighbourhood changed are looked at again; a sweep
  // without any move halves the step and wakes every vertex.
  std::vector<char> active(path_m.size(), 1), next(path_m.size(), 0);
  for (int sweep = 0; sweep < sweeps && step_m >= res / 16; ++sweep) {
    bool moved = false;
    std::fill(next.begin(), next.end(), 0);
    for (std::size_t i = 1; i + 1 < path_m.size(); ++i) {
      if (!active[i]) continue;
      const Eigen::Vector2d a = path_m[i - 1], b = path_m[i + 1], x = path_m[i], mid = 0.5 * (a + b);
      const Eigen::Vector2d candidates[6] = {mid,
                                             x + 0.5 * (mid - x),
                                             x + Eigen::Vector2d(step_m, 0),
                                             x - Eigen::Vector2d(step_m, 0),
                                             x + Eigen::Vector2d(0, step_m),
                                             x - Eigen::Vector2d(0, step_m)};
      double best = grid.segment_cost(a, x) + grid.segment_cost(x, b);
      for (const Eigen::Vector2d& c : candidates) {
        const double ca = grid.segment_cost(a, c);
        if (ca >= best) continue;
        const double cost = ca + grid.segment_cost(c, b);
        if (cost < best - kMinGain) {
          best = cost;
          path_m[i] = c;
          next[i - 1] = next[i] = next[i + 1] = 1;
          moved = true;
        }
      }
    }
    if (moved) {
      active.swap(next);
    } else {
      step_m *= 0.5;
      std::fill(active.begin(), active.end(), 1);
    }
  }
}

std::vector<Eigen::Vector2d> refine(const GridModel& grid, const std::vector<Eigen::Vector2d>& path_m) {
  const double res = grid.resolution_m();
  std::vector<Eigen::Vector2d> p = shortcut(grid, path_m);
  relax(grid, p, 8 * res, 24);
  relax(grid, p, 2 * res, 12);
  return p;
}

}  // namespace aimbot::stack::global_planner
