#include "aimbot/stack/likelihood_field.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack {
namespace {

// Felzenszwalb-Huttenlocher 1D pass: d[q] = min_p (q - p)^2 + f[p] as the lower
// envelope of the parabolas rooted at every p. `v` holds the envelope's
// parabolas, `z` the boundaries between them. All values are integers below
// 2^53, so the arithmetic is exact (no 1e20 "infinity" that would swallow q^2).
void distance_1d(const double* f, int n, std::ptrdiff_t stride, double* d, std::vector<int>& v,
                 std::vector<double>& z) {
  int k = 0;
  v[0] = 0;
  z[0] = -HUGE_VAL;
  z[1] = HUGE_VAL;
  auto fv = [&](int p) { return f[p * stride] + static_cast<double>(p) * p; };
  for (int q = 1; q < n; ++q) {
    double s = (fv(q) - fv(v[k])) / (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = (fv(q) - fv(v[k])) / (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = HUGE_VAL;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q * stride] = dq * dq + f[v[k] * stride];
  }
}

}  // namespace

std::vector<double> squared_distance_transform(const std::vector<bool>& obstacle, int width, int height) {
  AIMBOT_CHECK(width > 0 && height > 0 && obstacle.size() == static_cast<std::size_t>(width) * height,
               "grid size mismatch");
  // Larger than any real squared distance, yet exact in double arithmetic.
  const double none = static_cast<double>(width) * width + static_cast<double>(height) * height + 1.0;
  std::vector<double> f(obstacle.size()), g(obstacle.size());
  for (std::size_t i = 0; i < obstacle.size(); ++i) f[i] = obstacle[i] ? 0.0 : none;
  const int n = std::max(width, height);
  std::vector<int> v(static_cast<std::size_t>(n));
  std::vector<double> z(static_cast<std::size_t>(n) + 1);
  for (int c = 0; c < width; ++c) distance_1d(&f[c], height, width, &g[c], v, z);  // columns
  for (int r = 0; r < height; ++r) {  // rows
    const std::size_t row = static_cast<std::size_t>(r) * width;
    distance_1d(&g[row], width, 1, &f[row], v, z);
  }
  return f;
}

LikelihoodField::LikelihoodField(const hal::OccupancyGrid& map, const LikelihoodFieldConfig& config)
    : map_(map), config_(config) {
  AIMBOT_CHECK(map.width > 0 && map.height > 0 && map.cells.size() == static_cast<std::size_t>(map.width) * map.height,
               "occupancy grid is empty or inconsistent");
  AIMBOT_CHECK(map.resolution_m > 0.0, "map resolution must be positive");
  AIMBOT_CHECK(config.sigma_hit_m > 0.0 && config.max_distance_m > 0.0 && config.max_beams >= 2,
               "sigma_hit, max_distance must be positive and max_beams >= 2");
  AIMBOT_CHECK(config.z_hit >= 0.0 && config.z_rand > 0.0, "z_rand must be positive (it keeps every beam's p > 0)");
  AIMBOT_CHECK(config.free_threshold >= 0 && config.free_threshold < config.occupied_threshold,
               "free_threshold must be in [0, occupied_threshold)");
  std::vector<bool> obstacle(map.cells.size());
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const int v = map.cells[i];
    obstacle[i] = v >= config.occupied_threshold;
    if (v >= 0 && v <= config.free_threshold) free_cells_.push_back(static_cast<int>(i));
  }
  const double far_cells = std::ceil(config.max_distance_m / map.resolution_m);
  far_sq_cells_ = static_cast<std::uint32_t>(far_cells * far_cells);
  const std::vector<double> sq = squared_distance_transform(obstacle, map.width, map.height);
  sq_cells_.resize(sq.size());
  for (std::size_t i = 0; i < sq.size(); ++i) {
    // Unknown cells score as "far": see the header.
    const bool far = map.cells[i] < 0 || sq[i] > far_sq_cells_;
    sq_cells_[i] = far ? far_sq_cells_ + 1 : static_cast<std::uint32_t>(sq[i]);
  }
}

double LikelihoodField::distance_m(int col, int row) const {
  AIMBOT_CHECK(col >= 0 && col < map_.width && row >= 0 && row < map_.height, "cell outside the map");
  const std::uint32_t s = sq_cells_[static_cast<std::size_t>(row) * map_.width + col];
  if (s > far_sq_cells_) return config_.max_distance_m;
  return std::min(config_.max_distance_m, std::sqrt(static_cast<double>(s)) * map_.resolution_m);
}

