// Small occupancy maps for the planning tests.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::test {

// A w x h m map at res: unknown outside, free rooms given as [x0, y0, x1, y1]
// rectangles, everything else occupied within a 0.2 m frame.
inline hal::OccupancyGrid rooms_map(double w, double h, double res, const std::vector<std::array<double, 4>>& rooms) {
  hal::OccupancyGrid g;
  g.width = static_cast<int>(std::lround(w / res));
  g.height = static_cast<int>(std::lround(h / res));
  g.resolution_m = res;
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 100);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const double x = (c + 0.5) * res, y = (r + 0.5) * res;
      if (x < 0.1 || y < 0.1 || x > w - 0.1 || y > h - 0.1) g.at(c, r) = -1;
      for (const auto& q : rooms)
        if (x > q[0] && x < q[2] && y > q[1] && y < q[3]) g.at(c, r) = 0;
    }
  return g;
}

}  // namespace aimbot::test
