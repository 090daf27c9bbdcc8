// `aimbot sense` and `aimbot world export`.
#pragma once

#include <cstdint>
#include <string>

namespace aimbot::tools {

struct SenseOptions {
  std::string world_path;
  std::string out_dir;
  double x_m = 0, y_m = 0, yaw_deg = 0, pan_deg = 0, tilt_deg = 0;
  std::uint64_t seed = 1;
};

// Writes scan.csv, scan.png, depth.png (16-bit mm), colour.png, cloud.pcd
// (optical frame, VIEWPOINT = camera pose in the world) and imu.txt.
void sense(const SenseOptions& options);

// Writes map.pgm + map.yaml (sliced at the LiDAR height) and surface.ply.
void export_world(const std::string& world_path, const std::string& out_dir, double resolution_m, double spacing_m);

}  // namespace aimbot::tools
