// An RGB-D frame as a coloured point cloud in the camera's optical frame
// (z forward, x right, y down; pinhole back-projection with the frame's
// intrinsics). Invalid depth (0, NaN) is skipped; `step_px` > 1 keeps every
// step-th pixel in both directions.
#pragma once

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

// Edge-preserving depth smoothing before back-projection (the bilateral
// filter of KinectFusion, Newcombe et al. 2011, sec. 3.1): each valid depth
// becomes the weighted mean of valid neighbours within radius_px whose depth
// is within gate_sigmas * sigma_r(z) of it, sigma_r(z) = range_sigma_k * z^2.
// Weights are Gaussian in pixel distance (sigma radius_px / 2) and in depth
// difference (sigma_r).
// Why the range kernel is wider than the noise (sigma_z = 0.0015 z^2 for the
// Xtion, Khoshelham & Elberink 2012): structured light measures disparity in
// 1/8 pixel steps, so depth comes in steps of z^2 / (8 f b) = 0.0029 z^2
// (2.6 cm at 3 m). A kernel narrower than a step keeps the steps, and a
// surface becomes terraces fixed in the camera: registration then snaps
// views to the terraces. Measured on seed_lab_forward (frame to frame /
// refined drift, model RMS): sigma_r = noise, radius 2: 3.99 % / 0.79 %,
// 1.56 cm; 3 x noise, radius 2: 1.41 % / 0.15 %, 6.2 mm; 4 x noise,
// radius 4 (the default, near KinectFusion's 4.5 px / 3 cm at 2 m):
// 0.22 % / 0.07 %, 1.6 mm. Depth jumps beyond the gate (16 cm at 3 m) stay
// sharp. The value is a weighted plane fit in inverse depth over the
// window, evaluated at the pixel (unbiased where the window is one-sided).
struct DepthSmoothing {
  int radius_px = 4;               // 0 = off
  double range_sigma_k = 0.006;    // sigma_r = range_sigma_k * z^2 (m^-1)
  double gate_sigmas = 3.0;
};

hal::PointCloud rgbd_to_cloud(const hal::RgbdFrame& frame, int step_px = 1, const DepthSmoothing& smoothing = {});

// The smoothed depth image alone (same layout as frame.depth_m).
std::vector<float> smooth_depth(const hal::RgbdFrame& frame, const DepthSmoothing& smoothing);

}  // namespace aimbot::stack
