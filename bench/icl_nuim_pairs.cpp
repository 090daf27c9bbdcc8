// The ICL-NUIM-like frames of icl_nuim_pairs.hpp. Why the simulator renders
// with its own noise off: ICL-NUIM's model starts from the ideal depth, and
// stacking it on ours would measure neither. Why the shading stays the
// simulator's (light from the camera): a few degrees between the frames
// change it by well under a grey level, below the colour noise added here.
#include "icl_nuim_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/sim/rng.hpp"
#include "aimbot/sim/sensors.hpp"

namespace aimbot::bench {
namespace {

sim::CameraConfig ideal_camera(double light_ambient) {
  sim::CameraConfig c;
  c.light_ambient = light_ambient;
  c.depth_noise_k = 0.0;
  c.disparity_subpixel = 0.0;
  c.auto_exposure = false;
  c.edge_jump_m = 0.0;  // ICL-NUIM keeps depth at edges (the shift mixes them)
  c.grazing_max_deg = 89.9;
  c.range_min_m = 0.01;
  c.range_max_m = 8.0;
  return c;
}

// Optical frame looking from eye to at, world z up.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& at) {
  const Eigen::Vector3d z = (at - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace

hal::RgbdFrame icl_frame(const sim::Scene& scene, const Eigen::Isometry3d& T_world_optical, const IclNoise& noise,
                         double exposure, std::uint64_t seed) {
  const sim::RgbdModel model(ideal_camera(noise.light_ambient));
  sim::Rng render_rng(seed, 1), rng(seed, 2);
  const hal::RgbdFrame ideal = model.render(scene, T_world_optical, 0.0, render_rng);
  hal::RgbdFrame f = ideal;
  const auto& k = ideal.intrinsics;
  const int w = k.width_px, h = k.height_px;
  const double half_diag2 = 0.25 * (w * w + h * h);
  const auto at = [&](int u, int v) { return ideal.depth_m[static_cast<std::size_t>(v * w + u)]; };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const auto i = static_cast<std::size_t>(v * w + u);
      // Both normals drawn for every pixel: the stream does not depend on the scene.
      const double su = u + noise.lateral_shift_px * rng.normal(), sv = v + noise.lateral_shift_px * rng.normal();
      const double nd = rng.normal();
      f.depth_m[i] = 0.0f;
      const int u0 = static_cast<int>(std::floor(su)), v0 = static_cast<int>(std::floor(sv));
      if (u0 < 0 || v0 < 0 || u0 + 1 >= w || v0 + 1 >= h) continue;
      const double z00 = at(u0, v0), z10 = at(u0 + 1, v0), z01 = at(u0, v0 + 1), z11 = at(u0 + 1, v0 + 1);
      if (!(z00 > 0 && z10 > 0 && z01 > 0 && z11 > 0)) continue;
      const double a = su - u0, b = sv - v0;
      double z = (1 - b) * ((1 - a) * z00 + a * z10) + b * ((1 - a) * z01 + a * z11);
      const double r2 = ((u - k.cx_px) * (u - k.cx_px) + (v - k.cy_px) * (v - k.cy_px)) / half_diag2;
      z *= 1.0 + noise.distortion * (z / 3.0) * (r2 - 0.5);
      const double steps = std::round(noise.fb_steps_cm / (100.0 * z) + nd * noise.disparity_noise + 0.5);
      if (!(steps > 0)) continue;
      z = noise.fb_steps_cm / steps / 100.0;
      if (z < noise.range_min_m || z > noise.range_max_m) continue;
      f.depth_m[i] = static_cast<float>(z);
    }
  for (auto& c : f.rgb) {
    const double g = exposure * c + noise.colour_noise * rng.normal();
    c = static_cast<std::uint8_t>(std::clamp(std::round(g), 0.0, 255.0));
  }
  return f;
}

hal::PointCloud icl_cloud(const hal::RgbdFrame& f) {
  hal::PointCloud c;
  const auto& k = f.intrinsics;
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      const auto i = static_cast<std::size_t>(v * k.width_px + u);
      const float z = f.depth_m[i];
      if (!(z > 0.0f)) continue;
      c.points.emplace_back(static_cast<float>((u - k.cx_px) / k.fx_px * z), static_cast<float>((v - k.cy_px) / k.fy_px * z), z);
      c.colors.emplace_back(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
    }
  return c;
}

std::vector<IclPair> icl_pairs() {
  // Eye and look-at point per pair (apartment.sdf's living room: x 0..7 m,
  // y 0..4 m; sofa and poster on the south wall, TV stand and poster west,
  // poster and plant east, shelf north).
  const double views[7][6] = {{3.3, 2.0, 1.3, 1.9, 0.3, 0.6}, {2.4, 2.6, 1.3, 0.2, 2.6, 0.8}, {4.6, 1.2, 1.4, 6.9, 0.9, 1.1},
                              {4.4, 1.6, 1.3, 5.5, 3.8, 0.8}, {2.2, 1.6, 1.5, 0.4, 3.6, 0.8}, {1.9, 3.3, 1.2, 2.0, 1.0, 0.2},
                              {5.2, 2.4, 1.3, 6.8, 0.5, 0.7}};
  sim::Rng rng(15, 3);
  std::vector<IclPair> pairs;
  for (int p = 0; p < 7; ++p) {
    IclPair pair;
    const double* e = views[p];
    pair.T_world_target = look_at({e[0], e[1], e[2]}, {e[3], e[4], e[5]});
    // A few frames apart: 2-6 cm, 1-4 deg about a random axis, in the camera frame.
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Eigen::Vector3d axis = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const double t_m = rng.uniform(0.02, 0.06), a_rad = rng.uniform(1.0, 4.0) * M_PI / 180.0;
    const Eigen::Isometry3d motion = Eigen::Translation3d(t_m * dir) * Eigen::AngleAxisd(a_rad, axis);
    pair.T_world_source = pair.T_world_target * motion;
    pair.exposure_source = rng.uniform(0.97, 1.03);
    pair.seed = 100 + static_cast<std::uint64_t>(p);
    pairs.push_back(pair);
  }
  return pairs;
}

std::pair<hal::PointCloud, hal::PointCloud> icl_pair_clouds(const sim::Scene& scene, const IclPair& pair,
                                                            const IclNoise& noise) {
  const double et = noise.exposure_change ? pair.exposure_target : 1.0, es = noise.exposure_change ? pair.exposure_source : 1.0;
  const std::uint64_t seed = 2 * pair.seed + 1000 * noise.seed_offset;
  return {icl_cloud(icl_frame(scene, pair.T_world_target, noise, et, seed)),
          icl_cloud(icl_frame(scene, pair.T_world_source, noise, es, seed + 1))};
}

}  // namespace aimbot::bench
