// Goal generation as the original robot did it (MPGG): cells whose wall
// distance lies in [min, max] are kept; the map is partitioned into blocks;
// a block with a kept cell yields its kept cell nearest the block centre,
// if that is at least min_goal_spacing_m from every goal placed so far
// (blocks visited row by row from the map's lower-left corner).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/planning/prepared_map.hpp"

namespace aimbot::stack::planning {

struct BandGoalConfig {
  double min_wall_distance_m = 0.8;
  double max_wall_distance_m = 0.85;
  double block_width_m = 0.625;   // u
  double block_height_m = 0.625;  // v
  double min_goal_spacing_m = 0.884;
};

// Goal positions, map frame, metres. Empty when no cell is in the band.
std::vector<Eigen::Vector2d> generate_band_goals(const PreparedMap& map, const BandGoalConfig& config);

}  // namespace aimbot::stack::planning
