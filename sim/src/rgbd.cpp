#include <cmath>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/sensors.hpp"

namespace aimbot::sim {
namespace {
constexpr int kTileW = 4;  // 4 x 2 pixels = one 8-ray packet
constexpr int kTileH = 2;
}  // namespace

RgbdModel::RgbdModel(const CameraConfig& config) : config_(config) {
  AIMBOT_CHECK(config.width_px % kTileW == 0 && config.height_px % kTileH == 0,
               "camera size must be a multiple of the 4x2 ray tile (checked by the loader)");
  auto& k = intrinsics_;
  k.width_px = config.width_px;
  k.height_px = config.height_px;
  k.fx_px = 0.5 * config.width_px / std::tan(0.5 * config.hfov_deg * M_PI / 180.0);
  k.fy_px = 0.5 * config.height_px / std::tan(0.5 * config.vfov_deg * M_PI / 180.0);
  k.cx_px = 0.5 * config.width_px - 0.5;
  k.cy_px = 0.5 * config.height_px - 0.5;
  // Rays in tile order so every packet holds neighbouring pixels (coherent).
  for (int ty = 0; ty < config.height_px; ty += kTileH)
    for (int tx = 0; tx < config.width_px; tx += kTileW)
      for (int y = ty; y < ty + kTileH; ++y)
        for (int x = tx; x < tx + kTileW; ++x) {
          directions_optical_.emplace_back(static_cast<float>((x - k.cx_px) / k.fx_px),
                                           static_cast<float>((y - k.cy_px) / k.fy_px), 1.0f);
          pixel_of_ray_.push_back(y * config.width_px + x);
        }
}

void RgbdModel::primary_rays_only(const Scene& scene, const Eigen::Isometry3d& T_world_optical,
                                  std::vector<float>& t) const {
  const std::size_t n = directions_optical_.size();
  const Eigen::Matrix3f R = T_world_optical.linear().cast<float>();
  std::vector<Eigen::Vector3f> dirs(n);
  for (std::size_t i = 0; i < n; ++i) dirs[i] = R * directions_optical_[i];
  std::vector<Eigen::Vector3f> origins(n, T_world_optical.translation().cast<float>());
  t.resize(n);
  scene.raycaster().cast_distance_only(origins.data(), dirs.data(), static_cast<int>(n),
                                       static_cast<float>(config_.range_max_m) * 2.0f, true, t.data());
}

hal::RgbdFrame RgbdModel::render(const Scene& scene, const Eigen::Isometry3d& T_world_optical, hal::Stamp stamp,
                                 Rng& rng, ColourGains* gains_out) const {
  const std::size_t n = directions_optical_.size();
  const Eigen::Matrix3f R = T_world_optical.linear().cast<float>();
  std::vector<Eigen::Vector3f> dirs(n);
  for (std::size_t i = 0; i < n; ++i) dirs[i] = R * directions_optical_[i];
  std::vector<Eigen::Vector3f> origins(n, T_world_optical.translation().cast<float>());
  std::vector<RayHit> hits(n);
  // Directions have optical z = 1, so the ray parameter at a hit is the depth.
  scene.raycaster().cast(origins.data(), dirs.data(), static_cast<int>(n), 0.0f,
                         static_cast<float>(config_.range_max_m) * 1.5f, true, hits.data());

  ColourGains gains;
  if (config_.auto_exposure) {
    gains.exposure = static_cast<float>(std::exp(rng.normal() * config_.exposure_log_std));
    for (int c = 0; c < 3; ++c) gains.white_balance[c] = static_cast<float>(1.0 + rng.normal() * config_.white_balance_std);
  }
  if (gains_out) *gains_out = gains;
  const Eigen::Vector3f gain = 255.0f * gains.exposure * gains.white_balance;

  hal::RgbdFrame f;
  f.stamp = stamp;
  f.intrinsics = intrinsics_;
  f.depth_m.assign(n, 0.0f);
  f.rgb.assign(3 * n, 0);
  const float cos_grazing = static_cast<float>(std::cos(config_.grazing_max_deg * M_PI / 180.0));
  const float fb = static_cast<float>(intrinsics_.fx_px * config_.baseline_m);
  const float sub = static_cast<float>(config_.disparity_subpixel);
  const float zmin = static_cast<float>(config_.range_min_m), zmax = static_cast<float>(config_.range_max_m);
  const float k = static_cast<float>(config_.depth_noise_k);
  const float ambient = static_cast<float>(config_.light_ambient);

  for (std::size_t i = 0; i < n; ++i) {
    const RayHit& h = hits[i];
    const float noise = rng.table_normal();  // drawn for every pixel: stream position is fixed
    const int px = pixel_of_ray_[i];
    if (!std::isfinite(h.distance_m)) continue;
    const float cos_inc = std::abs(h.normal_world.dot(dirs[i])) / dirs[i].norm();
    // Colour is seen even where the depth sensor fails (separate RGB sensor).
    const Eigen::Vector3f rgb = scene.albedo(h).cwiseProduct(gain) * (ambient + (1.0f - ambient) * cos_inc);
    for (int c = 0; c < 3; ++c) f.rgb[3 * static_cast<std::size_t>(px) + c] = static_cast<std::uint8_t>(std::clamp(rgb[c], 0.0f, 255.0f));
    float z = h.distance_m;
    if (z < zmin || z > zmax || cos_inc < cos_grazing) continue;
    z += noise * k * z * z;
    if (sub > 0.0f) {
      // Structured light measures disparity in 1/sub pixel steps.
      const float disparity = std::round(fb / z * sub) / sub;
      if (disparity <= 0.0f) continue;
      z = fb / disparity;
    }
    if (z < zmin || z > zmax) continue;
    f.depth_m[static_cast<std::size_t>(px)] = z;
  }

  // Depth edges: the projector/sensor baseline leaves no valid depth where a
  // neighbour jumps far (shadows, mixed pixels).
  if (config_.edge_jump_m > 0.0) {
    const int w = intrinsics_.width_px, hgt = intrinsics_.height_px;
    const float jump = static_cast<float>(config_.edge_jump_m);
    std::vector<std::uint8_t> kill(n, 0);
    for (int y = 0; y < hgt; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        const float z = f.depth_m[p];
        if (x + 1 < w) {
          const float zr = f.depth_m[p + 1];
          if ((z > 0) != (zr > 0) || std::abs(z - zr) > jump) kill[p] = kill[p + 1] = 1;
        }
        if (y + 1 < hgt) {
          const float zd = f.depth_m[p + static_cast<std::size_t>(w)];
          if ((z > 0) != (zd > 0) || std::abs(z - zd) > jump) kill[p] = kill[p + static_cast<std::size_t>(w)] = 1;
        }
      }
    for (std::size_t p = 0; p < n; ++p)
      if (kill[p]) f.depth_m[p] = 0.0f;
  }
  return f;
}

}  // namespace aimbot::sim
