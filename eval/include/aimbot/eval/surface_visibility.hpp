// Which ground-truth surface samples a camera frame saw: in the image, within
// range, facing the camera, where the camera measured a depth, and at the
// exact depth of that pixel's ray (not hidden: a looser test against the
// measured depth counted the wall behind a poster 2 cm proud of it as seen).
// The caller renders the frame's exact depth (the simulator's truth camera);
// this only compares. Frames: world; the optical frame is z forward.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

class SurfaceVisibility {
 public:
  SurfaceVisibility(std::vector<Eigen::Vector3f> points, std::vector<Eigen::Vector3f> normals, double max_range_m);
  // `measured` gives the intrinsics and the valid pixels; true_depth_m is the
  // exact depth per pixel (row-major, +inf where nothing is hit).
  void add_frame(const hal::RgbdFrame& measured, const std::vector<float>& true_depth_m, const Eigen::Isometry3d& T_world_camera);
  const std::vector<std::uint8_t>& seen() const { return seen_; }
  // Flags kept from before (a resumed run); false when their count is not
  // this sampling's.
  bool restore_seen(const std::vector<std::uint8_t>& seen) {
    if (seen.size() != seen_.size()) return false;
    seen_ = seen;
    return true;
  }
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }

 private:
  std::vector<Eigen::Vector3f> points_, normals_;
  std::vector<std::uint8_t> seen_;
  double max_range_m_;
};

// Drift of a chain of camera poses, the colour-ICP paper's way: both chains
// expressed from their first frame, the last frame's position error over the
// camera's path length (percent), plus the RMS position error.
struct ChainDrift {
  double final_error_m = 0, path_m = 0, percent = 0, rmse_m = 0;
};
ChainDrift chain_drift(const std::vector<Eigen::Isometry3d>& estimate, const std::vector<Eigen::Isometry3d>& truth);

}  // namespace aimbot::eval
