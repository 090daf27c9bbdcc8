// Frontiers: the borders between known free space and unknown space on the
// robot's map (B. Yamauchi, "A frontier-based approach for autonomous
// exploration", CIRA 1997), and how far the robot must drive to each.
//
// Both functions work on costmaps of one frame (the global costmap's):
// `known` is its static layer (kFreeSpace / kLethalObstacle /
// kNoInformation), `inflated` the inflated combination the planner uses.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::exploration {

// The column and row of cell index i of `f`.
inline Eigen::Vector2i cell_of_index(const costmap::GridFrame& f, std::uint32_t i) {
  const auto w = static_cast<std::uint32_t>(f.width);
  return {static_cast<int>(i % w), static_cast<int>(i / w)};
}

inline Eigen::Vector2d centre_of_index(const costmap::GridFrame& f, std::uint32_t i) {
  const Eigen::Vector2i c = cell_of_index(f, i);
  return f.center_of(c.x(), c.y());
}

struct Frontier {
  std::vector<std::uint32_t> cells;          // indices into the frame
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  double length_m = 0.0;                     // cells x resolution
};

// Free cells with a 4-neighbour of no information, grouped by
// 8-connectivity; groups shorter than min_length_m are dropped (a single
// unknown cell in a seen room is no place to go).
//
// Only unknown space at least min_unknown_width_m wide counts (a
// morphological opening of the unknown cells by a disc of that diameter):
// the unseen inside of a wall or a pillar, a sliver between a wall's two
// faces, is unknown for ever and no place to explore, while a room, a
// corridor or a doorway not yet seen is wider. Cells beyond the grid's edge
// are unknown and count as wide.
std::vector<Frontier> find_frontiers(const costmap::Costmap& known, double min_length_m, double min_unknown_width_m = 0.0);

// The unknown cells of `known` that lie in unknown space at least
// min_unknown_width_m wide (1), the others 0; every unknown cell at 0 m.
std::vector<std::uint8_t> wide_unknown(const costmap::Costmap& known, double min_unknown_width_m);

// Path length (m) from `start_m` to every cell over cells the robot's centre
// may occupy (inflated cost below kInscribedObstacle, known or not per
// `through_unknown`), 8-connected; infinity where unreachable. A start
// inside the inscribed band may leave it (the robot stands where it stands).
std::vector<float> path_distances(const costmap::Costmap& inflated, const Eigen::Vector2d& start_m, bool through_unknown);

}  // namespace aimbot::stack::exploration
