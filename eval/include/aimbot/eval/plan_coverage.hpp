// The predicted coverage of a scan plan against the true world:
//  - wall surface: samples whose normal is vertical-ish (|n.z| < 0.3), whose
//    height is in [0, wall_height_m] and which face the building's inside
//    (0.1 m along the normal the true grid is not unknown);
//  - scannable: of those, the samples some viewpoint could see: a camera at
//    height_m over a reachable cell (0.5 m lattice of the true grid, the
//    robot's centre at least its radius from obstacles, connected to the
//    start), at one of the sweep's tilts, inside the vertical field of view
//    and the depth range, unoccluded;
//  - covered: scannable samples inside a planned shot's frustum and range,
//    unoccluded. coverage = covered / scannable; coverage_all = covered / walls.
// Occlusion comes from the caller (a raycaster over the true world), so the
// judge needs no planner and no simulator here.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

struct SurfaceSample {
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
};

struct CoverageCamera {
  double hfov_rad = 0.0, vfov_rad = 0.0, range_min_m = 0.5, range_max_m = 4.0;
  double height_m = 1.1, wall_height_m = 2.5;
  std::vector<double> tilts_rad;  // the sweep's tilts (positive down)
};

// True when p is visible (unoccluded) from at least one of the origins.
using AnyVisible = std::function<bool(const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& origins)>;

struct PlanCoverage {
  int wall_points = 0, scannable_points = 0, covered_points = 0;
  double coverage = 0.0, coverage_all = 0.0;
};

// Per sample: 0 not wall surface, 1 wall surface no viewpoint sees,
// 2 scannable wall surface (the definitions above).
std::vector<std::uint8_t> scannable_walls(const std::vector<SurfaceSample>& samples, const hal::OccupancyGrid& truth_grid,
                                          const Eigen::Vector2d& start_m, double robot_radius_m, const CoverageCamera& camera,
                                          const AnyVisible& any_visible);

PlanCoverage plan_coverage(const std::vector<SurfaceSample>& samples, const hal::OccupancyGrid& truth_grid,
                           const Eigen::Vector2d& start_m, double robot_radius_m, const CoverageCamera& camera,
                           const std::vector<Eigen::Isometry3d>& T_world_shots, const AnyVisible& any_visible);

}  // namespace aimbot::eval
