// Occupancy map accuracy against a ground-truth grid.
#pragma once

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

// Intersection over union of the known cells: a ground-truth cell that is
// known (free or occupied) counts in the union, and in the intersection when
// the estimate, looked up at T_truth_est^-1 * (cell centre), agrees with it.
// An occupied truth cell agrees with an occupied estimate within
// `occupied_tolerance_cells` (walls are one or two cells thick and a cell of
// offset is not a mapping error). Estimate cells that are known where the
// truth is unknown (outside the building, within the truth grid) also join
// the union.
double map_iou(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& estimate, const Eigen::Isometry3d& T_truth_est,
               int occupied_tolerance_cells = 1);

}  // namespace aimbot::eval
