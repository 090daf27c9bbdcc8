// Where to point the camera at each goal.
//
// K-Nearest Walls (the original robot): among the wall cells visible from the
// goal within search_radius_m, take the nearest, drop every wall cell within
// suppression_radius_m of it, repeat until none remain. Each choice gives the
// heading perpendicular to its wall (against the wall's normal).
// Then (ours) headings are added greedily for wall cells in the full-column
// range window that no shot of any goal covers yet, each shot using the
// horizontal field of view minus overlap_deg (so neighbouring shots overlap).
//
// Base/PTU split: the first heading turns the base (the original robot; the
// base yaw is kept as close as possible to the direction of the next goal
// while every heading of the window stays within the pan limits); headings
// within the pan limits of the current base yaw use the pan; others turn the
// base again. Every heading is shot at each tilt of the camera's sweep.
// Angles: radians, map frame (headings, base yaw), PTU frame (pan, tilt).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/planning/camera_model.hpp"
#include "aimbot/stack/planning/coverage_grid.hpp"

namespace aimbot::stack::planning {

struct ScanAngleConfig {
  double search_radius_m = 1.5;       // R
  double suppression_radius_m = 1.5;  // points within this of a chosen one are removed
  bool complete_coverage = true;      // add headings for walls still uncovered
  double overlap_deg = 10.0;
  int min_new_walls = 2;              // a complementary heading must add this many cells
  double ray_step_deg = 0.5;
};

struct Shot {
  double base_yaw_rad = 0.0;  // the base's heading while this shot is taken
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
  double heading_rad = 0.0;   // base_yaw + pan, map frame
  bool knw = false;           // from K-nearest walls (else complementary)
};

// Headings for one goal (map frame), K-nearest walls only.
std::vector<double> k_nearest_wall_headings(const CoverageGrid& grid, const Eigen::Vector2d& goal,
                                            const ScanAngleConfig& config);

// Splits headings into base yaws and pans. Headings are sorted by angle from
// the largest gap between them and grouped into windows that fit the pan
// range; one base yaw per window (the last window's yaw as close to
// next_direction_rad as the window allows; NaN: no next goal).
std::vector<Shot> split_base_pan(const std::vector<double>& headings, const CameraModel& camera,
                                 double next_direction_rad);

}  // namespace aimbot::stack::planning
