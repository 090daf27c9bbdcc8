#include "aimbot/stack/rgbd_cloud.hpp"

#include <algorithm>
#include <cmath>

namespace aimbot::stack {

std::vector<float> smooth_depth(const hal::RgbdFrame& f, const DepthSmoothing& s) {
  const int w = f.intrinsics.width_px, h = f.intrinsics.height_px, r = s.radius_px;
  if (r <= 0) return f.depth_m;
  std::vector<float> out(f.depth_m.size(), 0.0f);
  // Spatial weights once per call.
  const int side = 2 * r + 1;
  std::vector<float> spatial(static_cast<std::size_t>(side * side));
  const float inv2s2 = 1.0f / (2.0f * std::pow(0.5f * static_cast<float>(r), 2.0f));
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du)
      spatial[static_cast<std::size_t>((dv + r) * side + du + r)] = std::exp(-static_cast<float>(du * du + dv * dv) * inv2s2);
  const float k = static_cast<float>(s.noise_k), gate = static_cast<float>(s.range_sigmas);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float z = f.depth_m[static_cast<std::size_t>(v) * w + u];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const float sigma = std::max(1e-4f, k * z * z);
      const float inv2r2 = 1.0f / (2.0f * sigma * sigma), max_dz = gate * sigma;
      float sum = 0.0f, weight = 0.0f;
      for (int dv = std::max(-r, -v); dv <= std::min(r, h - 1 - v); ++dv) {
        const float* row = &f.depth_m[static_cast<std::size_t>(v + dv) * w];
        for (int du = std::max(-r, -u); du <= std::min(r, w - 1 - u); ++du) {
          const float zn = row[u + du];
          const float dz = zn - z;
          if (!(zn > 0.0f) || std::abs(dz) > max_dz) continue;  // another surface (or invalid): not averaged in
          const float wgt = spatial[static_cast<std::size_t>((dv + r) * side + du + r)] * std::exp(-dz * dz * inv2r2);
          sum += wgt * zn;
          weight += wgt;
        }
      }
      out[static_cast<std::size_t>(v) * w + u] = sum / weight;
    }
  return out;
}

hal::PointCloud rgbd_to_cloud(const hal::RgbdFrame& f, int step_px, const DepthSmoothing& smoothing) {
  hal::PointCloud out;
  const auto& k = f.intrinsics;
  const int step = std::max(1, step_px);
  const bool colour = f.rgb.size() == f.depth_m.size() * 3;
  const std::vector<float> depth = smooth_depth(f, smoothing);
  out.points.reserve(depth.size() / static_cast<std::size_t>(step * step));
  for (int v = 0; v < k.height_px; v += step)
    for (int u = 0; u < k.width_px; u += step) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
      const float z = depth[i];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      out.points.emplace_back(static_cast<float>((u - k.cx_px) / k.fx_px) * z, static_cast<float>((v - k.cy_px) / k.fy_px) * z, z);
      if (colour) out.colors.emplace_back(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
    }
  return out;
}

}  // namespace aimbot::stack
