#include <cmath>
#include <limits>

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
  if (config.disparity_subpixel > 0.0) {
    // Steps up to the one for half the minimum range (noise can push a
    // reading below range_min; it is rejected after the lookup).
    const double fb_sub = k.fx_px * config.baseline_m * config.disparity_subpixel;
    const auto steps = static_cast<std::size_t>(std::ceil(fb_sub / std::max(0.05, 0.5 * config.range_min_m))) + 2;
    z_of_disparity_step_.resize(steps);
    for (std::size_t i = 1; i < steps; ++i) z_of_disparity_step_[i] = static_cast<float>(fb_sub / static_cast<double>(i));
  }
  // Rays in tile order so every packet holds neighbouring pixels (coherent).
  for (int ty = 0; ty < config.height_px; ty += kTileH)
    for (int tx = 0; tx < config.width_px; tx += kTileW)
      for (int y = ty; y < ty + kTileH; ++y)
        for (int x = tx; x < tx + kTileW; ++x) {
          directions_optical_.emplace_back(static_cast<float>((x - k.cx_px) / k.fx_px),
                                           static_cast<float>((y - k.cy_px) / k.fy_px), 1.0f);
          pixel_of_ray_.push_back(y * config.width_px + x);
          inv_norm_.push_back(1.0f / directions_optical_.back().norm());
        }
}

void RgbdModel::primary_rays_only(const Scene& scene, const Eigen::Isometry3d& T_world_optical,
                                  std::vector<float>& t) const {
  const std::size_t n = directions_optical_.size();
  const Eigen::Matrix3f R = T_world_optical.linear().cast<float>();
  const Eigen::Vector3f o = T_world_optical.translation().cast<float>();
  const Eigen::Vector3f origins[8] = {o, o, o, o, o, o, o, o};
  Eigen::Vector3f d[8];
  t.resize(n);
  for (std::size_t base = 0; base < n; base += 8) {
    for (int k = 0; k < 8; ++k) d[k] = R * directions_optical_[base + static_cast<std::size_t>(k)];
    scene.raycaster().cast_distance_only(origins, d, 8, static_cast<float>(config_.range_max_m) * 1.5f, true,
                                         t.data() + base);
  }
}

void RgbdModel::true_depth(const Scene& scene, const Eigen::Isometry3d& T_world_optical, std::vector<float>& depth_m) const {
  std::vector<float> t;
  primary_rays_only(scene, T_world_optical, t);  // directions have optical z = 1: t is the depth
  depth_m.assign(t.size(), std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(t[i])) depth_m[static_cast<std::size_t>(pixel_of_ray_[i])] = t[i];
}

hal::RgbdFrame RgbdModel::render(const Scene& scene, const Eigen::Isometry3d& T_world_optical, hal::Stamp stamp,
                                 Rng& rng, ColourGains* gains_out) const {
  hal::RgbdFrame f;
  render_into(scene, T_world_optical, stamp, rng, f, gains_out);
  return f;
}

