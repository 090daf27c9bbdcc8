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
  // Range weights from a table over (dz / sigma_r)^2 in [0, gate^2]: a
  // 9 x 9 window is 81 weights per pixel, and exp() was most of the cost.
  constexpr int kTable = 1024;
  const float gate = static_cast<float>(s.gate_sigmas), k = static_cast<float>(s.range_sigma_k);
  const float table_per_unit = static_cast<float>(kTable - 1) / (gate * gate);
  std::vector<float> range_weight(static_cast<std::size_t>(kTable));
  for (int i = 0; i < kTable; ++i) range_weight[static_cast<std::size_t>(i)] = std::exp(-0.5f * static_cast<float>(i) / table_per_unit);
  // Inverse depths once per pixel, not once per window they fall in.
  std::vector<float> inverse(f.depth_m.size(), 0.0f);
  for (std::size_t i = 0; i < inverse.size(); ++i)
    if (f.depth_m[i] > 0.0f) inverse[i] = 1.0f / f.depth_m[i];
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float z = f.depth_m[static_cast<std::size_t>(v) * w + u];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const float sigma = std::max(1e-4f, k * z * z);
      const float max_dz = gate * sigma, to_index = table_per_unit / (sigma * sigma);
      // Weighted least-squares plane in inverse depth over the window,
      // evaluated at the centre: a plane's inverse depth is linear in the
      // pixel coordinates, so the fit is unbiased on slanted surfaces even
      // where the window is cut by the image border or by an edge. A plain
      // mean is not: it moved oblique walls by 2-4 mm at the image border
      // and at the range limit (test_rgbd_cloud).
      float s0 = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0, sd = 0, sud = 0, svd = 0;
      for (int dv = std::max(-r, -v); dv <= std::min(r, h - 1 - v); ++dv) {
        const float* row = &f.depth_m[static_cast<std::size_t>(v + dv) * w];
        const float* inverse_row = &inverse[static_cast<std::size_t>(v + dv) * w];
        const float* srow = &spatial[static_cast<std::size_t>((dv + r) * side + r)];
        const auto fv = static_cast<float>(dv);
        for (int du = std::max(-r, -u); du <= std::min(r, w - 1 - u); ++du) {
          const float zn = row[u + du];
          const float dz = zn - z;
          if (!(zn > 0.0f) || std::abs(dz) > max_dz) continue;  // another surface (or invalid): not averaged in
          const float wgt = srow[du] * range_weight[static_cast<std::size_t>(std::min(kTable - 1, static_cast<int>(dz * dz * to_index)))];
          const auto fu = static_cast<float>(du);
          const float d = inverse_row[u + du], wu = wgt * fu, wv = wgt * fv;
          s0 += wgt;
          su += wu;
          sv += wv;
          suu += wu * fu;
          svv += wv * fv;
          suv += wu * fv;
          sd += wgt * d;
          sud += wu * d;
          svd += wv * d;
        }
      }
      // Cramer's rule for the intercept of [s0 su sv; su suu suv; sv suv svv].
      const double m00 = s0, m01 = su, m02 = sv, m11 = suu, m12 = suv, m22 = svv;
      const double c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22, c02 = m01 * m12 - m02 * m11;
      const double det = m00 * c00 + m01 * c01 + m02 * c02;
      double inverse_depth = sd / s0;  // the mean where no plane is defined (a line of pixels)
      if (det > 1e-6 * m00 * m11 * m22 && m11 > 0 && m22 > 0) inverse_depth = (sd * c00 + sud * c01 + svd * c02) / det;
      const double zs = inverse_depth > 0 ? 1.0 / inverse_depth : 0.0;
      out[static_cast<std::size_t>(v) * w + u] = std::abs(zs - z) <= max_dz ? static_cast<float>(zs) : z;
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
