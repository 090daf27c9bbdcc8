// Paths for the controller: a polyline of base positions, and the small
// geometry the controller needs on it (nearest point, look-ahead point,
// arc length). Frames are the caller's (the controller works in odom).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack::navigation {

using Path = std::vector<Eigen::Vector2d>;

struct PathPoint {
  std::size_t segment = 0;  // index of the segment's first vertex
  double t = 0.0;           // 0..1 along it
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double distance_m = 0.0;  // from the query point
};

// The nearest point of path[from .. to) (to clipped to the path) to p.
// An empty or one-point path gives that point (or p itself when empty).
PathPoint nearest_on_path(const Path& path, const Eigen::Vector2d& p, std::size_t from = 0, std::size_t to = static_cast<std::size_t>(-1));

// The point `distance_m` further along the path from `start` (the end when
// the path is shorter).
Eigen::Vector2d point_along(const Path& path, const PathPoint& start, double distance_m);

// Remaining length from `start` to the end.
double length_from(const Path& path, const PathPoint& start);

double path_length(const Path& path);

// The path with every vertex mapped by a planar rigid transform (T_to_from).
Path transformed(const Path& path, const hal::Pose2& T_to_from);

// Vertices spaced at most max_step_m apart (segments split evenly).
Path densified(const Path& path, double max_step_m);

}  // namespace aimbot::stack::navigation
