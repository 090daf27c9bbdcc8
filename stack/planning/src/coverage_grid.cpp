#include "aimbot/stack/planning/coverage_grid.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include <Eigen/Eigenvalues>

namespace aimbot::stack::planning {

namespace {

// 8-connected flood fill of traversable cells from `seed`; marks `label`.
int flood(CoverageGrid& g, std::vector<int>& label, std::size_t seed, int id) {
  std::deque<std::size_t> q{seed};
  label[seed] = id;
  int n = 0;
  while (!q.empty()) {
    const std::size_t i = q.front();
    q.pop_front();
    ++n;
    const int c = static_cast<int>(i % g.width), r = static_cast<int>(i / g.width);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= g.width || rr >= g.height) continue;
        const std::size_t j = g.index(cc, rr);
        if (!g.traversable[j] || label[j] >= 0) continue;
        // As the path search: no diagonal step between two blocked cells.
        if (dr && dc && (!g.traversable[g.index(c + dc, r)] || !g.traversable[g.index(c, r + dr)])) continue;
        label[j] = id;
        q.push_back(j);
      }
  }
  return n;
}

void compute_wall_normals(CoverageGrid& g) {
  g.wall_normal.resize(g.walls.size());
  const int k = std::max(1, static_cast<int>(std::lround(0.3 / g.resolution_m)));
  for (std::size_t w = 0; w < g.walls.size(); ++w) {
    const int c = g.walls[w] % g.width, r = g.walls[w] / g.width;
    // The free side: sum of directions toward free 8-neighbours.
    Eigen::Vector2d side = Eigen::Vector2d::Zero();
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    int n = 0;
    for (int dr = -k; dr <= k; ++dr)
      for (int dc = -k; dc <= k; ++dc) {
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= g.width || rr >= g.height) continue;
        const std::size_t j = g.index(cc, rr);
        if (std::abs(dr) <= 1 && std::abs(dc) <= 1 && !g.obstacle[j]) side += Eigen::Vector2d(dc, dr).normalized();
        if (g.wall_id[j] < 0) continue;
        const Eigen::Vector2d p(dc, dr);
        mean += p;
        cov += p * p.transpose();
        ++n;
      }
    // The wall's direction is the principal axis of the nearby wall cells;
    // its normal, turned toward the free side, is what "perpendicular to the
    // wall" means for a scan heading.
    mean /= n;
    cov = cov / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    Eigen::Vector2d normal(-es.eigenvectors()(1, 1), es.eigenvectors()(0, 1));
    const bool straight = es.eigenvalues()(1) > 4.0 * es.eigenvalues()(0) + 1e-9;
    if (!straight && side.norm() > 1e-9) normal = side.normalized();  // corners, posts: the free side itself
    if (normal.dot(side) < 0) normal = -normal;
    g.wall_normal[w] = normal.normalized();
  }
}

}  // namespace

CoverageGrid make_coverage_grid(const PreparedMap& map, double resolution_m, double inflation_radius_m,
                                const std::optional<Eigen::Vector2d>& seed) {
  CoverageGrid g;
  if (map.width <= 0) return g;
  const int f = std::max(1, static_cast<int>(std::lround(resolution_m / map.resolution_m)));
  g.resolution_m = f * map.resolution_m;
  g.origin_m = map.origin_m;
  g.width = (map.width + f - 1) / f;
  g.height = (map.height + f - 1) / f;
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  g.obstacle.assign(n, 0);
  g.traversable.assign(n, 0);
  g.reachable.assign(n, 0);
  g.wall_id.assign(n, -1);
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
      if (!map.free[map.index(c, r)]) g.obstacle[g.index(c / f, r / f)] = 1;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const int fc = std::min(map.width - 1, c * f + f / 2), fr = std::min(map.height - 1, r * f + f / 2);
      const std::size_t i = g.index(c, r);
      g.traversable[i] = !g.obstacle[i] && map.wall_distance_m[map.index(fc, fr)] >= inflation_radius_m;
    }
  // Components of the traversable space; the reachable one holds the seed.
  std::vector<int> label(n, -1);
  int best = -1, best_size = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.traversable[i] || label[i] >= 0) continue;
    const int size = flood(g, label, i, g.traversable_components);
    if (size > best_size) best_size = size, best = g.traversable_components;
    g.component_cells.push_back(size);
    ++g.traversable_components;
  }
  if (seed) {
    best = -1;
    double best_d = 1.0;  // snap the seed at most 1 m
    const Eigen::Vector2d s = *seed;
    const int k = static_cast<int>(std::ceil(1.0 / g.resolution_m));
    const int c0 = static_cast<int>(std::floor((s.x() - g.origin_m.x()) / g.resolution_m));
    const int r0 = static_cast<int>(std::floor((s.y() - g.origin_m.y()) / g.resolution_m));
    for (int r = std::max(0, r0 - k); r <= std::min(g.height - 1, r0 + k); ++r)
      for (int c = std::max(0, c0 - k); c <= std::min(g.width - 1, c0 + k); ++c) {
        const std::size_t i = g.index(c, r);
        const double d = (g.center(i) - s).norm();
        if (label[i] >= 0 && d < best_d) best_d = d, best = label[i];
      }
  }
  g.reachable_component = best;
  for (std::size_t i = 0; i < n; ++i) g.reachable[i] = best >= 0 && label[i] == best;
  // Wall cells: obstacle cells 4-adjacent to a cell that is not an obstacle.
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const std::size_t i = g.index(c, r);
      if (!g.obstacle[i]) continue;
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : nb) {
        const int cc = c + d[0], rr = r + d[1];
        if (cc < 0 || rr < 0 || cc >= g.width || rr >= g.height || g.obstacle[g.index(cc, rr)]) continue;
        g.wall_id[i] = static_cast<int>(g.walls.size());
        g.walls.push_back(static_cast<int>(i));
        break;
      }
    }
  compute_wall_normals(g);
  return g;
}

