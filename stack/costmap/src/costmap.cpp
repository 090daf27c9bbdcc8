// GridFrame, Costmap and the static layer from an occupancy grid.
#include "aimbot/stack/costmap/costmap.hpp"

#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::costmap {

Eigen::Vector2i GridFrame::cell_of(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2d c = (p_m - origin_m) / resolution_m;
  return {static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))};
}

Eigen::Vector2d GridFrame::center_of(int col, int row) const {
  return origin_m + resolution_m * Eigen::Vector2d(col + 0.5, row + 0.5);
}

bool GridFrame::operator==(const GridFrame& o) const {
  // Exact: frames are built from the same numbers or differ on purpose.
  return width == o.width && height == o.height && resolution_m == o.resolution_m && origin_m == o.origin_m;
}

Costmap::Costmap(const GridFrame& frame, std::uint8_t fill) : frame_(frame) {
  AIMBOT_CHECK(frame.width >= 0 && frame.height >= 0 && frame.resolution_m > 0.0, "costmap frame must be non-negative with resolution > 0");
  cells_.assign(frame.size(), fill);
}

std::uint8_t Costmap::cost_at(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2i c = frame_.cell_of(p_m);
  return frame_.contains(c.x(), c.y()) ? at(c.x(), c.y()) : kNoInformation;
}

Costmap costmap_from_occupancy(const hal::OccupancyGrid& grid, int occupied_threshold, int free_threshold) {
  AIMBOT_CHECK(std::abs(grid.origin.yaw_rad) < 1e-9, "occupancy grid origin must have yaw 0");
  AIMBOT_CHECK(grid.cells.size() == static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height),
               "occupancy grid cells must be width * height");
  GridFrame frame;
  frame.width = grid.width;
  frame.height = grid.height;
  frame.resolution_m = grid.resolution_m;
  frame.origin_m = Eigen::Vector2d(grid.origin.x_m, grid.origin.y_m);
  Costmap out(frame, kNoInformation);
  auto& cells = out.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int v = grid.cells[i];
    if (v < 0) continue;  // -1: unknown
    if (v >= occupied_threshold) cells[i] = kLethalObstacle;
    else if (v < free_threshold) cells[i] = kFreeSpace;
  }
  return out;
}

std::optional<Eigen::Vector2d> nearest_standable(const Costmap& inflated, const Eigen::Vector2d& p_m, double max_m, std::uint8_t max_cost) {
  if (inflated.cost_at(p_m) < kInscribedObstacle) return p_m;
  const GridFrame& f = inflated.frame();
  const Eigen::Vector2i c = f.cell_of(p_m);
  const int r = static_cast<int>(std::ceil(max_m / f.resolution_m));
  std::optional<Eigen::Vector2d> best;
  double best_d2 = max_m * max_m;
  for (int row = c.y() - r; row <= c.y() + r; ++row)
    for (int col = c.x() - r; col <= c.x() + r; ++col) {
      if (!f.contains(col, row) || inflated.at(col, row) > max_cost) continue;
      const Eigen::Vector2d q = f.center_of(col, row);
      const double d2 = (q - p_m).squaredNorm();
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = q;
      }
    }
  return best;
}

}  // namespace aimbot::stack::costmap
