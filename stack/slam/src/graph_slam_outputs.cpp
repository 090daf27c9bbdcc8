// GraphSlam's outputs: the trajectory and the occupancy maps, rebuilt from
// the stored scans at their current (optimized, refined) poses.
#include <cmath>

#include "aimbot/stack/graph_slam.hpp"

namespace aimbot::stack {
namespace {

std::vector<Eigen::Vector2d> transformed(const hal::Pose2& T, const std::vector<Eigen::Vector2d>& pts) {
  const double c = std::cos(T.yaw_rad), s = std::sin(T.yaw_rad);
  std::vector<Eigen::Vector2d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.emplace_back(c * p.x() - s * p.y() + T.x_m, s * p.x() + c * p.y() + T.y_m);
  return out;
}

}  // namespace

std::vector<hal::StampedPose> GraphSlam::trajectory() const {
  std::vector<hal::StampedPose> out;
  out.reserve(scans_.size());
  for (std::size_t k = 0; k < scans_.size(); ++k) {
    const ScanRecord& r = scans_[k];
    const hal::Pose2 p = scan_pose(k);
    hal::StampedPose sp;
    sp.stamp = r.stamp;
    sp.T = Eigen::Isometry3d::Identity();
    sp.T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
    sp.T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back(sp);
  }
  return out;
}

hal::OccupancyGrid GraphSlam::keyframe_map() const {
  ProbabilityGrid grid(options_.map_resolution_m, {}, false);  // output only: no surface means
  for (std::size_t k = 0; k < scans_.size(); ++k) {
    const ScanRecord& r = scans_[k];
    if (!r.is_keyframe) continue;
    const hal::Pose2 p = scan_pose(k);
    grid.insert(Eigen::Vector2d(p.x_m, p.y_m), transformed(p, r.points), transformed(p, r.no_returns));
  }
  return grid.to_occupancy_grid();
}

hal::OccupancyGrid GraphSlam::map() const {
  ProbabilityGrid grid(options_.map_resolution_m, {}, false);  // output only: no surface means
  for (std::size_t k = 0; k < scans_.size(); ++k) {
    const ScanRecord& r = scans_[k];
    const hal::Pose2 p = scan_pose(k);
    grid.insert(Eigen::Vector2d(p.x_m, p.y_m), transformed(p, r.points), transformed(p, r.no_returns));
  }
  return grid.to_occupancy_grid();
}

}  // namespace aimbot::stack