std::vector<SeenWall> visible_walls(const CoverageGrid& g, const Eigen::Vector2d& eye, double min_range_m,
                                    double max_range_m, double angle_step_rad, double max_incidence_rad) {
  const bool any_incidence = max_incidence_rad >= M_PI;
  const double min_cos = std::cos(std::min(max_incidence_rad, M_PI));
  std::vector<SeenWall> seen;
  if (g.width <= 0) return seen;
  const Eigen::Vector2d p = (eye - g.origin_m) / g.resolution_m;  // in cells
  const double max_cells = max_range_m / g.resolution_m;
  const int rays = std::max(8, static_cast<int>(std::lround(2.0 * M_PI / angle_step_rad)));
  for (int k = 0; k < rays; ++k) {
    const double a = -M_PI + 2.0 * M_PI * k / rays;
    const double dx = std::cos(a), dy = std::sin(a);
    // Amanatides-Woo traversal: every cell the ray crosses, once.
    int c = static_cast<int>(std::floor(p.x())), r = static_cast<int>(std::floor(p.y()));
    const int sc = dx > 0 ? 1 : -1, sr = dy > 0 ? 1 : -1;
    const double tdx = std::abs(dx) > 1e-12 ? std::abs(1.0 / dx) : 1e30;
    const double tdy = std::abs(dy) > 1e-12 ? std::abs(1.0 / dy) : 1e30;
    double tx = std::abs(dx) > 1e-12 ? ((dx > 0 ? c + 1 - p.x() : p.x() - c) * tdx) : 1e30;
    double ty = std::abs(dy) > 1e-12 ? ((dy > 0 ? r + 1 - p.y() : p.y() - r) * tdy) : 1e30;
    double t = 0.0;
    while (t <= max_cells) {
      if (c < 0 || r < 0 || c >= g.width || r >= g.height) break;
      const std::size_t i = g.index(c, r);
      if (g.obstacle[i]) {
        if (g.wall_id[i] >= 0) {
          const Eigen::Vector2d to_eye = eye - g.center(i);
          const double dist = to_eye.norm();
          const bool facing = any_incidence || dist <= 0.0 ||
                              g.wall_normal[static_cast<std::size_t>(g.wall_id[i])].dot(to_eye) >= min_cos * dist;
          if (dist >= min_range_m && dist <= max_range_m && facing)
            seen.push_back({g.wall_id[i], static_cast<float>(dist), static_cast<float>(a)});
        }
        break;
      }
      if (tx < ty) t = tx, tx += tdx, c += sc;
      else t = ty, ty += tdy, r += sr;
    }
  }
  std::sort(seen.begin(), seen.end(), [](const SeenWall& a, const SeenWall& b) {
    return a.wall != b.wall ? a.wall < b.wall : a.distance_m < b.distance_m;
  });
  seen.erase(std::unique(seen.begin(), seen.end(), [](const SeenWall& a, const SeenWall& b) { return a.wall == b.wall; }),
             seen.end());
  return seen;
}

}  // namespace aimbot::stack::planning
