#include "aimbot/eval/navigation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>

#include <opencv2/imgproc.hpp>

#include "aimbot/hal/xoshiro.hpp"

namespace aimbot::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int cell_index(const hal::OccupancyGrid& g, const Eigen::Vector2d& p) {
  const int c = static_cast<int>(std::floor((p.x() - g.origin.x_m) / g.resolution_m));
  const int r = static_cast<int>(std::floor((p.y() - g.origin.y_m) / g.resolution_m));
  if (c < 0 || r < 0 || c >= g.width || r >= g.height) return -1;
  return r * g.width + c;
}

}  // namespace

TruthPaths::TruthPaths(const hal::OccupancyGrid& truth, double robot_radius_m) : grid_(truth), radius_m_(robot_radius_m) {
  clearance_m_.assign(static_cast<std::size_t>(truth.width) * static_cast<std::size_t>(truth.height), 0.0f);
  if (truth.width <= 0 || truth.height <= 0) return;
  cv::Mat free_mask(truth.height, truth.width, CV_8U);
  for (int r = 0; r < truth.height; ++r)
    for (int c = 0; c < truth.width; ++c) {
      const int v = truth.at(c, r);
      free_mask.at<std::uint8_t>(r, c) = (v >= 0 && v < 65) ? 255 : 0;
    }
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (int r = 0; r < truth.height; ++r)
    for (int c = 0; c < truth.width; ++c)
      clearance_m_[static_cast<std::size_t>(r * truth.width + c)] = dist.at<float>(r, c) * static_cast<float>(truth.resolution_m);
}

hal::OccupancyGrid TruthPaths::reachable_area(const Eigen::Vector2d& start, double reach_m) const {
  hal::OccupancyGrid area = grid_;
  std::fill(area.cells.begin(), area.cells.end(), std::int8_t{-1});
  const int s = cell_index(grid_, start);
  if (s < 0) return area;
  const std::vector<double>& field = field_from(s);
  const int w = grid_.width, h = grid_.height;
  const int k = static_cast<int>(std::ceil(reach_m / grid_.resolution_m));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const int v = grid_.at(c, r);
      if (v < 0 || v >= 65) continue;
      bool reached = false;
      for (int dr = -k; dr <= k && !reached; ++dr)
        for (int dc = -k; dc <= k && !reached; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= w || rr >= h || std::hypot(dc, dr) * grid_.resolution_m > reach_m) continue;
          reached = std::isfinite(field[static_cast<std::size_t>(rr * w + cc)]);
        }
      if (reached) area.at(c, r) = 0;
    }
  return area;
}

bool TruthPaths::free(const Eigen::Vector2d& p, double extra) const {
  const int i = cell_index(grid_, p);
  return i >= 0 && clearance_m_[static_cast<std::size_t>(i)] >= radius_m_ + extra;
}

const std::vector<double>& TruthPaths::field_from(int source) const {
  if (source == cached_source_) return cached_field_;
  cached_source_ = source;
  cached_field_.assign(clearance_m_.size(), kInf);
  // 16-neighbourhood: the 8 neighbours and the 8 knight moves.
  static const int kMoves[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                    {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  const int w = grid_.width, h = grid_.height;
  const float need = static_cast<float>(radius_m_);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cached_field_[static_cast<std::size_t>(source)] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > cached_field_[static_cast<std::size_t>(i)]) continue;
    const int c = i % w, r = i / w;
    for (const auto& m : kMoves) {
      const int cc = c + m[0], rr = r + m[1];
      if (cc < 0 || rr < 0 || cc >= w || rr >= h) continue;
      const int j = rr * w + cc;
      if (clearance_m_[static_cast<std::size_t>(j)] < need) continue;
      // A knight move crosses two cells: both must be free.
      if (std::abs(m[0]) + std::abs(m[1]) == 3) {
        const int mc = c + m[0] / 2, mr = r + m[1] / 2;
        const int k1 = mr * w + mc, k2 = (r + (m[1] - m[1] / 2)) * w + (c + (m[0] - m[0] / 2));
        if (clearance_m_[static_cast<std::size_t>(k1)] < need || clearance_m_[static_cast<std::size_t>(k2)] < need) continue;
      }
      const double nd = d + std::hypot(m[0], m[1]) * grid_.resolution_m;
      if (nd < cached_field_[static_cast<std::size_t>(j)]) {
        cached_field_[static_cast<std::size_t>(j)] = nd;
        open.push({nd, j});
      }
    }
  }
  return cached_field_;
}

