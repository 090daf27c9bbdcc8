// The rooms of a building, found by the judge from the true free area (for
// the report's coverage per room), by morphology: the free area eroded by
// `door_half_width_m` comes apart at the doors; its connected parts of at
// least `min_room_m2` are the rooms, numbered from the bottom-left; every
// other free cell then joins the room it is nearest to through free space
// (grown back breadth first). A door wider than twice the erosion joins two
// rooms into one. Frames: the grid's.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

struct RoomLabels {
  hal::OccupancyGrid grid;                // geometry only (cells unused)
  std::vector<int> label;                 // per cell, row-major; -1 not in a room
  std::vector<Eigen::Vector2d> centre_m;  // per room: the centroid of its cells
  int rooms() const { return static_cast<int>(centre_m.size()); }
  // The room at a point, or -1 (outside the grid or in no room).
  int at(const Eigen::Vector2d& p_m) const;
};

// `free_area`: cells of value 0 are free (TruthPaths::reachable_area).
RoomLabels segment_rooms(const hal::OccupancyGrid& free_area, double door_half_width_m = 0.5, double min_room_m2 = 1.0);

}  // namespace aimbot::eval
