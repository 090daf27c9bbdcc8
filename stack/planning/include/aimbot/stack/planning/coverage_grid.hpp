// A coarse copy of the prepared map for visibility: wall cells (obstacle
// cells next to free space), the robot's reachable free space, and 2D ray
// casting of what a camera at a position could see.
//
// Contract: resolution_m >= the prepared map's; a coarse cell is an obstacle
// if any fine cell in it is (thin walls survive), reachable if its centre's
// fine cell is free with wall distance >= the inflation radius and it is
// 8-connected to the seed. Distances are metres, angles radians, map frame.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/planning/prepared_map.hpp"

namespace aimbot::stack::planning {

struct CoverageGrid {
  int width = 0, height = 0;
  double resolution_m = 0.1;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> obstacle;   // 1 obstacle
  std::vector<std::uint8_t> traversable;  // free and clear of the inflation radius
  std::vector<std::uint8_t> reachable;  // traversable and connected to the seed
  std::vector<int> wall_id;             // -1, or index into walls
  std::vector<int> walls;               // cell indices of wall cells
  std::vector<Eigen::Vector2d> wall_normal;  // unit, pointing into free space
  int traversable_components = 0;       // 8-connected components of traversable space
  std::vector<int> component_cells;     // size of each component, in cells
  int reachable_component = -1;         // the seed's (or the largest) component

  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * width + c; }
  Eigen::Vector2d center(std::size_t i) const {
    return origin_m + resolution_m * Eigen::Vector2d(static_cast<double>(i % width) + 0.5, static_cast<double>(i / width) + 0.5);
  }
  // false when p is outside the grid.
  bool cell_of(const Eigen::Vector2d& p, int* c, int* r) const {
    return grid_cell_of(origin_m, resolution_m, width, height, p, c, r);
  }
};

// seed: a position in the robot's free space (nullopt: the largest component).
CoverageGrid make_coverage_grid(const PreparedMap& map, double resolution_m, double inflation_radius_m,
                                const std::optional<Eigen::Vector2d>& seed);

struct SeenWall {
  int wall = 0;         // index into CoverageGrid::walls
  float distance_m = 0; // horizontal, from the viewpoint
  float bearing_rad = 0;
};

// Wall cells hit by rays every angle_step_rad from `eye` whose distance lies
// in [min_range_m, max_range_m] (nearer walls occlude but are not reported
// when below min_range_m) and whose normal is within max_incidence_rad of
// the direction to the eye (a wall seen more obliquely occludes but is not
// reported: a depth camera samples it too sparsely). Each wall at most once,
// nearest hit kept.
std::vector<SeenWall> visible_walls(const CoverageGrid& grid, const Eigen::Vector2d& eye, double min_range_m,
                                    double max_range_m, double angle_step_rad, double max_incidence_rad = M_PI);

}  // namespace aimbot::stack::planning
