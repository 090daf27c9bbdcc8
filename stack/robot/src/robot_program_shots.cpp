// The robot program's camera shots: held until the localizer vouches for
// their pose, then written as scans (robot_program.hpp, commit_held_shots).
#include "aimbot/stack/robot/robot_program.hpp"

#include "aimbot/io/scan_folder.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"

namespace aimbot::stack::robot {

Eigen::Isometry3d RobotProgram::T_map_camera(const hal::RgbdFrame& frame) const {
  Eigen::Isometry3d T_footprint_base = Eigen::Isometry3d::Identity();
  T_footprint_base.translation().z() = robot_.base_link_height_m;
  return T_3d(localizer_.T_map_base()) * T_footprint_base * frame.T_base_camera;
}

void RobotProgram::commit_held_shots(bool at_end) {
  if (held_shots_.empty()) return;
  if (!localizer_.localized()) {
    // Carried away before a scan vouched for them: their poses are wrong.
    held_shots_.clear();
    return;
  }
  while (!held_shots_.empty() && (at_end || localizer_.vouched_until_s() >= held_shots_.front().frame.stamp)) {
    save_scan(held_shots_.front().frame, held_shots_.front().T_map_camera);
    held_shots_.pop_front();
    capture_requested_ = false;
  }
}

void RobotProgram::save_scan(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_map_camera) {
  io::write_scan(config_.scans.folder, config_.scans.epoch_unix_s + frame.stamp, rgbd_to_cloud(frame, 1, config_.scans.depth_smoothing),
                 T_map_camera);
  ++scans_saved_;
  saved_scan_stamps_.push_back(frame.stamp);
}

}  // namespace aimbot::stack::robot
