// Ground truth exported from a world, for evaluation only:
//  - a 2D occupancy grid sliced at the LiDAR's height (ROS map_server layout);
//  - the visual surface as coloured, oriented points (PLY) for 3D metrics.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/world.hpp"

namespace aimbot::sim {

// Cells the plane z = height_m cuts inside a visual solid, or that a visual
// surface crosses, are occupied (100). Other cells reachable from the grid's
// border without crossing an occupied cell are outside the building: unknown
// (-1). The rest is free (0). The grid covers the visuals' extent + margin.
hal::OccupancyGrid occupancy_slice(const Scene& scene, double height_m, double resolution_m, double margin_m = 0.5);

// What the robot's body (a vertical prism from z_min_m to z_max_m) can hit:
// the cell-wise maximum of slices every 0.04 m in that band (a table top the
// LiDAR's slice passes under is occupied here). Same grid as occupancy_slice.
hal::OccupancyGrid body_obstacles(const Scene& scene, double z_min_m, double z_max_m, double resolution_m, double margin_m = 0.5);

struct SurfacePoint {
  Eigen::Vector3f position_m;
  Eigen::Vector3f normal;     // unit, outward
  Eigen::Vector3f rgb;        // albedo 0..1 (unlit)
};

// Area-uniform random points, about one per spacing_m^2, on every visual
// surface except faces looking down at floor level (the floor's underside).
std::vector<SurfacePoint> sample_surface(const Scene& scene, double spacing_m, std::uint64_t seed);

// Binary little-endian PLY: x y z nx ny nz (float) red green blue (uchar).
// Written to a temp file and renamed, so a reader never sees half a file.
void write_surface_ply(const std::vector<SurfacePoint>& points, const std::string& path);

}  // namespace aimbot::sim
