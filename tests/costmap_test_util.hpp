// Helpers shared by the costmap tests.
#pragma once

#include <Eigen/Core>

#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::costmap::test {

inline GridFrame frame_of(int w, int h, double res, Eigen::Vector2d origin = Eigen::Vector2d::Zero()) {
  GridFrame f;
  f.width = w;
  f.height = h;
  f.resolution_m = res;
  f.origin_m = origin;
  return f;
}

}  // namespace aimbot::stack::costmap::test
