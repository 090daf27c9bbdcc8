// Occupancy map accuracy against a ground-truth grid.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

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
// `observable` (optional, truth-sized, non-zero = counted) restricts the
// comparison to cells a sensor on the driven path could have seen.
double map_iou(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& estimate, const Eigen::Isometry3d& T_truth_est,
               int occupied_tolerance_cells = 1, const std::vector<std::uint8_t>* observable = nullptr);

// Truth cells seen from the given poses (base frame, truth map frame) by a
// planar range sensor at `T_base_sensor`: rays every `step_rad` over
// `fov_rad` up to `range_m`, stopping at the first occupied cell (which is
// seen). Evaluation only: it walks the ground-truth grid.
std::vector<std::uint8_t> observable_cells(const hal::OccupancyGrid& truth, const std::vector<hal::StampedPose>& poses,
                                           const Eigen::Isometry3d& T_base_sensor, double range_m, double fov_rad,
                                           double step_rad);

// The fraction of `area`'s cells (value 0; see TruthPaths::reachable_area)
// the estimate knows (free <= 25 or occupied >= 65), looked up at
// T_truth_est^-1 * (cell centre). NaN for an empty area.
double explored_fraction(const hal::OccupancyGrid& area, const hal::OccupancyGrid& estimate, const Eigen::Isometry3d& T_truth_est);

// The built map over the true one, a colour per estimate cell (row-major
// like estimate.cells) for render_map_png: both walls black; a wall the
// truth lacks red; a true wall the estimate calls free blue; free in the
// estimate white; true free space the estimate does not know light blue;
// the rest (unknown in the estimate: outside, inside solid furniture) grey.
// Walls agree within one cell.
struct MapComparisonColours {
  static constexpr std::array<std::uint8_t, 3> kWall{0, 0, 0}, kFalseWall{220, 30, 30}, kMissedWall{30, 80, 230},
      kFree{255, 255, 255}, kUnexplored{170, 205, 240}, kUnknown{205, 205, 205};
};
std::vector<std::array<std::uint8_t, 3>> map_comparison_rgb(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& estimate,
                                                            const Eigen::Isometry3d& T_truth_est);

}  // namespace aimbot::eval
