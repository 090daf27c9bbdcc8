#include "aimbot/eval/map_metrics.hpp"

#include <cmath>

namespace aimbot::eval {
namespace {

int lookup(const hal::OccupancyGrid& g, const Eigen::Vector2d& p, int dc = 0, int dr = 0) {
  const int c = static_cast<int>(std::floor((p.x() - g.origin.x_m) / g.resolution_m)) + dc;
  const int r = static_cast<int>(std::floor((p.y() - g.origin.y_m) / g.resolution_m)) + dr;
  if (c < 0 || r < 0 || c >= g.width || r >= g.height) return -1;
  return g.at(c, r);
}

int label(int v) { return v < 0 ? -1 : (v >= 65 ? 100 : (v <= 25 ? 0 : -1)); }

}  // namespace

double map_iou(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& est, const Eigen::Isometry3d& T_truth_est,
               int tol, const std::vector<std::uint8_t>* observable) {
  // Grid origins are planar poses with yaw 0 in our writers; origin yaw is ignored.
  const Eigen::Isometry3d T_est_truth = T_truth_est.inverse();
  double inter = 0, uni = 0;
  for (int r = 0; r < truth.height; ++r)
    for (int c = 0; c < truth.width; ++c) {
      if (observable && !(*observable)[static_cast<std::size_t>(r) * truth.width + c]) continue;
      const int t = label(truth.at(c, r));
      const Eigen::Vector3d p_truth(truth.origin.x_m + (c + 0.5) * truth.resolution_m,
                                    truth.origin.y_m + (r + 0.5) * truth.resolution_m, 0.0);
      const Eigen::Vector2d p_est = (T_est_truth * p_truth).head<2>();
      const int e = label(lookup(est, p_est));
      if (t < 0 && e < 0) continue;
      uni += 1;
      if (t < 0 || e < 0) continue;
      bool agree = t == e;
      if (!agree && t == 100)
        for (int dr = -tol; dr <= tol && !agree; ++dr)
          for (int dc = -tol; dc <= tol && !agree; ++dc) agree = label(lookup(est, p_est, dc, dr)) == 100;
      if (agree) inter += 1;
    }
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<std::uint8_t> observable_cells(const hal::OccupancyGrid& truth, const std::vector<hal::StampedPose>& poses,
                                           const Eigen::Isometry3d& T_base_sensor, double range_m, double fov_rad,
                                           double step_rad) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(truth.width) * truth.height, 0);
  const double res = truth.resolution_m;
  for (const hal::StampedPose& p : poses) {
    const Eigen::Isometry3d T = p.T * T_base_sensor;
    const Eigen::Vector2d o = T.translation().head<2>();
    const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
    for (double a = -0.5 * fov_rad; a <= 0.5 * fov_rad + 1e-9; a += step_rad) {
      const Eigen::Vector2d d(std::cos(yaw + a), std::sin(yaw + a));
      // Half-cell steps: dense enough at 5 cm cells for a coverage mask.
      for (double t = 0.0; t <= range_m; t += 0.5 * res) {
        const Eigen::Vector2d q = o + t * d;
        const int c = static_cast<int>(std::floor((q.x() - truth.origin.x_m) / res));
        const int r = static_cast<int>(std::floor((q.y() - truth.origin.y_m) / res));
        if (c < 0 || r < 0 || c >= truth.width || r >= truth.height) break;
        seen[static_cast<std::size_t>(r) * truth.width + c] = 1;
        if (truth.at(c, r) >= 65) break;
      }
    }
  }
  return seen;
}

}  // namespace aimbot::eval

namespace aimbot::eval {

double explored_fraction(const hal::OccupancyGrid& area, const hal::OccupancyGrid& est, const Eigen::Isometry3d& T_truth_est) {
  const Eigen::Isometry3d T_est_truth = T_truth_est.inverse();
  double known = 0, total = 0;
  for (int r = 0; r < area.height; ++r)
    for (int c = 0; c < area.width; ++c) {
      if (area.at(c, r) != 0) continue;
      total += 1;
      const Eigen::Vector3d p(area.origin.x_m + (c + 0.5) * area.resolution_m, area.origin.y_m + (r + 0.5) * area.resolution_m, 0.0);
      if (label(lookup(est, (T_est_truth * p).head<2>())) >= 0) known += 1;
    }
  return total > 0 ? known / total : std::nan("");
}

std::vector<std::array<std::uint8_t, 3>> map_comparison_rgb(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& est,
                                                            const Eigen::Isometry3d& T_truth_est) {
  using C = MapComparisonColours;
  std::vector<std::array<std::uint8_t, 3>> rgb(est.cells.size(), C::kUnknown);
  const auto near = [](const hal::OccupancyGrid& g, const Eigen::Vector2d& p, int want) {
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (label(lookup(g, p, dc, dr)) == want) return true;
    return false;
  };
  for (int r = 0; r < est.height; ++r)
    for (int c = 0; c < est.width; ++c) {
      const Eigen::Vector3d p_est(est.origin.x_m + (c + 0.5) * est.resolution_m, est.origin.y_m + (r + 0.5) * est.resolution_m, 0.0);
      const Eigen::Vector2d p_truth = (T_truth_est * p_est).head<2>();
      const int e = label(est.at(c, r)), t = label(lookup(truth, p_truth));
      auto& out = rgb[static_cast<std::size_t>(r) * est.width + c];
      if (e == 100)
        out = near(truth, p_truth, 100) ? C::kWall : C::kFalseWall;
      else if (e == 0)
        out = t == 100 && !near(est, p_est.head<2>(), 100) ? C::kMissedWall : C::kFree;
      else if (t == 0)
        out = C::kUnexplored;  // (an unknown true wall, e.g. inside a cabinet, stays grey)
    }
  return rgb;
}

}  // namespace aimbot::eval