void RgbdModel::render_into(const Scene& scene, const Eigen::Isometry3d& T_world_optical, hal::Stamp stamp, Rng& rng,
                            hal::RgbdFrame& f, ColourGains* gains_out) const {
  const std::size_t n = directions_optical_.size();
  const Eigen::Matrix3f R = T_world_optical.linear().cast<float>();
  const Eigen::Vector3f o = T_world_optical.translation().cast<float>();
  const Eigen::Vector3f origins[8] = {o, o, o, o, o, o, o, o};

  ColourGains gains;
  if (config_.auto_exposure) {
    gains.exposure = static_cast<float>(std::exp(rng.normal() * config_.exposure_log_std));
    for (int c = 0; c < 3; ++c) gains.white_balance[c] = static_cast<float>(1.0 + rng.normal() * config_.white_balance_std);
  }
  gains.exposure *= exposure_scale_;  // an injected exposure jump (faults.hpp)
  if (gains_out) *gains_out = gains;
  const Eigen::Vector3f gain = 255.0f * gains.exposure * gains.white_balance;

  f.stamp = stamp;
  f.intrinsics = intrinsics_;
  // Every pixel is written below, so reused buffers need no clearing.
  f.depth_m.resize(n);
  f.rgb.resize(3 * n);
  const float cos_grazing = static_cast<float>(std::cos(config_.grazing_max_deg * M_PI / 180.0));
  const float fb_sub = static_cast<float>(intrinsics_.fx_px * config_.baseline_m * config_.disparity_subpixel);
  const float zmin = static_cast<float>(config_.range_min_m), zmax = static_cast<float>(config_.range_max_m);
  const float k_noise = static_cast<float>(config_.depth_noise_k);
  const float ambient = static_cast<float>(config_.light_ambient);

  // Shade packet by packet while its hits are in cache. Directions have
  // optical z = 1, so the ray parameter at a hit is the depth.
  Eigen::Vector3f d[8];
  RayHit hits[8];
  for (std::size_t base = 0; base < n; base += 8) {
    for (int k = 0; k < 8; ++k) d[k] = R * directions_optical_[base + static_cast<std::size_t>(k)];
    scene.raycaster().cast8(origins, d, 8, 0.0f, zmax * 1.5f, true, hits);
    for (int k = 0; k < 8; ++k) {
      const std::size_t i = base + static_cast<std::size_t>(k);
      const RayHit& h = hits[k];
      const float noise = rng.table_normal();  // drawn for every pixel: stream position is fixed
      const auto px = static_cast<std::size_t>(pixel_of_ray_[i]);
      std::uint8_t* out = &f.rgb[3 * px];
      f.depth_m[px] = 0.0f;
      if (!std::isfinite(h.distance_m)) {
        out[0] = out[1] = out[2] = 0;
        continue;
      }
      const float cos_inc = std::abs(h.normal_world.dot(d[k])) * inv_norm_[i];
      // Colour is seen even where the depth sensor fails (separate RGB sensor).
      const Eigen::Vector3f rgb = scene.albedo(h).cwiseProduct(gain) * (ambient + (1.0f - ambient) * cos_inc);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(std::min(rgb[c], 255.0f));  // rgb >= 0
      float z = h.distance_m;
      if (z < zmin || z > zmax || cos_inc < cos_grazing) continue;
      z += noise * k_noise * z * z;
      if (!z_of_disparity_step_.empty()) {
        // Structured light measures disparity in 1/sub pixel steps; the depth
        // of each step comes from a table (no second division per pixel).
        const auto step = static_cast<std::size_t>(fb_sub / z + 0.5f);
        if (step == 0 || step >= z_of_disparity_step_.size()) continue;
        z = z_of_disparity_step_[step];
      }
      if (z < zmin || z > zmax) continue;
      f.depth_m[px] = z;
    }
  }

  // Depth edges: the projector/sensor baseline leaves no valid depth where a
  // neighbour jumps far (shadows, mixed pixels).
  if (config_.edge_jump_m > 0.0) {
    // Branch-free flags per neighbour pair so the compiler can vectorise:
    // a pair is an edge if the depths jump or exactly one of them is invalid.
    const std::size_t w = static_cast<std::size_t>(intrinsics_.width_px);
    const std::size_t hgt = static_cast<std::size_t>(intrinsics_.height_px);
    const float jump = static_cast<float>(config_.edge_jump_m);
    const float* z = f.depth_m.data();
    // Scratch reused across frames (per thread): a fresh 600 kB per frame
    // costs page faults comparable to the whole edge pass.
    thread_local std::vector<std::uint8_t> edge_right, edge_down;
    edge_right.assign(n, 0);
    edge_down.assign(n, 0);
    for (std::size_t p = 0; p + 1 < n; ++p)
      edge_right[p] = static_cast<std::uint8_t>((std::abs(z[p] - z[p + 1]) > jump) | ((z[p] > 0.0f) ^ (z[p + 1] > 0.0f)));
    for (std::size_t p = 0; p + w < n; ++p)
      edge_down[p] = static_cast<std::uint8_t>((std::abs(z[p] - z[p + w]) > jump) | ((z[p] > 0.0f) ^ (z[p + w] > 0.0f)));
    for (std::size_t y = 0; y < hgt; ++y) edge_right[y * w + w - 1] = 0;  // no pair across rows
    for (std::size_t y = 0; y < hgt; ++y) {
      const std::size_t row = y * w;
      for (std::size_t x = 0; x < w; ++x) {
        const std::size_t p = row + x;
        const bool kill = edge_right[p] | (x > 0 && edge_right[p - 1]) | edge_down[p] | (y > 0 && edge_down[p - w]);
        if (kill) f.depth_m[p] = 0.0f;
      }
    }
  }
}

}  // namespace aimbot::sim
