// Path lengths between goals through free space: 8-connected grid Dijkstra
// (steps 1 and sqrt 2 cells) over the coverage grid's traversable cells,
// i.e. the binarized map inflated by the robot radius.
//
// Contract: metres; +inf between goals in different components. A goal off
// the reachable space is snapped to the nearest reachable cell within
// snap_radius_m (else it is unreachable from everything).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/planning/coverage_grid.hpp"

namespace aimbot::stack::planning {

using DistanceMatrix = std::vector<std::vector<double>>;

DistanceMatrix path_distances(const CoverageGrid& grid, const std::vector<Eigen::Vector2d>& goals,
                              double snap_radius_m = 0.5);

// The cell path from a to b (map-frame cell centres), empty if none. For
// drawing; the tour itself only needs the distances.
std::vector<Eigen::Vector2d> grid_path(const CoverageGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                       double snap_radius_m = 0.5);

}  // namespace aimbot::stack::planning
