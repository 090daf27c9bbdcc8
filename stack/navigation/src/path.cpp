#include "aimbot/stack/navigation/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aimbot::stack::navigation {

PathPoint nearest_on_path(const Path& path, const Eigen::Vector2d& p, std::size_t from, std::size_t to) {
  PathPoint best;
  if (path.empty()) {
    best.point = p;
    return best;
  }
  if (path.size() == 1) {
    best.point = path[0];
    best.distance_m = (p - path[0]).norm();
    return best;
  }
  to = std::min(to, path.size() - 1);
  from = std::min(from, path.size() - 2);
  best.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < std::max(to, from + 1); ++i) {
    const Eigen::Vector2d a = path[i], d = path[i + 1] - path[i];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * d;
    const double dist = (p - q).norm();
    if (dist < best.distance_m) best = {i, t, q, dist};
  }
  return best;
}

Eigen::Vector2d point_along(const Path& path, const PathPoint& start, double distance_m) {
  if (path.size() < 2) return path.empty() ? start.point : path.back();
  Eigen::Vector2d at = start.point;
  double left = distance_m;
  for (std::size_t i = start.segment; i + 1 < path.size(); ++i) {
    const double step = (path[i + 1] - at).norm();
    if (step >= left && step > 0.0) return at + (path[i + 1] - at) * (left / step);
    left -= step;
    at = path[i + 1];
  }
  return path.back();
}

double length_from(const Path& path, const PathPoint& start) {
  if (path.size() < 2) return path.empty() ? 0.0 : (path.back() - start.point).norm();
  double len = (path[std::min(start.segment + 1, path.size() - 1)] - start.point).norm();
  for (std::size_t i = start.segment + 1; i + 1 < path.size(); ++i) len += (path[i + 1] - path[i]).norm();
  return len;
}

double path_length(const Path& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

Path transformed(const Path& path, const hal::Pose2& T) {
  const double c = std::cos(T.yaw_rad), s = std::sin(T.yaw_rad);
  Path out;
  out.reserve(path.size());
  for (const Eigen::Vector2d& p : path) out.emplace_back(T.x_m + c * p.x() - s * p.y(), T.y_m + s * p.x() + c * p.y());
  return out;
}

Path densified(const Path& path, double max_step_m) {
  Path out;
  if (path.empty()) return out;
  out.push_back(path[0]);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / max_step_m)));
    for (int k = 1; k <= n; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / n));
  }
  return out;
}

}  // namespace aimbot::stack::navigation
