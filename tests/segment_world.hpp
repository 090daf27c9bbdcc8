// Worlds of line segments and a 270 degree LiDAR raycast in them, for the
// SLAM tests (not an interface).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::test {

struct Segment {
  Eigen::Vector2d a, b;
};

// The four sides of the axis-aligned box [x0, x1] x [y0, y1].
inline void add_box(std::vector<Segment>& w, double x0, double y0, double x1, double y1) {
  w.push_back({{x0, y0}, {x1, y0}});
  w.push_back({{x1, y0}, {x1, y1}});
  w.push_back({{x1, y1}, {x0, y1}});
  w.push_back({{x0, y1}, {x0, y0}});
}

// Distance along the unit direction `d` from `o` to the first segment hit;
// +inf when none is.
inline double first_hit(const std::vector<Segment>& w, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  double best = INFINITY;
  for (const Segment& g : w) {
    const Eigen::Vector2d e = g.b - g.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d q = g.a - o;
    const double t = (q.x() * e.y() - q.y() * e.x()) / den;
    const double u = (q.x() * d.y() - q.y() * d.x()) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

// 541 beams over 270 degrees, 20 m range; no return: +inf.
inline hal::LaserScan scan_at(const std::vector<Segment>& w, const hal::Pose2& T_world_laser, double stamp) {
  hal::LaserScan s;
  s.stamp = stamp;
  s.angle_min_rad = static_cast<float>(-0.75 * M_PI);
  s.angle_increment_rad = static_cast<float>(M_PI / 360.0);
  s.angle_max_rad = s.angle_min_rad + 540 * s.angle_increment_rad;
  s.range_min_m = 0.05f;
  s.range_max_m = 20.0f;
  const Eigen::Vector2d o(T_world_laser.x_m, T_world_laser.y_m);
  for (int i = 0; i <= 540; ++i) {
    const double a = T_world_laser.yaw_rad + s.angle_min_rad + i * s.angle_increment_rad;
    const double best = first_hit(w, o, Eigen::Vector2d(std::cos(a), std::sin(a)));
    s.ranges_m.push_back(best < 20.0 ? static_cast<float>(best) : INFINITY);
  }
  return s;
}

}  // namespace aimbot::test
