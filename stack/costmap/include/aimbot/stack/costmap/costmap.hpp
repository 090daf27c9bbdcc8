// A 2D cost grid (ROS costmap_2d / Nav2 convention) and its frame.
//
// Cell (col, row) covers [origin.x + col * res, origin.x + (col + 1) * res) in
// x and likewise row in y (hal::OccupancyGrid's layout: row 0 is the lowest y).
// Costs: 0 free; 1..252 near an obstacle (decaying with distance); 253 the
// footprint centred here touches an obstacle (inscribed); 254 an obstacle in
// the cell (lethal); 255 unknown. A state is valid for the robot's centre iff
// its cost is below kInscribedObstacle (unknown cells: see the planner's
// allow_unknown).
// Units: metres. The frame (map or odom) is the owner's; nothing here knows it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack::costmap {

inline constexpr std::uint8_t kFreeSpace = 0;
inline constexpr std::uint8_t kMaxNonObstacle = 252;
inline constexpr std::uint8_t kInscribedObstacle = 253;
inline constexpr std::uint8_t kLethalObstacle = 254;
inline constexpr std::uint8_t kNoInformation = 255;

struct GridFrame {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // lower-left corner of cell (0, 0)

  bool contains(int col, int row) const { return col >= 0 && row >= 0 && col < width && row < height; }
  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col); }
  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  // The cell containing p (floor), whether or not it is inside the grid.
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p_m) const;
  Eigen::Vector2d center_of(int col, int row) const;
  bool operator==(const GridFrame& o) const;
};

class Costmap {
 public:
  Costmap() = default;
  Costmap(const GridFrame& frame, std::uint8_t fill);

  const GridFrame& frame() const { return frame_; }
  std::uint8_t at(int col, int row) const { return cells_[frame_.index(col, row)]; }
  std::uint8_t& at(int col, int row) { return cells_[frame_.index(col, row)]; }
  // kNoInformation outside the grid.
  std::uint8_t cost_at(const Eigen::Vector2d& p_m) const;
  const std::vector<std::uint8_t>& cells() const { return cells_; }
  std::vector<std::uint8_t>& cells() { return cells_; }
  bool empty() const { return cells_.empty(); }

 private:
  GridFrame frame_;
  std::vector<std::uint8_t> cells_;
};

// Where the robot may stand nearest to p_m on an inflated costmap: p_m
// itself when its cost is below kInscribedObstacle, else the nearest cell
// centre within max_m whose cost is at most max_cost (known and clear of
// obstacles by a margin); nullopt when there is none.
std::optional<Eigen::Vector2d> nearest_standable(const Costmap& inflated, const Eigen::Vector2d& p_m, double max_m, std::uint8_t max_cost);

// A saved or SLAM map as lethal / free / unknown costs: occupancy >=
// occupied_threshold (percent) lethal, < free_threshold free, else (and -1)
// unknown. The frame is the grid's (its origin's yaw must be 0; LogicError
// otherwise).
Costmap costmap_from_occupancy(const hal::OccupancyGrid& grid, int occupied_threshold = 65, int free_threshold = 25);

}  // namespace aimbot::stack::costmap
