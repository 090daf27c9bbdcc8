// The map as the planner sees it: cropped, median-filtered, binarized, with
// the Euclidean distance of every cell to the nearest obstacle.
//
// Contract: input is a hal::OccupancyGrid (nav_msgs layout, -1 unknown,
// 0..100 occupancy). The grid's origin yaw is ignored (maps from map_server
// and our SLAM have yaw 0). Unknown cells count as obstacles. All distances
// are metres; positions are map-frame metres (cell centres).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack::planning {

struct MapFilterConfig {
  // Crop region, map frame, metres. width/height <= 0: up to the map's edge.
  double crop_x_m = 0.0, crop_y_m = 0.0, crop_width_m = 0.0, crop_height_m = 0.0;
  bool crop = false;               // false: the whole map
  double median_filter_m = 0.5;    // square p x p kernel side; < 2 cells: off
  int occupied_threshold = 50;     // cell value >= this is an obstacle
  // The original robot median-filtered the whole map, which erases walls
  // thinner than half the kernel. true (default): the median only cleans the
  // free/unknown speckle; every cell seen occupied stays an obstacle.
  bool keep_seen_obstacles = true;
};

// The cell (column c, row r) holding p, for a grid of width x height cells
// of resolution_m whose cell (0,0) has its lower-left corner at origin_m;
// false when p is outside. Shared by PreparedMap and CoverageGrid.
inline bool grid_cell_of(const Eigen::Vector2d& origin_m, double resolution_m, int width, int height,
                         const Eigen::Vector2d& p, int* c, int* r) {
  if (width <= 0) return false;
  const Eigen::Vector2d q = (p - origin_m) / resolution_m;
  const int cc = static_cast<int>(std::floor(q.x())), rr = static_cast<int>(std::floor(q.y()));
  if (cc < 0 || rr < 0 || cc >= width || rr >= height) return false;
  *c = cc;
  *r = rr;
  return true;
}

struct PreparedMap {
  int width = 0, height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // lower-left corner of cell (0,0)
  std::vector<std::uint8_t> free;       // 1 free, 0 obstacle (or unknown)
  std::vector<float> wall_distance_m;   // to the nearest obstacle cell, 0 on obstacles
  int free_cells = 0;

  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * width + c; }
  Eigen::Vector2d center(int c, int r) const {
    return origin_m + resolution_m * Eigen::Vector2d(c + 0.5, r + 0.5);
  }
  // false when p is outside the map.
  bool cell_of(const Eigen::Vector2d& p, int* c, int* r) const {
    return grid_cell_of(origin_m, resolution_m, width, height, p, c, r);
  }
};

// Crops, filters, binarizes and distance-transforms `grid` (OpenCV
// distanceTransform DIST_L2 / DIST_MASK_PRECISE inside; the median is a
// majority vote over the binary image, identical to cv::medianBlur with
// BORDER_REPLICATE, counted with an integral image).
// An empty grid or an empty crop gives a PreparedMap with width 0.
PreparedMap prepare_map(const hal::OccupancyGrid& grid, const MapFilterConfig& config);
// The same into `out`, reusing its buffers (for replanning in a loop).
void prepare_map(const hal::OccupancyGrid& grid, const MapFilterConfig& config, PreparedMap& out);

}  // namespace aimbot::stack::planning
