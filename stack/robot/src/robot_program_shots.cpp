// The robot program's camera shots: held until the localizer vouches for
// their pose, then written as scans (robot_program.hpp, commit_held_shots).
#include "aimbot/stack/robot/robot_program.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "aimbot/io/scan_folder.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"

namespace aimbot::stack::robot {

namespace {

Eigen::Isometry3d T_footprint_camera(const hal::RobotDescription& robot, const hal::RgbdFrame& frame) {
  Eigen::Isometry3d T_footprint_base = Eigen::Isometry3d::Identity();
  T_footprint_base.translation().z() = robot.base_link_height_m;
  return T_footprint_base * frame.T_base_camera;
}

// The base's pose at `stamp` on a trajectory sorted by stamp, interpolated
// between the two poses around it; nullopt outside it or across a gap of
// more than max_gap_s (scans the SLAM withdrew while lost).
std::optional<Eigen::Isometry3d> pose_at(const std::vector<hal::StampedPose>& trajectory, hal::Stamp stamp, double max_gap_s) {
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), stamp,
                                      [](const hal::StampedPose& p, hal::Stamp t) { return p.stamp < t; });
  if (after == trajectory.end()) return std::nullopt;
  if (after->stamp == stamp) return after->T;
  if (after == trajectory.begin()) return std::nullopt;
  const auto before = after - 1;
  if (after->stamp - before->stamp > max_gap_s) return std::nullopt;
  const double s = (stamp - before->stamp) / (after->stamp - before->stamp);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1.0 - s) * before->T.translation() + s * after->T.translation();
  T.linear() = Eigen::Quaterniond(before->T.linear()).slerp(s, Eigen::Quaterniond(after->T.linear())).toRotationMatrix();
  return T;
}

// The shot's base pose from the optimized trajectory: the interpolated pose,
// averaged with the scan poses within window_s of it that lie within 1 cm and
// 0.01 rad of it (the base stands still for a shot; one scan's pose carries
// its own matching noise, several of them less).
std::optional<Eigen::Isometry3d> still_pose_at(const std::vector<hal::StampedPose>& trajectory, hal::Stamp stamp, double window_s) {
  const std::optional<Eigen::Isometry3d> at = pose_at(trajectory, stamp, 0.5);
  if (!at) return std::nullopt;
  const auto first = std::lower_bound(trajectory.begin(), trajectory.end(), stamp - window_s,
                                      [](const hal::StampedPose& p, hal::Stamp t) { return p.stamp < t; });
  const double yaw0 = std::atan2((*at)(1, 0), (*at)(0, 0));
  Eigen::Vector3d sum_t = at->translation();
  double sum_dyaw = 0.0;
  int n = 1;
  for (auto it = first; it != trajectory.end() && it->stamp <= stamp + window_s; ++it) {
    const double dyaw = std::remainder(std::atan2(it->T(1, 0), it->T(0, 0)) - yaw0, 2.0 * M_PI);
    if ((it->T.translation() - at->translation()).norm() > 0.01 || std::abs(dyaw) > 0.01) continue;
    sum_t += it->T.translation();
    sum_dyaw += dyaw;
    ++n;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = sum_t / n;
  T.linear() = Eigen::AngleAxisd(yaw0 + sum_dyaw / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace

Eigen::Isometry3d RobotProgram::T_map_camera(const hal::RgbdFrame& frame) const {
  return T_3d(localizer_.T_map_base()) * T_footprint_camera(robot_, frame);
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
  saved_scan_T_base_camera_.push_back(T_footprint_camera(robot_, frame));
}

// After SLAM's final optimization, every scan this program saved gets the
// camera pose of its optimized trajectory (the live estimate each scan was
// written with lacks the loop closures found later): io::kScanPosesFile,
// read by io::read_scan_folder in place of the VIEWPOINTs.
void RobotProgram::write_final_scan_poses() const {
  if (config_.localization.mode != LocalizationMode::kSlam || saved_scan_stamps_.empty() || config_.scans.folder.empty()) return;
  const std::vector<hal::StampedPose> trajectory = localizer_.pipeline()->slam().trajectory();
  std::vector<hal::StampedPose> poses;
  for (std::size_t i = 0; i < saved_scan_stamps_.size(); ++i) {
    const std::optional<Eigen::Isometry3d> T_map_base = still_pose_at(trajectory, saved_scan_stamps_[i], 0.3);
    if (!T_map_base) continue;  // the scan keeps the pose it was written with
    poses.push_back({config_.scans.epoch_unix_s + saved_scan_stamps_[i], *T_map_base * saved_scan_T_base_camera_[i]});
  }
  if (!poses.empty()) io::write_tum(config_.scans.folder + "/" + io::kScanPosesFile, poses);
}

}  // namespace aimbot::stack::robot
