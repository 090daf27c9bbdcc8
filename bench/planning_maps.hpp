// Synthetic office maps for the planning benchmark (seeded, deterministic).
//
// At res m/pixel, a W x H m map: unknown (-1) outside the building; a
// building 0.5 m in from the map's edge with 0.15 m outer walls; one corridor
// 2 m wide along the long (y) axis; on each side of it rooms 3-5 m long
// (random) behind 0.1 m walls, each with a 0.9 m door to the corridor at a
// random place; one room on the west side doubled into a hall with a
// free-standing 1.5 x 1.0 m wall block (an island) in its middle; 0-2 pieces
// of furniture (0.4-1.2 m boxes) per room, kept 0.7 m clear of the door;
// noise as from a real SLAM map: 0.5 % of the free cells unknown, 0.2 % of
// the outside cells free. The median filter removes the noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "aimbot/hal/types.hpp"
#include "aimbot/hal/xoshiro.hpp"

namespace aimbot::bench {

inline hal::OccupancyGrid office_map(double width_m, double height_m, double res_m, std::uint64_t seed) {
  hal::OccupancyGrid g;
  g.width = static_cast<int>(std::lround(width_m / res_m));
  g.height = static_cast<int>(std::lround(height_m / res_m));
  g.resolution_m = res_m;
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, -1);
  hal::Xoshiro256 rng(seed);
  auto fill = [&](double x0, double y0, double x1, double y1, std::int8_t v) {
    const int c0 = std::max(0, static_cast<int>(std::floor(x0 / res_m))), c1 = std::min(g.width, static_cast<int>(std::ceil(x1 / res_m)));
    const int r0 = std::max(0, static_cast<int>(std::floor(y0 / res_m))), r1 = std::min(g.height, static_cast<int>(std::ceil(y1 / res_m)));
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c) g.at(c, r) = v;
  };
  const double x0 = 0.5, y0 = 0.5, x1 = width_m - 0.5, y1 = height_m - 0.5, t = 0.15, iw = 0.1;
  fill(x0 - t, y0 - t, x1 + t, y1 + t, 100);
  fill(x0, y0, x1, y1, 0);
  const double cx = 0.5 * (x0 + x1);
  const double corr0 = cx - 1.0, corr1 = cx + 1.0;
  // Corridor walls, then rooms along each side.
  fill(corr0 - iw, y0, corr0, y1, 100);
  fill(corr1, y0, corr1 + iw, y1, 100);
  bool hall_done = false;
  for (int side = 0; side < 2; ++side) {
    const double rx0 = side ? corr1 + iw : x0, rx1 = side ? x1 : corr0 - iw;
    double y = y0;
    while (y < y1 - 1.0) {
      double len = rng.uniform(3.0, 5.0);
      const bool hall = !side && !hall_done && y > 0.3 * (y1 - y0);
      if (hall) len *= 2.0, hall_done = true;
      double ye = std::min(y1, y + len);
      if (y1 - ye < 2.5) ye = y1;  // no sliver room at the end
      if (ye < y1) fill(rx0, ye, rx1, ye + iw, 100);
      // Door in the corridor wall.
      const double door = rng.uniform(y + 0.6, std::max(y + 0.7, ye - 1.5));
      const double wx0 = side ? corr1 : corr0 - iw, wx1 = side ? corr1 + iw : corr0;
      fill(wx0, door, wx1, door + 0.9, 0);
      if (hall) {
        const double mx = 0.5 * (rx0 + rx1), my = 0.5 * (y + ye);
        fill(mx - 0.75, my - 0.5, mx + 0.75, my + 0.5, 100);  // the island
      }
      const int pieces = static_cast<int>(rng.below(3));
      for (int k = 0; k < pieces; ++k) {
        const double w = rng.uniform(0.4, 1.2), h = rng.uniform(0.4, 1.2);
        const double fx = rng.uniform(rx0, std::max(rx0, rx1 - w)), fy = rng.uniform(y + iw, std::max(y + iw, ye - h));
        const double door_x = side ? rx0 : rx1;
        if (std::abs(fx + 0.5 * w - door_x) < 0.7 + 0.5 * w && fy < door + 1.6 && fy + h > door - 0.7) continue;
        fill(fx, fy, fx + w, fy + h, 100);
      }
      y = ye + iw;
    }
  }
  for (auto& v : g.cells) {
    const double u = rng.uniform();
    if (v == 0 && u < 0.005) v = -1;
    else if (v == -1 && u < 0.002) v = 0;
  }
  return g;
}

}  // namespace aimbot::bench