double TruthPaths::distance_m(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  const int a = cell_index(grid_, from), b = cell_index(grid_, to);
  if (a < 0 || b < 0 || clearance_m_[static_cast<std::size_t>(a)] < radius_m_) return kInf;
  return field_from(a)[static_cast<std::size_t>(b)];
}

std::vector<hal::Pose2> TruthPaths::random_goals(const Eigen::Vector2d& start, int count, double extra, double min_leg_m,
                                                 std::uint64_t seed,
                                                 const std::function<bool(const Eigen::Vector2d&)>& excluded) const {
  std::vector<hal::Pose2> goals;
  if (!free(start)) return goals;
  hal::Xoshiro256 rng(seed);
  const double x0 = grid_.origin.x_m, y0 = grid_.origin.y_m;
  const double x1 = x0 + grid_.width * grid_.resolution_m, y1 = y0 + grid_.height * grid_.resolution_m;
  Eigen::Vector2d from = start;
  for (int tries = 0; static_cast<int>(goals.size()) < count && tries < 200 * count; ++tries) {
    const Eigen::Vector2d p(rng.uniform(x0, x1), rng.uniform(y0, y1));
    const double yaw = rng.uniform(-M_PI, M_PI);
    if (!free(p, extra) || (excluded && excluded(p))) continue;
    const double d = distance_m(from, p);
    if (!std::isfinite(d) || d < min_leg_m) continue;
    goals.push_back({p.x(), p.y(), yaw});
    from = p;
  }
  return goals;
}

void report_navigation(const std::vector<GoalOutcome>& outcomes, int recoveries, double driven_total_m, MetricsReport& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int reached = 0;
  double ratio_sum = 0, ratio_max = 0, tight_sum = 0, err_sum = 0, err_max = 0, yaw_max = 0, loc_max = 0, time = 0;
  std::map<std::string, int> failures;
  for (const GoalOutcome& o : outcomes) {
    time += o.time_s;
    loc_max = std::max(loc_max, o.localization_error_m);
    if (!o.reached) {
      ++failures[o.result];
      continue;
    }
    ++reached;
    const double ratio = o.shortest_m > 0.05 ? o.driven_m / o.shortest_m : 1.0;
    ratio_sum += ratio;
    tight_sum += o.shortest_tight_m > 0.05 ? o.driven_m / o.shortest_tight_m : 1.0;
    ratio_max = std::max(ratio_max, ratio);
    err_sum += o.position_error_m;
    err_max = std::max(err_max, o.position_error_m);
    yaw_max = std::max(yaw_max, o.yaw_error_rad);
  }
  r.set("goals", static_cast<double>(outcomes.size()));
  r.set("goals_reached", reached);
  r.set("goal_reach_rate", outcomes.empty() ? nan : static_cast<double>(reached) / static_cast<double>(outcomes.size()));
  r.set("path_length_ratio", reached ? ratio_sum / reached : nan);
  r.set("path_length_ratio_max", reached ? ratio_max : nan);
  r.set("path_length_ratio_tight", reached ? tight_sum / reached : nan);
  r.set("goal_pose_error_m", reached ? err_sum / reached : nan);
  r.set("goal_pose_error_max_m", reached ? err_max : nan);
  r.set("goal_yaw_error_max_deg", reached ? yaw_max * 180.0 / M_PI : nan);
  r.set("goal_localization_error_max_m", outcomes.empty() ? nan : loc_max);
  r.set("recoveries", recoveries);
  r.set("recoveries_per_km", driven_total_m > 1.0 ? 1000.0 * recoveries / driven_total_m : nan);
  r.set("nav_driven_m", driven_total_m);
  r.set("nav_time_s", time);
  for (const auto& [kind, n] : failures) r.set("nav_failure_" + kind, n);
}

}  // namespace aimbot::eval