std::optional<Eigen::Vector2i> LikelihoodField::cell_of(double x_m, double y_m) const {
  const double c = std::cos(map_.origin.yaw_rad), s = std::sin(map_.origin.yaw_rad);
  const double dx = x_m - map_.origin.x_m, dy = y_m - map_.origin.y_m;
  const int col = static_cast<int>(std::floor((c * dx + s * dy) / map_.resolution_m));
  const int row = static_cast<int>(std::floor((-s * dx + c * dy) / map_.resolution_m));
  if (col < 0 || row < 0 || col >= map_.width || row >= map_.height) return std::nullopt;
  return Eigen::Vector2i(col, row);
}

Eigen::Vector2d LikelihoodField::map_point(double col, double row) const {
  const double c = std::cos(map_.origin.yaw_rad), s = std::sin(map_.origin.yaw_rad);
  const double u = col * map_.resolution_m, w = row * map_.resolution_m;
  return {map_.origin.x_m + c * u - s * w, map_.origin.y_m + s * u + c * w};
}

ScanEndpoints LikelihoodField::endpoints(const hal::LaserScan& scan, const hal::Pose2& T_base_laser) const {
  ScanEndpoints out;
  const int n = static_cast<int>(scan.ranges_m.size());
  if (n == 0 || !(scan.range_max_m > 0.0f)) return out;
  const int m = std::min(config_.max_beams, n);
  const double step = m > 1 ? static_cast<double>(n - 1) / (m - 1) : 0.0;
  const double c = std::cos(T_base_laser.yaw_rad), s = std::sin(T_base_laser.yaw_rad);
  for (int j = 0; j < m; ++j) {
    const auto k = static_cast<std::size_t>(std::lround(j * step));
    const float r = scan.ranges_m[k];
    // NaN fails every comparison and is skipped with the out-of-range ones.
    if (!(r >= scan.range_min_m && r < scan.range_max_m)) continue;
    const double a = scan.angle_min_rad + static_cast<double>(k) * scan.angle_increment_rad;
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    out.points_base_m.emplace_back(T_base_laser.x_m + c * lx - s * ly, T_base_laser.y_m + s * lx + c * ly);
  }
  // One log-likelihood per possible squared cell distance: the transform is
  // exact on the integer lattice, so a table replaces a log per beam and pose.
  const double z_max = scan.range_max_m;
  const double norm = config_.z_hit / (std::sqrt(2.0 * M_PI) * config_.sigma_hit_m);
  const double inv_2var = 1.0 / (2.0 * config_.sigma_hit_m * config_.sigma_hit_m);
  out.log_p_by_sq_cells.resize(far_sq_cells_ + 2);
  for (std::uint32_t q = 0; q <= far_sq_cells_ + 1; ++q) {
    const double d = q > far_sq_cells_
                         ? config_.max_distance_m
                         : std::min(config_.max_distance_m, std::sqrt(static_cast<double>(q)) * map_.resolution_m);
    out.log_p_by_sq_cells[q] = std::log(norm * std::exp(-d * d * inv_2var) + config_.z_rand / z_max);
  }
  return out;
}

double LikelihoodField::log_likelihood(const ScanEndpoints& scan, const hal::Pose2& T_map_base) const {
  if (scan.points_base_m.empty()) return 0.0;
  // Base frame -> grid coordinates (cells) as one 2D affine map per pose.
  const double yaw = T_map_base.yaw_rad - map_.origin.yaw_rad;
  const double inv_res = 1.0 / map_.resolution_m;
  const double c = std::cos(yaw) * inv_res, s = std::sin(yaw) * inv_res;
  const double oc = std::cos(map_.origin.yaw_rad), os = std::sin(map_.origin.yaw_rad);
  const double dx = T_map_base.x_m - map_.origin.x_m, dy = T_map_base.y_m - map_.origin.y_m;
  const double tx = (oc * dx + os * dy) * inv_res, ty = (-os * dx + oc * dy) * inv_res;
  const double far = scan.log_p_by_sq_cells.back();
  const std::uint32_t* sq = sq_cells_.data();
  double sum = 0.0;
  for (const Eigen::Vector2d& p : scan.points_base_m) {
    const double gx = tx + c * p.x() - s * p.y();
    const double gy = ty + s * p.x() + c * p.y();
    // Compare as doubles first: a far-off endpoint must not overflow the int cast.
    if (gx < 0.0 || gy < 0.0 || gx >= map_.width || gy >= map_.height) {
      sum += far;
      continue;
    }
    const auto col = static_cast<int>(gx), row = static_cast<int>(gy);
    sum += scan.log_p_by_sq_cells[sq[static_cast<std::size_t>(row) * map_.width + col]];
  }
  return sum;
}

}  // namespace aimbot::stack
