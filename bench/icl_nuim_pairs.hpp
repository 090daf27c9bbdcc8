// RGB-D pairs of the kind of the Augmented ICL-NUIM living room (Handa et al.
// 2014; Choi, Zhou & Koltun 2015), rendered by our simulator but degraded by
// ICL-NUIM's Kinect model instead of the simulator's own (benchmarks and
// tests only: it uses the simulator and ground-truth poses).
// The model, per frame, from the ideal depth z (the simulator with its depth
// noise and disparity quantization off):
//  1. lateral shift: each pixel looks its depth up at (u, v) + N(0, σ²) px,
//     σ = lateral_shift_px, bilinear in the ideal depth image (invalid when a
//     neighbour of the lookup is invalid); the colour stays at (u, v), so
//     depth and colour are misregistered by that shift;
//  2. a low-frequency distortion fixed in the camera, as Augmented ICL-NUIM
//     adds: z *= 1 + distortion * (z / 3 m) * (r² - 0.5), r the pixel's
//     distance from the image centre over the half diagonal;
//  3. disparity noise and quantization (Barron & Malik, ICL-NUIM's code), z in
//     cm: z = 35130 / round(35130 / z + N(0, 1) * disparity_noise + 0.5);
//  4. colour: every channel gain * value + N(0, colour_noise²) grey levels,
//     rounded and clamped to 0..255 (gain = the frame's exposure).
// The seven pairs: viewpoints in worlds/apartment.sdf's living room (walls,
// sofa, tables, TV, shelf, posters), 1.2-1.5 m high, looking down 7-24 deg; each
// second frame a few cm and degrees on (seeded, fixed).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/scene.hpp"

namespace aimbot::bench {

struct IclNoise {
  double lateral_shift_px = 0.5;
  double disparity_noise = 1.0 / 6.0;    // in 1/8 px steps
  double fb_steps_cm = 35130.0;          // f * b * 8 with depth in cm (f 580 px, b 7.5 cm)
  double distortion = 0.001;             // relative, at 3 m in the image corners
  double colour_noise = 3.0;             // grey levels (0..255), per channel
  double range_min_m = 0.4, range_max_m = 4.0;
  double light_ambient = 0.45;           // the simulator's shading (1: none)
  bool exposure_change = true;           // false: every frame at gain 1
  std::uint64_t seed_offset = 0;         // added to every frame's noise seed (other draws)
};

// One noisy frame from `T_world_optical` (optical frame: z forward, x right,
// y down), 640x480, hfov 58 deg (fx 577 px). exposure: this frame's colour gain.
hal::RgbdFrame icl_frame(const sim::Scene& scene, const Eigen::Isometry3d& T_world_optical, const IclNoise& noise,
                         double exposure, std::uint64_t seed);

// Every valid pixel as a coloured point in the optical frame (no smoothing).
hal::PointCloud icl_cloud(const hal::RgbdFrame& frame);

struct IclPair {
  Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();  // optical frames
  Eigen::Isometry3d T_world_source = Eigen::Isometry3d::Identity();
  double exposure_target = 1.0, exposure_source = 1.0;
  std::uint64_t seed = 0;
};
// The seven pairs' poses, exposures and seeds (deterministic).
std::vector<IclPair> icl_pairs();

// Target and source clouds of one pair; ground truth T_target_source =
// T_world_target^-1 * T_world_source.
std::pair<hal::PointCloud, hal::PointCloud> icl_pair_clouds(const sim::Scene& scene, const IclPair& pair,
                                                            const IclNoise& noise);

}  // namespace aimbot::bench
