// The scanning camera as the planner models it: an Xtion-like depth camera
// on the pan-tilt unit, swept through a list of tilts at every shot.
//
// Contract: angles in radians; tilt positive looks down (hal::PanTiltState);
// depth is measured along the optical axis, valid in [min_depth_m,
// max_depth_m]. The camera is modelled at the pan axis (the 3 cm forward
// offset of the URDF is ignored in 2D planning; the simulation check uses the
// full URDF chain).
#pragma once

#include <vector>

#include "aimbot/hal/robot_description.hpp"

namespace aimbot::stack::planning {

struct CameraModel {
  double hfov_rad = 58.0 * 0.017453292519943295;
  double vfov_rad = 45.0 * 0.017453292519943295;
  double min_depth_m = 0.5;
  double max_depth_m = 4.0;
  double height_m = 1.10;          // optical centre above the floor at tilt 0
  std::vector<double> tilts_rad = {-30.0 * 0.017453292519943295, 0.0, 30.0 * 0.017453292519943295};
  double wall_height_m = 2.5;      // how much of each wall the tilt sweep must see
  double pan_min_rad = -1.5707963, pan_max_rad = 1.5707963;
};

// Height, pan limits and (unless given) tilts from the URDF: the optical
// centre's z above base_footprint at pan = tilt = 0.
CameraModel camera_from_robot(const hal::RobotDescription& robot, CameraModel base = {});

struct RangeWindow {
  double min_m = 0.0, max_m = 0.0;
  bool valid() const { return max_m > min_m; }
};

// Horizontal distances d at which the tilt sweep sees a whole wall column
// (heights 0..wall_height_m, every 2.5 cm) inside the field of view and the
// valid depth range, for a column straight ahead and one at
// horizontal_offset_rad off the optical axis (image edges see less height).
// Invalid window when no distance works.
RangeWindow full_column_window(const CameraModel& camera, double horizontal_offset_rad = 0.0);

}  // namespace aimbot::stack::planning
