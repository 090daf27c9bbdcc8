#include "aimbot/eval/surface_visibility.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::eval {

SurfaceVisibility::SurfaceVisibility(std::vector<Eigen::Vector3f> points, std::vector<Eigen::Vector3f> normals, double max_range_m)
    : points_(std::move(points)), normals_(std::move(normals)), seen_(points_.size(), 0), max_range_m_(max_range_m) {
  AIMBOT_CHECK(points_.size() == normals_.size(), "one normal per point");
}

void SurfaceVisibility::add_frame(const hal::RgbdFrame& frame, const std::vector<float>& true_depth, const Eigen::Isometry3d& T_world_camera) {
  const auto& k = frame.intrinsics;
  AIMBOT_CHECK(true_depth.size() == frame.depth_m.size(), "the truth depth has the frame's size");
  const Eigen::Isometry3f T_camera_world = T_world_camera.inverse().cast<float>();
  const Eigen::Vector3f camera_world = T_world_camera.translation().cast<float>();
  const float max_range2 = static_cast<float>(max_range_m_ * max_range_m_);
  const float pixel_angle_rad = static_cast<float>(1.0 / k.fx_px);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (seen_[i]) continue;
    const Eigen::Vector3f p = T_camera_world * points_[i];
    if (p.z() <= 0.05f || p.squaredNorm() > max_range2) continue;
    const int u = static_cast<int>(std::lround(k.fx_px * p.x() / p.z() + k.cx_px));
    const int v = static_cast<int>(std::lround(k.fy_px * p.y() / p.z() + k.cy_px));
    if (u < 0 || v < 0 || u >= k.width_px || v >= k.height_px) continue;
    const float facing = normals_[i].dot((camera_world - points_[i]).normalized());
    if (facing <= 0.0f) continue;
    const std::size_t px = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
    if (!(frame.depth_m[px] > 0.0f)) continue;
    // The sample is up to ~0.7 px off the pixel's ray: on a surface at
    // incidence theta its depth differs from the ray's by up to
    // 0.7 px * z / f * tan(theta) (tan capped at the camera's 78 deg limit).
    const float tan_incidence = std::min(5.0f, std::sqrt(std::max(0.0f, 1.0f - facing * facing)) / facing);
    const float tolerance = 0.003f + 0.7f * p.z() * pixel_angle_rad * tan_incidence;
    if (std::abs(true_depth[px] - p.z()) < tolerance) seen_[i] = 1;
  }
}

ChainDrift chain_drift(const std::vector<Eigen::Isometry3d>& est, const std::vector<Eigen::Isometry3d>& truth) {
  ChainDrift d;
  if (est.size() != truth.size() || est.empty()) {
    d.percent = d.final_error_m = d.rmse_m = std::nan("");
    return d;
  }
  const Eigen::Isometry3d A = truth.front() * est.front().inverse();
  double sum_sq = 0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double e = ((A * est[i]).translation() - truth[i].translation()).norm();
    sum_sq += e * e;
    if (i) d.path_m += (truth[i].translation() - truth[i - 1].translation()).norm();
  }
  d.final_error_m = ((A * est.back()).translation() - truth.back().translation()).norm();
  d.percent = d.path_m > 0 ? 100.0 * d.final_error_m / d.path_m : std::nan("");
  d.rmse_m = std::sqrt(sum_sq / static_cast<double>(est.size()));
  return d;
}

}  // namespace aimbot::eval
