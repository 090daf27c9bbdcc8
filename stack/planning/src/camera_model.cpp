#include "aimbot/stack/planning/camera_model.hpp"

#include <cmath>

namespace aimbot::stack::planning {

CameraModel camera_from_robot(const hal::RobotDescription& robot, CameraModel base) {
  const Eigen::Isometry3d T = robot.T_base_camera(0.0, 0.0);
  base.height_m = robot.base_link_height_m + T.translation().z();
  if (robot.pan_max_rad > robot.pan_min_rad) base.pan_min_rad = robot.pan_min_rad, base.pan_max_rad = robot.pan_max_rad;
  return base;
}

namespace {

// Does some tilt of the sweep see the point at horizontal distance d, bearing
// phi off the optical axis, height z, within the FOV and depth range?
bool seen(const CameraModel& cam, double d, double phi, double z) {
  const double tv = std::tan(0.5 * cam.vfov_rad), th = std::tan(0.5 * cam.hfov_rad);
  const double px = d * std::cos(phi), py = d * std::sin(phi), pz = z - cam.height_m;
  for (double t : cam.tilts_rad) {
    // Tilt positive looks down: the axis is (cos t, 0, -sin t), image up (sin t, 0, cos t).
    const double depth = px * std::cos(t) - pz * std::sin(t);
    if (depth < cam.min_depth_m || depth > cam.max_depth_m) continue;
    const double up = px * std::sin(t) + pz * std::cos(t);
    if (std::abs(up) <= tv * depth && std::abs(py) <= th * depth) return true;
  }
  return false;
}

}  // namespace

RangeWindow full_column_window(const CameraModel& cam, double phi) {
  RangeWindow w;
  bool in = false;
  for (double d = 0.05; d <= cam.max_depth_m + 1e-9; d += 0.025) {
    bool all = true;
    for (double z = 0.0; all && z <= cam.wall_height_m + 1e-9; z += 0.025)
      all = seen(cam, d, 0.0, z) && seen(cam, d, phi, z);
    if (all && !in) w.min_m = d, in = true;
    if (all) w.max_m = d;
    if (!all && in) break;  // the first contiguous window
  }
  return w;
}

}  // namespace aimbot::stack::planning
